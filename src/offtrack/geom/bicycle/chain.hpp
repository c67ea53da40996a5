// The rigid-body chain of the toroidal-wheel bicycle (Wang 2016, section 2, Fig. 1, Table 2):
// the 4x4 poses T_b, T_r, T_h, T_f of rear body, rear wheel, handlebar/fork and front wheel as
// functions of the nine generalized coordinates, and the tyre contact points.
//
// Wang 2016 does not print T_b..T_f (it refers to Wang et al. 2015). The chain below is DERIVED
// so that it reproduces what the paper does print: the rear-tyre height before eq. (2) term by
// term, and eqs. (2) and (3) (checked in tests/geom/bicycle_chain_test.cpp against direct
// numerical minimisation of the torus height). Inertial frame: x, y horizontal, z up.
//
//   T_b = Trans(x4, x5, x6) Rz(x2) Ry(x1) Rx(x7)
//         yaw x2 about z (CCW positive), then pitch x1 about the body y axis (positive x1 turns
//         the body x axis down: "front lift up is negative"), then roll x7 about the body x axis
//         (positive x7 tilts the body z axis towards -y, the rider's right: "lean right
//         positive"). The third row of this rotation, [-s1, c1 s7, c1 c7], is what eq. (2) uses.
//         O_b (x4, x5, x6) lies ON THE STEERING AXIS, at the foot of the perpendicular from the
//         front wheel centre to the axis.
//   T_r = T_b Trans(d cos(lambda) - w, 0, d sin(lambda) + R_r - R_f) Ry(x9)
//         rear wheel centre, axle along the body y axis; x9 turns about +y (forward rolling is
//         positive). Read off the height before eq. (2): the x9-free terms are the centre height.
//   T_h = T_b Ry(-lambda) Rz(x8)
//         handlebar frame at O_b: z_h along the steering axis (leaning back by lambda, pointing
//         up), x_h perpendicular to it towards the front wheel centre; x8 turns about z_h (left
//         positive).
//   T_f = T_h Trans(d, 0, 0) Ry(lambda) Ry(x3)
//         front wheel centre at distance d from the axis along x_h, axle along y_h; at x8 = 0 the
//         front wheel frame is parallel to the body frame (x3 measured like x9). The front
//         wheel plane is spanned by x_h and z_h; the z components of x_h and -z_h are a2 and a1
//         of eq. (3).
//
// At x1 = x7 = x8 = 0 the two wheel centres are w apart horizontally, at heights R_r and R_f
// above the height of O_b minus d sin(lambda), i.e. the body is built for knife-edge wheels of
// radii R_r, R_f: with crowns r_r != r_f the upright bicycle pitches slightly (closed form in
// bicycle_pitch.hpp).
//
// Tyre surface (eq. 1): in a wheel frame the meridian circle is (R + r cos(phi), -r sin(phi), 0);
// the wheel's spin angle (x9 or x3) sweeps it round the torus.
//
// Contact (the lowest point, dH/dspin = dH/dphi = 0, closed form). Let (X, Y, Z) be the third row
// of the wheel's rotation at spin 0 and N = sqrt(X^2 + Z^2) (> 0 unless the wheel lies flat).
// The height of the surface point is z_c + (R + r cos(phi)) (X cos(s) - Z sin(s)) - r Y sin(phi),
// minimised by cos(s) = -X / N, sin(s) = Z / N and cos(phi) = N, sin(phi) = Y (X^2+Y^2+Z^2 = 1):
//   spin_c = atan2(Z, -X),  phi_c = atan2(Y, N),  height_min = z_c - R N - r.
// This is exact (no iteration); with (X, Y, Z) = (-s1, c1 s7, c1 c7) it gives eq. (2).
//
// Accuracy: poses and contacts are a few rounding errors (~1e-15 relative); every function is a
// template in its scalar S (double, Jet<double, N>, multiprecision) so the constraint matrix
// differentiates the same code.
#pragma once

#include <array>
#include <cmath>

#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::geom::bicycle {

/// The generalized coordinates of Table 2, stored 0-based: x[k] is the paper's x_{k+1}.
template <class S>
using Coords = std::array<S, 9>;

/// Index of each coordinate in Coords (paper number minus one): x[ix::roll] is x7.
namespace ix {
inline constexpr int pitch = 0;       ///< x1, rad: rear body pitch (front up is negative)
inline constexpr int yaw = 1;         ///< x2, rad: rear body yaw (CCW from +x positive)
inline constexpr int front_spin = 2;  ///< x3, rad: front wheel rotation (forward positive)
inline constexpr int ob_x = 3;        ///< x4, m: x of O_b
inline constexpr int ob_y = 4;        ///< x5, m: y of O_b
inline constexpr int ob_z = 5;        ///< x6, m: z (height) of O_b
inline constexpr int roll = 6;        ///< x7, rad: rear body roll (lean right positive)
inline constexpr int steer = 7;       ///< x8, rad: steer angle (left positive)
inline constexpr int rear_spin = 8;   ///< x9, rad: rear wheel rotation (forward positive)
}  // namespace ix

template <class S>
using Vec3 = std::array<S, 3>;
template <class S>
using Mat3 = std::array<std::array<S, 3>, 3>;  ///< m[row][column]

/// A rigid pose: inertial = R * local + p.
template <class S>
struct Pose {
  Mat3<S> R;
  Vec3<S> p;
};

template <class S>
Mat3<S> rot_x(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  return {{{S(1), S(0), S(0)}, {S(0), c, -s}, {S(0), s, c}}};
}
template <class S>
Mat3<S> rot_y(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  return {{{c, S(0), s}, {S(0), S(1), S(0)}, {-s, S(0), c}}};
}
template <class S>
Mat3<S> rot_z(const S& a) {
  using std::cos;
  using std::sin;
  const S c = cos(a), s = sin(a);
  return {{{c, -s, S(0)}, {s, c, S(0)}, {S(0), S(0), S(1)}}};
}

template <class S>
Mat3<S> operator*(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
template <class S>
Vec3<S> operator*(const Mat3<S>& a, const Vec3<S>& v) {
  Vec3<S> r;
  for (int i = 0; i < 3; ++i) r[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  return r;
}
template <class S>
Vec3<S> operator+(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

/// a then b: the pose of b's frame when b is given relative to a.
template <class S>
Pose<S> operator*(const Pose<S>& a, const Pose<S>& b) {
  return {a.R * b.R, a.R * b.p + a.p};
}
/// A point given in the pose's frame, in inertial coordinates.
template <class S>
Vec3<S> transform_point(const Pose<S>& t, const Vec3<S>& local) {
  return t.R * local + t.p;
}
template <class S>
Pose<S> rotation(const Mat3<S>& R) {
  return {R, {S(0), S(0), S(0)}};
}

/// T_b: rear body.
template <class S>
Pose<S> body_pose(const Coords<S>& x) {
  return {rot_z(x[ix::yaw]) * rot_y(x[ix::pitch]) * rot_x(x[ix::roll]),
          {x[ix::ob_x], x[ix::ob_y], x[ix::ob_z]}};
}

/// Rear wheel centre in the rear-body frame, m.
template <class S>
Vec3<S> rear_centre_in_body(const BicycleParams& p) {
  const double d = p.d();
  return {S(d * std::cos(p.lambda) - p.w), S(0), S(d * std::sin(p.lambda) + p.R_r - p.R_f)};
}

/// The rear wheel frame at spin 0 (T_r with x9 = 0).
template <class S>
Pose<S> rear_wheel_base(const BicycleParams& p, const Coords<S>& x) {
  Pose<S> t = body_pose(x);
  t.p = transform_point(t, rear_centre_in_body<S>(p));
  return t;
}
/// T_r.
template <class S>
Pose<S> rear_wheel_pose(const BicycleParams& p, const Coords<S>& x) {
  return rear_wheel_base(p, x) * rotation(rot_y(x[ix::rear_spin]));
}

/// T_h.
template <class S>
Pose<S> handlebar_pose(const BicycleParams& p, const Coords<S>& x) {
  return body_pose(x) * rotation(rot_y(S(-p.lambda)) * rot_z(x[ix::steer]));
}

/// The front wheel frame at spin 0 (T_f with x3 = 0).
template <class S>
Pose<S> front_wheel_base(const BicycleParams& p, const Coords<S>& x) {
  return handlebar_pose(p, x) * Pose<S>{rot_y(S(p.lambda)), {S(p.d()), S(0), S(0)}};
}
/// T_f.
template <class S>
Pose<S> front_wheel_pose(const BicycleParams& p, const Coords<S>& x) {
  return front_wheel_base(p, x) * rotation(rot_y(x[ix::front_spin]));
}

/// Eq. (1): the tyre surface point of crown angle phi on the meridian at the wheel frame's x axis.
template <class S>
Vec3<S> torus_point(double R, double r, const S& phi) {
  using std::cos;
  using std::sin;
  return {R + r * cos(phi), -r * sin(phi), S(0)};
}

/// The lowest point of one tyre.
template <class S>
struct Contact {
  S spin;    ///< wheel rotation (x9 or x3) that brings the meridian to the contact, rad
  S phi;     ///< crown angle of the contact on the meridian, rad (> 0: right of the wheel plane)
  S height;  ///< z of the contact point, m (0 when the holonomic constraint holds)
  Vec3<S> point;  ///< the contact point, inertial, m
};

/// Closed-form contact of the torus (R, r) carried by `base` (the wheel frame at spin 0).
template <class S>
Contact<S> torus_contact(const Pose<S>& base, double R, double r) {
  using std::atan2;
  using std::sqrt;
  const S X = base.R[2][0], Y = base.R[2][1], Z = base.R[2][2];
  const S N = sqrt(X * X + Z * Z);
  Contact<S> c;
  c.spin = atan2(Z, -X);
  c.phi = atan2(Y, N);
  c.height = base.p[2] - R * N - r;
  c.point = transform_point(base * rotation(rot_y(c.spin)), torus_point(R, r, c.phi));
  return c;
}

template <class S>
Contact<S> rear_contact(const BicycleParams& p, const Coords<S>& x) {
  return torus_contact(rear_wheel_base(p, x), p.R_r, p.r_r);
}
template <class S>
Contact<S> front_contact(const BicycleParams& p, const Coords<S>& x) {
  return torus_contact(front_wheel_base(p, x), p.R_f, p.r_f);
}

}  // namespace offtrack::geom::bicycle

// Instantaneous kinematics of a drawbar AB (the bicycle model of one vehicle unit): instant
// centre, fixed and moving centrodes, inflection (Bresse) and return circles, their poles, the
// inflection point of A. Figliolini 2023 section 2 (Figs. 1-2) and section 5, eqs. (35)-(43).
//
// Input: the motion as two curves A(t), B(t) (generic callables on any scalar, see
// plane_curve.hpp), t any parameter (s in metres for the linear tractrix, phi in radians for the
// circular ones), with B dragged: B' parallel to AB (the rolling condition, which the tractrices
// satisfy). Metres, radians, counter-clockwise positive; J = rotation by +90 deg.
//
//  - theta(t) = direction of B -> A; omega = d theta/dt.
//  - Instant centre I (Chasles): intersection of the normal to A's path at A with the rear-axle
//    line (the normal at B, perpendicular to AB):  I = A - |AB|^2 / (A' x AB) J A'.
//    The rear-axle line is used for the normal at B rather than J B', so I stays defined at the
//    tractrix's cusp where B' = 0.
//  - Fixed centrode lambda: t -> I(t) in the ground frame (fixed_centrode()). Moving centrode l:
//    I in the body frame (origin B, x along B -> A, y = J x), which is the rear-axle line x = 0
//    (moving_centrode()).
//  - Pole velocity u = dI/d theta (metres/radian): the common tangent of both centrodes at I.
//    With theta as parameter a body point P has velocity J (P - I) and acceleration
//    -(P - I) - J u, so P's path inflects iff |P - I|^2 = (P - I).(-J u): the inflection circle
//    has diameter vector -J u from I, inflection pole W = I - J u, diameter Delta = |u|.
//  - Return (cuspidal) circle: the inflection circle of the inverse motion, the mirror image of
//    the inflection circle in the pole tangent; its diameter is computed from the MOVING centrode,
//    |d I_body / d theta|, equal to Delta because the centrodes roll without slipping (tested);
//    cuspidal pole R = I + J u_hat * that diameter.
//  - Euler–Savary with the moving centrode a straight line (rho_l -> inf): the fixed centrode's
//    radius of curvature is the diameter, |rho_lambda| = Delta (Figliolini: rho_lambda = -Delta
//    with his orientation), and its centre of curvature Omega_lambda is R. Here Omega_lambda and
//    rho_lambda are computed independently by AD of lambda (tested to coincide with R and Delta).
//  - The inflection point A' of A: the second intersection of line IA with the inflection
//    circle; Figliolini (35)-(36): IA^2 = (Omega_A A)(A'A), Omega_A the centre of curvature of A's
//    path (O for a circle, at infinity for a line, so A' = A and A lies on the inflection circle).
//
// Accuracy: everything is evaluated by jets (order <= 3), so to a few ulps times the conditioning:
// relative error ~ 1e-15 * (|I - A| / a)^2 for the circles; tested at 1e-12 relative.
//
// Degenerate cases (nothing throws; IEEE values):
//  - omega = 0 (pure translation, e.g. the linear tractrix as s -> inf, A' parallel to AB):
//    I at infinity (+-inf / NaN components), circles undefined.
//  - Stationary pole (u = 0, e.g. steady circular motion in the limit phi -> inf): Delta = 0,
//    both circles shrink to I; W = R = I; rho_lambda = 0 or NaN (the centrode degenerates to O).
//  - A = I (A at rest): A' undefined (NaN).
#pragma once

#include <cmath>
#include <type_traits>

#include "offtrack/geom/core/jet.hpp"
#include "offtrack/geom/core/plane_curve.hpp"
#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/theory/tractrix_curves.hpp"

namespace offtrack::geom {

/// The instantaneous invariants of the drawbar at one t. Points in metres (ground frame).
struct DrawbarInvariants {
  double t = 0;                    ///< the parameter value
  Vec2 A, B;                       ///< drawbar ends
  double theta = 0;                ///< direction of B -> A, radians in (-pi, pi]
  double omega = 0;                ///< d theta / dt (radians per unit of t)
  Vec2 instant_center;             ///< I
  Vec2 pole_velocity;              ///< u = dI/d theta, metres/radian
  double inflection_diameter = 0;  ///< Delta = |u|, metres
  Vec2 inflection_center;          ///< I - J u / 2
  Vec2 inflection_pole;            ///< W = I - J u
  double return_diameter = 0;      ///< |d I_body / d theta| (from the moving centrode), metres
  Vec2 return_center;              ///< I + J u_hat * return_diameter / 2
  Vec2 cuspidal_pole;              ///< R = I + J u_hat * return_diameter
  Vec2 inflection_point_A;         ///< A' (on line IA and on the inflection circle)
  double rho_T = 0;                ///< signed radius of curvature of B's path (0 at a cusp), metres
  Vec2 tractrix_center;            ///< centre of curvature of B's path (B at a cusp), metres
  double rho_lambda = 0;           ///< signed radius of curvature of the fixed centrode, metres
  Vec2 centrode_center;            ///< Omega_lambda, centre of curvature of the fixed centrode
};

namespace detail {

/// I from jets of A and B (E = 1): I = A - |d|^2 / (A' x d) J A', d = A - B.
template <class T, int M>
Point2<Jet<T, M - 1>> instant_center_series(const Point2<Jet<T, M>>& A,
                                            const Point2<Jet<T, M>>& B) {
  const auto ax1 = derivative(A.x), ay1 = derivative(A.y);
  const auto ax = truncate<M - 1>(A.x), ay = truncate<M - 1>(A.y);
  const auto dx = ax - truncate<M - 1>(B.x), dy = ay - truncate<M - 1>(B.y);
  const auto u = (dx * dx + dy * dy) / (ax1 * dy - ay1 * dx);
  return {ax + u * ay1, ay - u * ax1};
}

}  // namespace detail

/// The fixed centrode lambda: t -> I(t), a curve callable on any scalar.
template <class FA, class FB>
auto fixed_centrode(FA A, FB B) {
  return [A, B](const auto& t) {
    return lift_point<1>(
        [&](const auto& tau) { return detail::instant_center_series(A(tau), B(tau)); }, t);
  };
}

/// The moving centrode l: I in the body frame (origin B, x along B -> A, y to its left), a curve
/// callable on any scalar; its x coordinate is 0 (the rear-axle line).
template <class FA, class FB>
auto moving_centrode(FA A, FB B) {
  return [A, B](const auto& t) {
    using S = std::decay_t<decltype(t)>;
    using std::sqrt;
    const Point2<S> I = fixed_centrode(A, B)(t);
    const Point2<S> a = A(t), b = B(t);
    const S dx = a.x - b.x, dy = a.y - b.y, n = sqrt(dx * dx + dy * dy);
    const S px = I.x - b.x, py = I.y - b.y;
    return Point2<S>{(px * dx + py * dy) / n, (py * dx - px * dy) / n};
  };
}

/// All invariants at t (see the file comment).
template <class FA, class FB>
DrawbarInvariants drawbar_invariants(const FA& A, const FB& B, double t) {
  DrawbarInvariants r;
  r.t = t;
  const auto a1 = taylor<1>(A, t), b1 = taylor<1>(B, t);
  r.A = {a1.x[0], a1.y[0]};
  r.B = {b1.x[0], b1.y[0]};
  const auto th = atan2(a1.y - b1.y, a1.x - b1.x);
  r.theta = th[0];
  r.omega = th[1];

  const auto lambda = fixed_centrode(A, B);
  const auto I1 = taylor<1>(lambda, t);
  r.instant_center = {I1.x[0], I1.y[0]};
  const Vec2 I = r.instant_center;
  r.pole_velocity = Vec2(I1.x[1], I1.y[1]) / r.omega;
  const Vec2 Ju(-r.pole_velocity.y(), r.pole_velocity.x());
  r.inflection_diameter = r.pole_velocity.norm();
  r.inflection_pole = I - Ju;
  r.inflection_center = I - 0.5 * Ju;

  const auto l1 = taylor<1>(moving_centrode(A, B), t);
  r.return_diameter = Vec2(l1.x[1], l1.y[1]).norm() / std::abs(r.omega);
  const Vec2 Ju_hat = Ju / r.inflection_diameter;
  r.cuspidal_pole = I + r.return_diameter * Ju_hat;
  r.return_center = I + 0.5 * r.return_diameter * Ju_hat;

  // A' = I + ((rA . w) / |rA|^2) rA with rA = A - I, w = W - I (second intersection of line IA
  // with the circle |q|^2 = q . w through I).
  const Vec2 rA = r.A - I, w = r.inflection_pole - I;
  r.inflection_point_A = I + (rA.dot(w) / rA.squaredNorm()) * rA;

  const Vec2 vB(b1.x[1], b1.y[1]);
  if (vB.x() == 0 && vB.y() == 0) {  // the cusp: rho_T -> 0, centre -> B
    r.rho_T = 0;
    r.tractrix_center = r.B;
  } else {
    r.rho_T = radius_of_curvature(B, t);
    r.tractrix_center = center_of_curvature(B, t);
  }
  r.rho_lambda = radius_of_curvature(lambda, t);
  r.centrode_center = center_of_curvature(lambda, t);
  return r;
}

/// The linear tractrix drawbar (tractrix_curves.hpp frame) after A has travelled s metres.
/// a > 0 metres; any finite s (|s|/a beyond ~700 overflows: I at infinity).
DrawbarInvariants linear_drawbar(double a, double s);

/// A circular tractrix drawbar after A has swept phi radians.
DrawbarInvariants circular_drawbar(const tractrix::CircularTractrix& c, double phi);

/// Figliolini eq. (39): the instant centre i = (r_A + a / cos gamma) (cos phi, sin phi) of the
/// circular drawbar (I lies on line OA). Metres.
Vec2 figliolini_instant_center(double a, double rA, double phi, double gamma);

/// Figliolini eq. (37): rho_lambda = IA' / cos(pi - gamma), from the inflection point A' and I
/// (metres; the sign is Figliolini's). |rho_lambda| = Delta.
double figliolini_rho_lambda(const Vec2& I, const Vec2& A_prime, double gamma);

/// Figliolini eqs. (38)-(43): the circle centres i + n_I and i + n_R, n_I = -n_R =
/// rho_lambda (cos(phi - gamma), sin(phi - gamma)), radius |rho_lambda| (q = i + n_I + r with
/// |r| = rho_lambda), with rho_lambda from (37). As printed (halved = false) these circles have
/// radius Delta, i.e. diameter 2 Delta, contradicting the text's rho_lambda = -Delta = diameter;
/// with rho_lambda / 2 (halved = true) the two centres are the kinematic ones, I -+ (Delta/2)
/// a_hat. Which of the two is the inflection circle then depends on the sign of rho_lambda: with
/// (37)'s sign the labels are right for the outer branch and swapped for the inner one at a = 2.85,
/// r_A = 5 (the tests accept either assignment; the kinematic circles are DrawbarInvariants').
struct FigliolinoCircles {
  Vec2 inflection_center, return_center;
  double radius = 0;
};
FigliolinoCircles figliolini_circles(double rho_lambda, double phi, double gamma, const Vec2& i,
                                     bool halved);

}  // namespace offtrack::geom

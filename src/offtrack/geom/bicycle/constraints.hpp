// The six constraints of the toroidal-wheel bicycle in differential form, A(x) xdot = 0
// (Wang 2016, eqs. 5-10), A a 6 x 9 matrix, computed by automatic differentiation (first-order
// Taylor jets, geom/core/jet.hpp) of the rigid-body chain of bicycle_chain.hpp and of eqs. (2)-(3).
//
// Rows (columns are xdot_1 .. xdot_9, 0-based in the matrix):
//   0, 1  eqs. (5), (6): x and y velocity of the rear-tyre MATERIAL point at the contact
//         (x9 = x9_rc, phi = phi_rc frozen while differentiating): a11 a12 . 1 . . a17 . a19 and
//         a21 a22 . . 1 . a27 . a29.
//   2, 3  eqs. (7), (8): the same for the front tyre at x3 = x3_fc, phi = phi_fc:
//         a31 a32 a33 1 . . a37 a38 . and a41 a42 a43 . 1 . a47 a48 .
//   4     eq. (9): d H_r / dx of eq. (2): a51 . . . . 1 a57 . .
//   5     eq. (10): d H_f / dx of eq. (3): a61 . . . . 1 a67 a68 .
// Rows 4 and 5 follow from what the paper prints (eqs. 2, 3). Rows 0-3 need T_r and T_f, which
// the paper does not print: they come from the chain derived in bicycle_chain.hpp. The pattern
// of zeros and ones above is the paper's and is checked in the tests. The z velocity of each
// contact material point equals row 4 (rear) or 5 (front) times xdot (envelope theorem: the
// contact is a minimum of height over the surface parameters), an independent check of the chain
// against eqs. (2)-(3).
//
// Accuracy: each entry is exact up to rounding (a few 1e-16 relative to the wheel size); A(x)
// xdot = 0 holds to ~1e-15 m/s per unit rate for the rates from consistent_rates().
#pragma once

#include <Eigen/Dense>

#include "offtrack/geom/bicycle/chain.hpp"
#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::geom::bicycle {

using ConstraintMatrix = Eigen::Matrix<double, 6, 9>;
using Rates = Eigen::Matrix<double, 9, 1>;

/// A(x) at the configuration x (which should satisfy the holonomic constraints: see
/// configuration() in bicycle_pitch.hpp). Entries in m/rad, m/m (= 1) or 1.
ConstraintMatrix constraint_matrix(const BicycleParams& p, const Coords<double>& x);

/// The full rate vector xdot with A xdot = 0 from the three independent rates (Wang 2016:
/// x7, x8, x9): solves the 6 x 6 block of columns x1..x6. Throws std::invalid_argument if that
/// block is singular (to 1e-12 relative).
Rates consistent_rates(const ConstraintMatrix& A, double roll_rate, double steer_rate,
                       double rear_spin_rate);

/// An orthonormal basis of the null space of A (9 x k, k = 9 - rank; rank by SVD with a 1e-12
/// relative threshold). For a regular configuration k = 3.
Eigen::MatrixXd null_space(const ConstraintMatrix& A);

/// The position of the rear (front) tyre material point that is at the contact in x, as the
/// coordinates y vary (the point is fixed in the wheel: spin offset and crown angle frozen).
template <class S>
Vec3<S> rear_contact_material_point(const BicycleParams& p, const Coords<double>& x,
                                    const Coords<S>& y) {
  const Contact<double> c = rear_contact(p, x);
  const double offset = c.spin - x[ix::rear_spin];
  return transform_point(rear_wheel_base(p, y) * rotation(rot_y(y[ix::rear_spin] + offset)),
                         torus_point(p.R_r, p.r_r, S(c.phi)));
}
template <class S>
Vec3<S> front_contact_material_point(const BicycleParams& p, const Coords<double>& x,
                                     const Coords<S>& y) {
  const Contact<double> c = front_contact(p, x);
  const double offset = c.spin - x[ix::front_spin];
  return transform_point(front_wheel_base(p, y) * rotation(rot_y(y[ix::front_spin] + offset)),
                         torus_point(p.R_f, p.r_f, S(c.phi)));
}

}  // namespace offtrack::geom::bicycle

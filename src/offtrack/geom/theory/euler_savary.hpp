// The Euler–Savary relation for vehicles (Alexander–Maddocks 1988, §3) evaluated on a solved
// maneuver: for one unit at one lead-path arc length s, the instant centre, the angular velocity,
// the signed centre-of-rotation distances and the curvatures and pivot rates of the paths of the
// unit's two constraint points, with the residuals of
//   (3.1)  kappa_i r_i = 1 + omega_i / Omega                        i = 0, 1
//   (3.8)  r_i = L cos(theta_{1-i}) / sin(theta_1 - theta_0)        i = 0, 1
// (and the corollary (3.7) kappa_0 r_0 = 1 for the fixed axle, which is (3.1) with omega_0 = 0).
//
// The two constraint points of unit j are A–M's x_0 = R_j, the effective rear axle (fixed in the
// body: the instant centre lies on its line), and x_1 = F_j, the unit's front point (the steered
// axle for j = 0, the hitch of unit j-1 otherwise — A–M §4, "It is now appropriate to generalize
// our notion of steering point"). The body direction is R_j -> F_j (A–M: "from x_0 to x_1").
//
// Time is the lead-path arc length s (A–M: "time is to be interpreted as an arbitrary
// parameterization"), so every rate is per metre of lead travel:
//   Omega     dtheta_j/ds, rad/m (+ counter-clockwise).
//   theta_i   the directed angle from the body direction to the direction of travel of x_i,
//             radians: theta_0 is 0 when the rear axle moves forward (w_j >= 0) and pi when it is
//             pushed backwards; theta_1 in (-pi, pi].
//   omega_i   pivot rate d theta_i / ds, rad/m (omega_0 = 0).
//   r_i       signed distance from x_i to the instant centre, metres, with the sign of Omega
//             (A–M: "Omega r >= 0"), so that |v_i| = Omega r_i.
//   kappa_i   signed curvature (1/m, + turning left as seen in the direction of travel) of the
//             path traced by x_i.
// The instant centre is found geometrically — the intersection of the rear-axle line with the
// normal to F_j's velocity (A–M Prop. 1) — and r_i are distances to it; velocities come from the
// rolling kinematics (kinematics.hpp) and their s-derivatives (for kappa_i and omega_1) from the
// same recursion differentiated in forward mode (an exact first-order jet through the chain:
// the lead's heading rate is sigma kappa of the path, each unit's is Omega_j). No finite
// differences. So (3.1) and (3.8) are identities of rigid-body kinematics that the residuals test
// to rounding, on any trajectory; the trajectory's own accuracy (the solver's tolerance) enters
// only through the headings at s. Measured (tests/geom/euler_savary_test.cpp, Sayers Tables 1-2
// on arcs and clothoids, reversing, rear axle pushed backwards): (3.1) to 1e-13 relative to its
// terms; (3.8) to 4e-10 relative to L + |r_i|, the loss being conditioning, not error: theta_1 -
// theta_0 is a difference of headings ~pi, so near translation it carries an absolute error
// ~eps pi and (3.8) a relative one ~eps pi / |theta_1 - theta_0| (the test skips |Omega L| < 1e-7).
// The curvatures agree with five-point differences of the solved tracks to 1e-9 1/m.
//
// Degenerate cases:
//  - Omega = 0 (the unit translates; A–M Remark (i)): no instant centre; centre = NaN, r_i = inf
//    with the sign of the component, translating = true and the (3.1)/(3.8) residuals are NaN.
//    kappa_i and omega_i are still finite ((3.6)).
//  - r_0 = 0 (the rear axle pivots, steer angle +-90 deg; A–M Remark (ii)): kappa_0 is NaN (the
//    rear axle is at rest); the i = 0 residual of (3.1) is NaN, (3.8) is finite.
//  - F_j at rest (a hitch point momentarily still): kappa_1, omega_1, theta_1 NaN.
//  - At a segment boundary where the path's curvature jumps the state at s is the later
//    segment's (Path::at); kappa_1 of unit 1 then is the later segment's curvature.
#pragma once

#include <cstddef>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"

namespace offtrack::geom {

/// The instantaneous kinematics of unit j at s (see the header comment for symbols and signs).
struct UnitInstant {
  double s = 0.0;            ///< lead-path arc length, metres
  std::size_t unit = 0;      ///< 0-based unit index
  double L = 0.0;            ///< wheelbase |R_j F_j|, metres
  Vec2 rear;                 ///< x_0 = R_j, metres
  Vec2 front;                ///< x_1 = F_j, metres
  Vec2 v_rear, v_front;      ///< velocities per metre of lead travel (dimensionless)
  double Omega = 0.0;        ///< dtheta_j/ds, rad/m
  bool translating = false;  ///< Omega == 0
  Vec2 centre;               ///< instant centre of rotation, metres (NaN when translating)
  double theta0 = 0.0;       ///< radians, 0 or pi
  double theta1 = 0.0;       ///< radians in (-pi, pi]
  double omega1 = 0.0;       ///< pivot rate of x_1, rad/m
  double r0 = 0.0;           ///< signed distance R_j -> centre, metres
  double r1 = 0.0;           ///< signed distance F_j -> centre, metres
  double kappa0 = 0.0;       ///< curvature of the rear axle's path, 1/m
  double kappa1 = 0.0;       ///< curvature of the front point's path, 1/m
};

/// Kinematics of unit `j` (0-based, < vehicle size) of `trajectory` at s (metres, clamped to the
/// path). Throws std::out_of_range for a bad unit index.
UnitInstant unit_instant(const Trajectory& trajectory, double s, std::size_t j);

/// Residuals of A–M (3.1) (dimensionless) and (3.8) (metres) for i = 0, 1.
struct EulerSavaryResiduals {
  double es0 = 0.0;  ///< kappa_0 r_0 - 1   (3.1) with omega_0 = 0, i.e. (3.7)
  double es1 = 0.0;  ///< kappa_1 r_1 - (1 + omega_1 / Omega)   (3.1)
  double cr0 = 0.0;  ///< r_0 - L cos(theta_1) / sin(theta_1 - theta_0)   (3.8), metres
  double cr1 = 0.0;  ///< r_1 - L cos(theta_0) / sin(theta_1 - theta_0)   (3.8), metres
};

/// The residuals at one instant; NaN where the relation is undefined (see degenerate cases).
EulerSavaryResiduals euler_savary_residuals(const UnitInstant& k);

}  // namespace offtrack::geom

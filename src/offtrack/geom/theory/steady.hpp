// Steady-state offtracking: the radii every axle and hitch settle at when the lead point runs
// round a circle for ever (Sayers 1986 eqs. (1)-(3), the WHI/SAE method, with hitch offsets kept):
//   R_1^2 = R^2 - L_1^2,  Rh_1^2 = R_1^2 + lambda_1^2,  R_2^2 = Rh_1^2 - L_2^2, ...
// Exact (repeated Pythagoras). Infeasible when some R_j^2 < 0: that unit cannot reach a steady
// state and is eventually pushed backwards (Sayers: "the trailer is forced backward").
//
// Steered rear axles (vehicle.hpp, kinematics.hpp). In steady state every unit turns rigidly about
// the common centre O. In unit j's frame (origin at its front point F_j, x forward, y left; a left
// turn) O = R_F (-sin psi, cos psi), psi the angle of F_j's velocity from the unit axis, R_F the
// radius of F_j. The rear axle R_j = (-L, 0) rolls at phi, so O lies on its axle line:
//   O_x + L + O_y tan(phi) = 0   <=>   R_F sin(psi - phi) = L cos(phi)                 (S1)
//   fixed (phi = 0):      sin psi = L / R_F, |O - R_j|^2 = R_F^2 - L^2 (eq. (1) again)
//   rear, ratio r:        phi = -r psi:              R_F sin((1 + r) psi) = L cos(r psi)
//                         (r = 1: sin psi = L / (2 R_F) and |O - R_j| = R_F, no offtracking)
//   command, gain k:      phi = -k gamma, gamma = psi - beta the articulation, beta the angle of
//                         the hitch's velocity from the unit ahead's axis, tan beta =
//                         (h_x - O'_x) / O'_y in that unit's frame (h_x = lambda - L there)
//   (phi clamped to +-lock when a lock is given). (S1) is solved for psi by bracketing its first
//   sign change from psi = -pi/2 upwards and bisecting to the last bit.
//   self (castor at d behind F, lock phi_L): free while the castor's rolling angle at the
//   unsteered state, atan((L - d) / sqrt(R_F^2 - L^2)), stays within the lock (then eq. (1));
//   else rigid at phi_L = lock x sign, and the two axles (the fixed one at L, the castor at d,
//   equal cornering stiffness, kinematics.hpp) put O on the line
//     O_x S1 + S2 + O_y T = 0,  S1 = L + d, S2 = L^2 + d^2, T = d tan(phi_L)
//   whence psi = atan2(T, S1) + asin(S2 / (R_F sqrt(S1^2 + T^2))) in closed form.
// The radii are then |O - R_j| and |O - H_j|, H_j = (lambda - L, 0); the next unit's R_F is
// |O - H_j|. With no steered unit the code is eqs. (1)-(3) exactly as above.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

struct SteadyState {
  double radius = 0.0;              ///< lead-point radius R, metres
  std::vector<double> axle_radii;   ///< R_j, metres, one per unit (those computed before failure)
  std::vector<double> hitch_radii;  ///< radius of hitch j, metres, one per coupling (as computed)
  /// The turn centre O in each unit's frame (origin at its effective rear axle R_j, x forward, y
  /// left), metres, for a LEFT turn (mirror y for a right one): (0, R_j) for a fixed axle.
  std::vector<Vec2> centre;
  std::vector<double> axle_steer;  ///< rolling angle phi_j of each unit's rear axle, radians (0:
                                   ///< fixed; self: the castor's angle, free or at its lock)
  double offtracking = 0.0;        ///< R - R_N, metres (valid only when feasible)
  bool feasible = true;
  std::optional<std::size_t> failing_unit;  ///< 0-based unit whose R_j^2 < 0
  std::string reason;
};

/// Throws std::invalid_argument if R is not finite and positive.
SteadyState steady_state(const Vehicle& vehicle, double radius);

}  // namespace offtrack::geom

// Steady-state offtracking: the radii every axle and hitch settle at when the lead point runs
// round a circle for ever (Sayers 1986 eqs. (1)-(3), the WHI/SAE method, with hitch offsets kept):
//   R_1^2 = R^2 - L_1^2,  Rh_1^2 = R_1^2 + lambda_1^2,  R_2^2 = Rh_1^2 - L_2^2, ...
// Exact (repeated Pythagoras). Infeasible when some R_j^2 < 0: that unit cannot reach a steady
// state and is eventually pushed backwards (Sayers: "the trailer is forced backward").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

struct SteadyState {
  double radius = 0.0;              ///< lead-point radius R, metres
  std::vector<double> axle_radii;   ///< R_j, metres, one per unit (those computed before failure)
  std::vector<double> hitch_radii;  ///< radius of hitch j, metres, one per coupling (as computed)
  double offtracking = 0.0;         ///< R - R_N, metres (valid only when feasible)
  bool feasible = true;
  std::optional<std::size_t> failing_unit;  ///< 0-based unit whose R_j^2 < 0
  std::string reason;
};

/// Throws std::invalid_argument if R is not finite and positive.
SteadyState steady_state(const Vehicle& vehicle, double radius);

}  // namespace offtrack::geom

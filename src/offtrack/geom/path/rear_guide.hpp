// Backing in, guided by the rear: the path given is that of the LAST unit's effective rear axle
// (what a driver backing a trailer into a bay aims), and the lead point's path is solved for.
//
// Construction, from the rear (kinematics.hpp's rolling constraints, inverted):
//  - the last unit: R_N(u) is the guide path (u its arc length), theta_N its facing heading,
//    F_N = R_N + L_N e_N;
//  - each unit j ahead, with hitch H_j = F_{j+1} (known with all its u-derivatives):
//      on-axle (lambda_j = 0): the chain is differentially flat: R_j = H_j, so theta_j is the
//      tangent direction of H_j's path, theta_j = atan2(+-H_j'), sign from the driving direction;
//      off-axle: theta_j' = (n_j . H_j') / lambda_j (the hitch velocity's normal part is the
//      rotation about R_j), integrated in its stable direction: forward in u when
//      sigma * lambda_j > 0 (sigma the driving direction), else backward from the end of the path
//      starting aligned with the unit behind (the bounded solution is reached within a few
//      |lambda_j|; the start headings are then what the driver must set up, stated in a note);
//    then R_j = H_j - lambda_j e_j, F_j = R_j + L_j e_j; the lead point is F_1.
// Derivatives are carried exactly as Taylor jets (jet.hpp) in u of order kJetOrder about each
// sample: each on-axle unit consumes one order, and the lead path needs two (heading and
// curvature); off-axle headings are Taylor series from Picard iteration, stepped to the next
// sample (local error ~ (h / L)^(kJetOrder + 1)).
//
// The lead path is returned as a geom::Path of clothoids, one per sample interval, each fitted
// (Newton, to 1e-12 m) to the exact lead poses at both samples; where the guide's curvature
// jumps the steering angle jumps (a flat output needs a smoother path there), and the lead path
// then has a tangent jump, represented by an arc of kKinkLength (1e-7 m) and noted.
//
// Steering: delta = wrap(h_lead - theta_1). Where the lead point would move sideways or against
// the driving direction (|delta| >= 90 degrees) the chain cannot follow: RearGuideError names
// the guide arc length and point.
//
// Oracles (tests/geom/rear_guide_test.cpp): a single unit on a circle (rear radius r => front
// sqrt(r^2 + L^2)); driving the solved lead path with solve() reproduces the guide path (forward:
// to 1e-6 m; reverse: the error growth along the path is reported).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

inline constexpr int kJetOrder = 6;
inline constexpr double kKinkLength = 1e-7;

struct RearGuideError : std::runtime_error {
  RearGuideError(std::string what, double u_at, Vec2 at)
      : std::runtime_error(std::move(what)), u(u_at), where(at) {}
  double u;    ///< guide arc length, metres
  Vec2 where;  ///< guide point, metres
};

struct RearGuided {
  Path lead;                               ///< the lead point's path
  std::vector<double> initial_headings;    ///< unit headings at the start, radians
  std::vector<double> guide_u;             ///< the samples: guide arc length, metres
  std::vector<double> lead_s;              ///< lead arc length at each sample, metres
  std::vector<double> steer;               ///< steering angle at each sample, radians (+ left)
  std::vector<std::vector<double>> theta;  ///< headings per sample, per unit
  std::vector<std::string> notes;
  double resimulation_error = 0;  ///< metres: largest rear-axle distance from the guide when
                                  ///< the lead path is driven with solve() (tolerance 1e-10)
};

/// Solves the lead path that puts the last unit's rear axle on `guide`. `step` is the largest
/// sample spacing along the guide (metres). Throws RearGuideError, std::invalid_argument.
RearGuided solve_rear_guided(const Vehicle& vehicle, const Path& guide, double step = 0.05);

}  // namespace offtrack::geom

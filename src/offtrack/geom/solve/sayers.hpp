// Internal: Sayers' 1986 numerical offtracking method (eqs. (10)-(23), flow chart Fig. 5).
#pragma once

#include <memory>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom::detail {

/// Steps the lead point by `step` metres along the path (shorter at the end and at cusps),
/// updating each unit as Sayers' program did: rear-axle curvature from eq. (13), each rear axle
/// moved along a circular arc (eqs. (14)-(17)) by the distance s_j that puts it a wheelbase from
/// its new front point (eqs. (18)-(23), with the previous s_j inside delta), heading advanced by
/// s_j rho_j (eq. (6)). First order accurate in the step (its chord/arc errors are O(step^2) per
/// step); see the convergence test. Works in CCW-positive axes (eq. (13) is odd in all angles and
/// curvatures, so it holds unchanged under Sayers' mirror convention).
std::shared_ptr<const TrajectoryModel> solve_sayers(const Vehicle& vehicle, const Path& path,
                                                    std::vector<double> theta, double step);

}  // namespace offtrack::geom::detail

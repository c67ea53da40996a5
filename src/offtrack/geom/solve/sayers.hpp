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
/// its new front point (eqs. (18)-(23), with the previous s_j inside delta; eq. (21)'s root is
/// the one near the previous s_j, which is the printed minus root throughout, pushed or not).
///
/// One change from the paper: the new heading is the direction from the new rear axle to its
/// front point (the rigid-body relation eq. (20) rests on), not eq. (6)'s theta_j + s_j rho_j.
/// As printed, the method breaks down where a unit's axle stops and reverses: there the
/// denominator 1 - lambda_i rho_i tan(theta_i - theta_j) of eq. (13) crosses zero, rho_j is
/// unbounded while s_j -> 0, and the step-start rho_j times the step-end s_j misses the turn
/// of the unit by O(1); reversing then amplifies the heading's departure from the chord
/// (Table 1 vehicle, 41-ft radius, 1080 degrees, 1-ft step: trailer axle 0.30 ft off at
/// s = 386 ft, 3.8 ft at 450 ft, 66 ft at 500 ft, the pushed interval in 8 fragments). With the
/// chord heading the same run stays within 0.06 ft and the error falls at least twice per halving
/// of the step (about fourfold away from the axle reversals: the arc's chord direction is then
/// O(step^2) accurate); see tests/geom/sayers_test.cpp. Works in CCW-positive axes (eq. (13)
/// is odd in all angles and curvatures, so it holds unchanged under Sayers' mirror convention).
std::shared_ptr<const TrajectoryModel> solve_sayers(const Vehicle& vehicle, const Path& path,
                                                    std::vector<double> theta, double step);

}  // namespace offtrack::geom::detail

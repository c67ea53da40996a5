// Radii of a turning template about a turn centre, beyond the tracks of the swept path: the
// steady radii of unit 1 on an arc (closed form) and the closest approach of the inner rear
// wheels (every unit's effective rear axle) to the centre.
//
// Steady state of unit 1 with its lead point on a circle of radius CTR > L (wheelbase L): the rear
// axle runs on r = sqrt(CTR^2 - L^2) and the unit's axis is tangent there, so a body point x ahead
// of the rear axle and y outboard of the axis runs on sqrt((r + y)^2 + x^2) (exact). The outer
// front wheel is (x, y) = (L, t/2), the outer front overhang corner (L + front_overhang, w/2).
//
// Inner rear wheel path: the point R_j + (t_j/2) n_j on the turn's inner side, n_j the unit's
// left normal times the turn side, for every unit j (the effective rear axle, where the
// kinematics put the wheels; a physical tandem behind or ahead of it runs outboard of it). Its
// distance to the centre is minimised over the chords between the states at the sweep's samples:
// the chord bound of SweptPath::tolerance holds for these points too (swept.hpp), so the result
// is within that tolerance of the continuous path's closest approach.
#pragma once

#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::geom {

/// Steady radius (metres) of a point of unit 1, x ahead of its rear axle and y outboard of its
/// axis (metres), on an arc of radius ctr. Returns 0 when ctr <= L (no steady state).
double steady_radius(const Unit& first, double ctr, double x, double y);

/// Closest approach (metres) of any unit's inner rear wheel (tyre face at track/2 on the side
/// `turn_side`: +1 left, -1 right) to `centre` over the whole maneuver, sampled at swept.samples.
double inner_rear_wheel_radius(const Trajectory& trajectory, const SweptPath& swept,
                               const Vec2& centre, int turn_side);

}  // namespace offtrack::geom

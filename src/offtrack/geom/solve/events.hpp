// Events along a solved maneuver (steering lock, jackknife, pushed backwards): what they are, how
// they are found, and the one wording of each, used by every output (stderr warnings, JSON
// "message", the sheet's title block).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

class Trajectory;

enum class EventKind {
  steering_lock,       ///< |steer| above unit 1's max_steer
  articulation_limit,  ///< |articulation| above the coupling's max_articulation (jackknife)
  pushed_backwards,    ///< a rear axle moves against the driving direction (Sayers 1986, Fig. 13)
};

/// An interval of s over which a condition holds.
struct Event {
  EventKind kind{};
  std::size_t unit = 0;  ///< 0-based unit (for articulation: the unit ahead of the coupling)
  double s_begin = 0.0;  ///< metres
  double s_end = 0.0;    ///< metres
  double peak = 0.0;     ///< largest |steer| or |articulation| (radians) or most negative
                         ///< sigma * w (m/m) over the interval
  double limit = 0.0;    ///< the limit exceeded (radians), 0 for pushed_backwards
};

/// Scans a trajectory for events (steering lock, articulation limit, pushed backwards), locating
/// each interval's ends to within `resolution` metres of s.
std::vector<Event> detect_events(const Trajectory& trajectory, double resolution = 1e-6);

/// The JSON name of an event kind ("steering_lock", "articulation_limit", "pushed_backwards").
std::string_view kind_name(EventKind kind);

/// The diagnostic sentence, s in `unit` (metres_per_unit metres each) to 3 decimals and angles in
/// degrees to 2 ("steering lock exceeded from s = 1.000 m to 2.000 m: needs 40.00 deg, lock is
/// 35.00 deg (tractor)").
std::string describe(const Event& event, const Vehicle& vehicle, double metres_per_unit = 1.0,
                     std::string_view unit = "m");

/// The short line of a drawing's notes ("Steering lock exceeded: needs 40.0°, lock 35.0° (s = A
/// to B)"), angles to 1 decimal, with each s written by `length` (metres in).
std::string headline(const Event& event, const Vehicle& vehicle,
                     const std::function<std::string(double metres)>& length);

/// A plan point in a message, metres to the millimetre: "(12.345, -6.789)".
std::string format_xy(const Vec2& p);

}  // namespace offtrack::geom

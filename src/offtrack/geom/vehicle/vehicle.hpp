// A vehicle as a chain of rigid units, each a "bicycle" (Sayers 1986, Fig. 2): unit j has a front
// point F_j (the steered axle for j = 1, the hitch of unit j-1 otherwise) and an effective rear
// axle R_j a wheelbase L_j behind it; the next unit is coupled at the hitch H_j, a signed offset
// lambda_j forward of R_j (negative: behind the rear axle).
//
// Unit-local coordinates: x forward from the effective rear axle along the unit's axis, y to the
// LEFT (Sayers uses y to the right; his Py values change sign when encoded). The body rectangle
// runs from x = L + front_overhang back over `length`; it spans y in [-width/2, width/2].
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {

/// How a unit's effective rear axle is steered (geom/vehicle/kinematics.hpp gives the rolling
/// constraint of each mode, geom/theory/steady.hpp its steady state on a circle).
enum class SteerMode {
  none,     ///< a fixed axle: the rear axle R_j rolls along the unit axis
  self,     ///< a castor axle `at` metres behind the front point, free up to `lock`, then rigid
  command,  ///< R_j rolls at phi = -gain x articulation of the unit's front coupling (units 2..)
  rear,     ///< R_j rolls at phi = -gain x the front steer angle (unit 1 only: rear steer)
};

/// The steered axle of a unit. The angles are those of the axle's rolling direction relative to
/// the unit axis, radians, counter-clockwise positive; a positive gain steers AGAINST the front
/// (the rear swings out, as command and rear steering do to cut offtracking).
struct AxleSteer {
  SteerMode mode = SteerMode::none;
  double gain = 0.0;           ///< command: k (of the articulation); rear: r (of the steer); any
                               ///< finite value, |gain| x 180 deg < 90 deg unless `lock` is given
  std::optional<double> lock;  ///< |phi| limit, radians in (0, pi/2); required for self
  double at = 0.0;             ///< self: castor axle position behind the front point, metres > 0
  bool steered() const { return mode != SteerMode::none; }
};

struct Unit {
  std::string name;
  double wheelbase = 0.0;       ///< L_j, metres, > 0: front point to effective rear axle
  double hitch = 0.0;           ///< lambda_j, metres: coupling to the next unit, + forward of R_j
  double width = 0.0;           ///< body width, metres, > 0
  double front_overhang = 0.0;  ///< body front ahead of the front point, metres (< 0: behind it)
  double length = 0.0;          ///< body length, metres, > 0
  double track = 0.0;           ///< axle width, outer tyre face to outer tyre face, metres, > 0;
                                ///< wheel paths are traced at y = +-track/2
  std::vector<double> axles;    ///< physical axle positions behind the front point, metres (drawing
                                ///< only; empty: one axle at the front point (unit 1) and one at L)
  std::optional<double> tyre_width;  ///< metres in (0, track/2]: one tyre (or a dual set) across
                                     ///< the axle, inward from the outer face; none: the default
                                     ///< of geom/swept/overrun.hpp
  std::optional<double> max_steer;   ///< steering lock, radians in (0, pi/2) (unit 1 only)
  std::optional<double> max_articulation;  ///< limit of |theta_j - theta_{j+1}|, radians in (0, pi]
  AxleSteer steer;                         ///< the effective rear axle's steering (default: fixed)

  /// Body extent along the unit axis, measured from the effective rear axle (metres).
  double body_front_x() const { return wheelbase + front_overhang; }
  double body_rear_x() const { return wheelbase + front_overhang - length; }
};

struct Vehicle {
  std::string name;
  std::string source;       ///< provenance of the dimensions
  std::vector<Unit> units;  ///< unit 1 first; at least one

  std::size_t size() const { return units.size(); }
  /// True if any unit has a steered rear axle (SteerMode other than none).
  bool any_steered() const;
};

/// Throws std::invalid_argument naming the unit and quantity if any dimension is non-finite or out
/// of range (see the field comments).
void validate(const Vehicle& vehicle);

// ---- Geometry of a unit at a state (VehicleState: geom/solve/trajectory.hpp)
// ------------------------

struct VehicleState;

/// Physical axle positions of a unit, metres behind its front point, sorted frontmost first:
/// Unit::axles if given, else {0, L} for the first unit (steered axle and effective rear axle)
/// and {L} for the others.
std::vector<double> physical_axles(const Unit& unit, bool first);

/// The world position (metres) of the point (x, y) of unit j's local frame (x forward from the
/// effective rear axle, y to the left) at `state`: R_j + x e_j + y n_j.
Vec2 unit_point(const VehicleState& state, std::size_t j, double x, double y);

/// Body rectangle of unit j (0-based) at a state, metres, counter-clockwise starting at the
/// front-left corner: front-left, rear-left, rear-right, front-right. Unit-local x runs forward
/// from the effective rear axle over [body_rear_x(), body_front_x()], y left over +-width/2.
std::array<Vec2, 4> body_corners(const Vehicle& vehicle, const VehicleState& state, std::size_t j);

}  // namespace offtrack::geom

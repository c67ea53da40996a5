// The swept path of a maneuver: the envelope (union of every body rectangle over the motion) and
// the tracks of named points (wheels, body corners, lead point, hitches).
//
// Envelope: the union, over the maneuver, of each unit's body rectangle. Between consecutive
// samples s_k, s_{k+1} each unit contributes the convex hull of its two rectangles; the union is
// taken with Clipper (libpolyclipping) in integer coordinates of kEnvelopeScale units per metre.
// Error bound (Hausdorff distance to the continuous swept area) <= tolerance: every body point
// moves along a C2 curve, and over a sample interval of h metres of lead travel it deviates from
// the chord between its end positions by at most h^2/8 * max|d^2 P/ds^2|; the sampling step is
// chosen from the trajectory so that this stays below the tolerance (with a safety factor 2 for
// the sampled estimate of the second derivative), and the hull of the two rectangles contains
// every chord. Rounding to the integer grid adds at most 0.5/kEnvelopeScale m.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geom/trajectory.hpp"
#include "geom/vec.hpp"

namespace offtrack::geom {

/// Clipper integer units per metre for the envelope: 1 unit = 1 micrometre.
inline constexpr double kEnvelopeScale = 1e6;

using Ring = std::vector<Vec2>;  ///< closed implicitly (last point != first), metres

/// A polygon with holes: outer ring counter-clockwise, holes clockwise.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

enum class TrackKind {
  lead_point,   ///< the lead point (centre of the steered front axle)
  wheel,        ///< a wheel: outer face of the tyre, at y = +-track/2 on a physical axle
  body_corner,  ///< a corner of a unit's body rectangle
  hitch,        ///< the hitch of a unit (front point of the next)
};

/// The path of one named point.
struct Track {
  TrackKind kind{};
  std::size_t unit = 0;  ///< 0-based unit
  int axle = -1;         ///< wheels: index into the unit's physical axles (0 = frontmost)
  int side = 0;          ///< +1 left, -1 right (wheels and corners), 0 on the axis
  bool front = false;    ///< corners: front (true) or rear (false)
  std::string name;      ///< e.g. "unit 1 left front wheel", "unit 2 right rear corner"
  std::vector<double> s; ///< lead-path arc lengths of the samples, metres
  std::vector<Vec2> points;  ///< positions, metres
};

struct SweptPathOptions {
  double tolerance = 0.005;  ///< envelope and track error bound, metres at full scale (> 0)
};

struct SweptPath {
  std::vector<PolygonWithHoles> envelope;  ///< the swept area, metres
  double area = 0.0;                       ///< m^2 (outer minus holes)
  std::vector<Track> tracks;               ///< every wheel, corner, the lead point, each hitch
  std::vector<double> samples;             ///< the s values used, metres
  double tolerance = 0.0;                  ///< the bound achieved, metres

  /// The standard template set (Track pointers into `tracks`), given the turn side: +1 the
  /// maneuver turns left (outer side is the vehicle's right), -1 right.
  const Track& outer_front_corner(int turn_side) const;  ///< the front-overhang path (unit 1)
  const Track& outer_front_wheel(int turn_side) const;   ///< unit 1, frontmost axle
  const Track& inner_rear_wheel(int turn_side) const;    ///< last unit, rearmost axle
};

/// Physical axle positions of a unit, metres behind its front point (Unit::axles, or the
/// default: the front point and the effective rear axle for unit 1, the effective axle otherwise).
std::vector<double> physical_axles(const Unit& unit, bool first);

/// Body rectangle of unit j at a state, counter-clockwise: front-left, rear-left, rear-right,
/// front-right... (see swept.cpp for the exact order), metres.
std::array<Vec2, 4> body_corners(const Vehicle& vehicle, const VehicleState& state, std::size_t j);

/// Throws std::invalid_argument for a non-positive or non-finite tolerance.
SweptPath sweep(const Trajectory& trajectory, const SweptPathOptions& options = {});

}  // namespace offtrack::geom

// The AASHTO minimum-turn maneuver. See design_turn.hpp.
#include "geom/design_turn.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace offtrack::geom {

double ctr_for_outer_wheel_radius(const Unit& first, double outer_wheel_radius) {
  const double L = first.wheelbase, half = 0.5 * first.track;
  const double rw = outer_wheel_radius;
  if (!(std::isfinite(rw) && rw > 0))
    throw std::invalid_argument("design turn: outer front wheel radius must be positive");
  const double q2 = rw * rw - L * L;
  if (q2 <= 0 || std::sqrt(q2) <= half)
    throw std::invalid_argument(fmt::format(
        "design turn: an outer front wheel radius of {:.3f} m is too small for a wheelbase of "
        "{:.3f} m and a track of {:.3f} m",
        rw, L, first.track));
  const double rear = std::sqrt(q2) - half;  // steady radius of the rear axle
  return std::sqrt(rear * rear + L * L);
}

Path design_turn_path(const Vehicle& vehicle, const DesignTurn& turn) {
  validate(vehicle);
  const double ctr = ctr_for_outer_wheel_radius(vehicle.units.front(), turn.outer_wheel_radius);
  std::vector<Segment> segments{make_straight(turn.approach), make_arc(ctr, turn.angle, turn.left)};
  if (turn.exit > 0) segments.push_back(make_straight(turn.exit));
  return Path({{0.0, 0.0}, pi / 2}, std::move(segments));
}

}  // namespace offtrack::geom

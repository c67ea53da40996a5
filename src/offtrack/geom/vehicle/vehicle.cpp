// Vehicle validation and the geometry of a unit at a state. See vehicle.hpp.
#include "offtrack/geom/vehicle/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"

namespace offtrack::geom {

void validate(const Vehicle& vehicle) {
  if (vehicle.units.empty()) throw std::invalid_argument("vehicle: needs at least one unit");
  for (std::size_t j = 0; j < vehicle.units.size(); ++j) {
    const Unit& u = vehicle.units[j];
    const std::string who = "vehicle unit " + std::to_string(j + 1) + " (" + u.name + "): ";
    auto positive = [&](double v, const char* what) {
      if (!(std::isfinite(v) && v > 0))
        throw std::invalid_argument(who + what + " must be positive and finite");
    };
    positive(u.wheelbase, "wheelbase");
    positive(u.width, "width");
    positive(u.length, "length");
    positive(u.track, "track");
    if (u.tyre_width &&
        !(std::isfinite(*u.tyre_width) && *u.tyre_width > 0 && *u.tyre_width <= u.track / 2))
      throw std::invalid_argument(who + "tyre width must lie in (0, track / 2]");
    if (!std::isfinite(u.hitch)) throw std::invalid_argument(who + "hitch must be finite");
    if (!std::isfinite(u.front_overhang))
      throw std::invalid_argument(who + "front_overhang must be finite");
    for (double a : u.axles)
      if (!(std::isfinite(a) && a >= 0))
        throw std::invalid_argument(who + "axle positions must be finite and >= 0");
    if (u.max_steer) {
      if (j != 0) throw std::invalid_argument(who + "only the first unit is steered");
      if (!(*u.max_steer > 0 && *u.max_steer < pi / 2))
        throw std::invalid_argument(who + "max steer must lie in (0, 90) degrees");
    }
    if (u.max_articulation) {
      if (j + 1 == vehicle.units.size())
        throw std::invalid_argument(who + "the last unit has no coupling to limit");
      if (!(*u.max_articulation > 0 && *u.max_articulation <= pi))
        throw std::invalid_argument(who + "max articulation must lie in (0, 180] degrees");
    }
  }
}

Vec2 unit_point(const VehicleState& state, std::size_t j, double x, double y) {
  const double th = state.theta[j];
  return state.rear[j] + x * unit(th) + y * left_normal(th);
}

std::vector<double> physical_axles(const Unit& unit, bool first) {
  std::vector<double> a = unit.axles;
  if (a.empty()) {
    if (first) a.push_back(0.0);
    a.push_back(unit.wheelbase);
  }
  std::sort(a.begin(), a.end());
  return a;
}

std::array<Vec2, 4> body_corners(const Vehicle& vehicle, const VehicleState& state, std::size_t j) {
  const Unit& u = vehicle.units[j];
  const double xf = u.body_front_x(), xr = u.body_rear_x(), hw = 0.5 * u.width;
  return {unit_point(state, j, xf, hw), unit_point(state, j, xr, hw), unit_point(state, j, xr, -hw),
          unit_point(state, j, xf, -hw)};
}

}  // namespace offtrack::geom

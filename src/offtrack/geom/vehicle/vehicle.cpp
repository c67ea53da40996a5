// Vehicle validation and the geometry of a unit at a state. See vehicle.hpp.
#include "offtrack/geom/vehicle/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"

namespace offtrack::geom {
namespace {

// The steered axle's modes and their ranges (vehicle.hpp, kinematics.hpp).
void validate_steer(const AxleSteer& st, std::size_t j, double wheelbase, const std::string& who) {
  if (!st.steered()) return;
  if (st.lock && !(*st.lock > 0 && *st.lock < pi / 2))
    throw std::invalid_argument(who + "steer lock must lie in (0, 90) degrees");
  switch (st.mode) {
    case SteerMode::self:
      if (!st.lock) throw std::invalid_argument(who + "a self-steering axle needs its lock");
      if (!(std::isfinite(st.at) && st.at > 0))
        throw std::invalid_argument(
            who +
            "a self-steering axle's position behind the front point must be positive "
            "(the front point of the first unit is its steered front axle)");
      if (st.at == wheelbase)
        throw std::invalid_argument(
            who +
            "a self-steering axle cannot be the effective rear axle itself (the fixed "
            "axles set the wheelbase)");
      return;
    case SteerMode::command:
      if (j == 0)
        throw std::invalid_argument(
            who +
            "command steering follows the articulation of the unit's front coupling; the "
            "first unit has none (use rear steering)");
      break;
    case SteerMode::rear:
      if (j != 0)
        throw std::invalid_argument(
            who +
            "rear steering follows the front steer angle: first unit only (use command "
            "steering on a trailer)");
      break;
    case SteerMode::none:
      return;
  }
  if (!std::isfinite(st.gain)) throw std::invalid_argument(who + "steer gain must be finite");
  // phi = -gain x an angle wrapped to (-pi, pi]: without a lock it must stay short of 90 degrees,
  // where tan(phi) and with it the rolling constraint is singular.
  if (!st.lock && std::abs(st.gain) * pi >= pi / 2)
    throw std::invalid_argument(
        who + "steer gain " + std::to_string(st.gain) +
        " can turn the axle to 90 degrees (|gain| x 180 >= 90), where the chain is singular; "
        "give the axle a lock below 90 degrees or |gain| < 0.5");
}

}  // namespace

bool Vehicle::any_steered() const {
  return std::any_of(units.begin(), units.end(), [](const Unit& u) { return u.steer.steered(); });
}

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
    validate_steer(u.steer, j, u.wheelbase, who);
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

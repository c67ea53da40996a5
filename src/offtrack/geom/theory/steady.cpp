// Steady-state radii by repeated Pythagoras: Sayers 1986 eqs. (1)-(3). See steady.hpp.
#include "offtrack/geom/theory/steady.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace offtrack::geom {

SteadyState steady_state(const Vehicle& vehicle, double radius) {
  if (!(std::isfinite(radius) && radius > 0))
    throw std::invalid_argument("steady: radius must be positive and finite");
  SteadyState out;
  out.radius = radius;
  double front2 = radius * radius;  // squared radius of the current unit's front point
  for (std::size_t j = 0; j < vehicle.units.size(); ++j) {
    const Unit& u = vehicle.units[j];
    const double r2 = front2 - u.wheelbase * u.wheelbase;  // eq. (1) / (3)
    if (r2 < 0) {
      out.feasible = false;
      out.failing_unit = j;
      out.reason = fmt::format(
          "unit {} ({}) has no steady state: its front point runs on a radius of {:.4g} m, shorter "
          "than its wheelbase {:.4g} m, so it is eventually pushed backwards",
          j + 1, u.name, std::sqrt(front2), u.wheelbase);
      return out;
    }
    out.axle_radii.push_back(std::sqrt(r2));
    if (j + 1 < vehicle.units.size()) {
      front2 = r2 + u.hitch * u.hitch;  // eq. (2)
      out.hitch_radii.push_back(std::sqrt(front2));
    }
  }
  out.offtracking = radius - out.axle_radii.back();
  return out;
}

}  // namespace offtrack::geom

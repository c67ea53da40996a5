// Turning-circle specifications to CTR. See turning_circle.hpp.
#include "offtrack/geom/path/turning_circle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {
namespace {

void require_fixed_rear(const Unit& first, const char* what) {
  if (first.steer.steered())
    throw std::invalid_argument(fmt::format(
        "{}: the closed form is for a fixed rear axle; unit 1 ({}) has a steered one (give `ctr`)",
        what, first.name));
}

/// The body's outer corner farthest from the rear-axle line, metres (turning_circle.hpp: X).
double corner_reach(const Unit& first) {
  return std::max(std::abs(first.body_front_x()), std::abs(first.body_rear_x()));
}

}  // namespace

double ctr_for_kerb_to_kerb(const Unit& first, double diameter) {
  require_fixed_rear(first, "kerb-to-kerb turning circle");
  const double rw = 0.5 * diameter, L = first.wheelbase, half = 0.5 * first.track;
  if (!(std::isfinite(rw) && rw > std::hypot(L, half)))
    throw std::invalid_argument(fmt::format(
        "kerb-to-kerb turning circle of {:.3f} m is smaller than the vehicle allows: the outer "
        "front tyre cannot run inside {:.3f} m (wheelbase {:.3f} m, track {:.3f} m)",
        diameter, 2 * std::hypot(L, half), L, first.track));
  const double r = std::sqrt(rw * rw - L * L) - half;
  return std::hypot(r, L);
}

double ctr_for_wall_to_wall(const Unit& first, double diameter) {
  require_fixed_rear(first, "wall-to-wall turning circle");
  const double rb = 0.5 * diameter, X = corner_reach(first), hw = 0.5 * first.width;
  if (!(std::isfinite(rb) && rb > std::hypot(X, hw)))
    throw std::invalid_argument(fmt::format(
        "wall-to-wall turning circle of {:.3f} m is smaller than the vehicle allows: its body "
        "cannot turn inside {:.3f} m (outer corner {:.3f} m from the rear axle, width {:.3f} m)",
        diameter, 2 * std::hypot(X, hw), X, first.width));
  const double r = std::sqrt(rb * rb - X * X) - hw;
  return std::hypot(r, first.wheelbase);
}

double ctr_for_cramp_angle(const Unit& first, double cramp) {
  require_fixed_rear(first, "cramp angle");
  if (!(cramp > 0 && cramp < pi / 2))
    throw std::invalid_argument("cramp angle must lie in (0, 90) degrees");
  const double L = first.wheelbase;
  const double r = L / std::tan(cramp) + 0.5 * first.track;
  return std::hypot(r, L);
}

double wall_to_wall_for_ctr(const Unit& first, double ctr) {
  require_fixed_rear(first, "wall-to-wall turning circle");
  const double L = first.wheelbase;
  if (!(std::isfinite(ctr) && ctr > L))
    throw std::invalid_argument("wall-to-wall turning circle: the CTR must exceed the wheelbase");
  const double r = std::sqrt(ctr * ctr - L * L);
  return 2 * std::hypot(corner_reach(first), r + 0.5 * first.width);
}

}  // namespace offtrack::geom

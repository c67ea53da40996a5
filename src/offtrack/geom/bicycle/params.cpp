#include "offtrack/geom/bicycle/params.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace offtrack::geom {

double BicycleParams::d() const {
  return (R_f + r_f) * std::sin(lambda) - c * std::cos(lambda);
}

void validate(const BicycleParams& p) {
  auto fail = [](const char* name, double v, const char* rule) {
    throw std::invalid_argument(fmt::format("bicycle parameter {} = {} {}", name, v, rule));
  };
  const double all[] = {p.w, p.c, p.lambda, p.R_r, p.r_r, p.R_f, p.r_f};
  const char* names[] = {"w", "c", "lambda", "R_r", "r_r", "R_f", "r_f"};
  for (int i = 0; i < 7; ++i)
    if (!std::isfinite(all[i])) fail(names[i], all[i], "is not a finite number");
  if (!(p.w > 0)) fail("w", p.w, "must be positive (wheelbase)");
  if (!(p.R_r > 0)) fail("R_r", p.R_r, "must be positive (rear wheel radius)");
  if (!(p.R_f > 0)) fail("R_f", p.R_f, "must be positive (front wheel radius)");
  if (!(p.r_r >= 0)) fail("r_r", p.r_r, "must be >= 0 (rear crown radius; 0 = knife edge)");
  if (!(p.r_f >= 0)) fail("r_f", p.r_f, "must be >= 0 (front crown radius; 0 = knife edge)");
  if (!(p.r_r < p.R_r)) fail("r_r", p.r_r, "must be smaller than the rear wheel radius R_r");
  if (!(p.r_f < p.R_f)) fail("r_f", p.r_f, "must be smaller than the front wheel radius R_f");
  if (!(std::abs(p.lambda) < 0.5 * std::numbers::pi))
    fail("lambda", p.lambda, "must lie in (-pi/2, pi/2) rad (caster angle from the vertical)");
}

}  // namespace offtrack::geom

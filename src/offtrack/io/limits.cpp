// Physical ranges of input quantities. See limits.hpp.
#include "offtrack/io/limits.hpp"

#include <fmt/format.h>

#include <cmath>

namespace offtrack::io::limits {
namespace {

std::string given(double value, double to_m) {
  if (to_m == 1.0) return fmt::format("{} m", value);
  if (to_m == 0.3048) return fmt::format("{} ft = {} m", value, value * to_m);
  return fmt::format("{} x {} m = {} m", value, to_m, value * to_m);  // a plan's unit (mm, in)
}

}  // namespace

std::string format_metres(double metres) {
  if (metres >= 1000.0) return fmt::format("{:g} km", metres / 1000.0);
  if (metres > 0 && metres < 0.01) return fmt::format("{:g} mm", metres * 1000.0);
  return fmt::format("{:g} m", metres);
}

std::string length_problem(double value, double to_m, Range range) {
  const double m = value * to_m;
  if (std::isfinite(m) && m >= range.lo && m <= range.hi) return {};
  return fmt::format("must be a length of {} to {} (got {})", format_metres(range.lo),
                     format_metres(range.hi), given(value, to_m));
}

std::string offset_problem(double value, double to_m, double max_abs) {
  const double m = value * to_m;
  if (std::isfinite(m) && std::abs(m) <= max_abs) return {};
  return fmt::format("must be a finite length of at most {} either way (got {})",
                     format_metres(max_abs), given(value, to_m));
}

double reduce_degrees(double degrees) {
  double r = std::fmod(degrees, 360.0);  // exact, in (-360, 360)
  if (r > 180.0) r -= 360.0;             // exact: both in [180, 360]
  if (r <= -180.0) r += 360.0;
  return r;
}

}  // namespace offtrack::io::limits

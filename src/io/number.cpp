#include "io/number.hpp"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

namespace offtrack::io {

std::string format_number(double x) {
  assert(std::isfinite(x) && "format_number: callers must not produce nan or inf");
  if (x == 0) x = 0.0;  // -0 -> 0
  // fmt's "{}" for double is the shortest round-trip form (Dragonbox), independent of the locale.
  return fmt::format("{}", x);
}

}  // namespace offtrack::io

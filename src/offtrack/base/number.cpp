#include "offtrack/base/number.hpp"

#include <fmt/format.h>

#include <cmath>

namespace offtrack {

std::string format_number(double x) {
  if (!std::isfinite(x))
    throw NonFiniteOutput(fmt::format("a non-finite number ({}) reached the output", x));
  if (x == 0) x = 0.0;  // -0 -> 0
  // fmt's "{}" for double is the shortest round-trip form (Dragonbox), independent of the locale.
  return fmt::format("{}", x);
}

}  // namespace offtrack

#include "cli/options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/error.hpp"

namespace offtrack::cli {

double require_positive(double value, std::string_view option, std::string_view what) {
  if (!(std::isfinite(value) && value > 0))
    throw io::InputError({}, std::string(option),
                         fmt::format("must be a positive, finite {} (got {})", what, value));
  return value;
}

io::Units choose_units(const std::string& text, io::Units fallback) {
  if (text.empty()) return fallback;
  if (auto u = io::parse_units(text)) return *u;
  throw io::InputError({}, "--units", fmt::format("must be m or ft (got {})", text));
}

void warn(std::string_view message) {
  fmt::print(stderr, "offtrack: warning: {}\n", message);
}

void note(std::string_view message) {
  fmt::print(stderr, "offtrack: note: {}\n", message);
}

}  // namespace offtrack::cli

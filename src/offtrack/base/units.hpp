// Length units of input files and output: metres or international feet.
//
// Feet exist only at the edges (input files, printed output); everything inside is metres.
// 1 ft = 0.3048 m exactly.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace offtrack {

enum class Units { m, ft };

/// Metres per one unit of length: 1 for m, 0.3048 for ft (exact).
constexpr double metres_per(Units u) {
  return u == Units::ft ? 0.3048 : 1.0;
}

/// "m" or "ft".
constexpr std::string_view unit_symbol(Units u) {
  return u == Units::ft ? "ft" : "m";
}

/// Parses "m" or "ft"; nullopt for anything else.
inline std::optional<Units> parse_units(std::string_view text) {
  if (text == "m") return Units::m;
  if (text == "ft") return Units::ft;
  return std::nullopt;
}

}  // namespace offtrack

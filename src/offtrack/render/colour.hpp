// Colours with alpha, as written in style files: "#RRGGBB" or "#RRGGBBAA" (hex, either case), or
// "none" (fully transparent). Components are 8-bit, 0..255; alpha 255 is opaque, 0 invisible.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace offtrack::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;  ///< 0..255 each; a = 255 opaque

  bool visible() const { return a != 0; }
  bool operator==(const Rgba&) const = default;
};

/// Parses "#RRGGBB", "#RRGGBBAA" or "none"; nullopt for anything else (callers word the error).
std::optional<Rgba> parse_colour(std::string_view text);

/// "#rrggbbaa" (lower case, always 8 digits).
std::string to_string(const Rgba& c);

}  // namespace offtrack::render

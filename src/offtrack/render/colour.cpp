#include "offtrack/render/colour.hpp"

#include <fmt/format.h>

namespace offtrack::render {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<Rgba> parse_colour(std::string_view text) {
  if (text == "none") return Rgba{0, 0, 0, 0};
  if (!(text.size() == 7 || text.size() == 9) || text[0] != '#') return std::nullopt;
  std::uint8_t v[4] = {0, 0, 0, 255};
  for (std::size_t i = 0; 1 + 2 * i < text.size(); ++i) {
    const int hi = hex_digit(text[1 + 2 * i]);
    const int lo = hex_digit(text[2 + 2 * i]);
    if (hi < 0 || lo < 0) return std::nullopt;
    v[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return Rgba{v[0], v[1], v[2], v[3]};
}

std::string to_string(const Rgba& c) {
  return fmt::format("#{:02x}{:02x}{:02x}{:02x}", c.r, c.g, c.b, c.a);
}

}  // namespace offtrack::render

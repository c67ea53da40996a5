// The pHYs chunk. See png_phys.hpp.
#include "offtrack/render/png_phys.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace offtrack::render::detail {

namespace {

constexpr std::string_view signature("\x89PNG\r\n\x1a\n", 8);

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFF);
}

std::uint32_t get_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

}  // namespace

unsigned long png_crc(const std::string& bytes) {
  // Reflected CRC-32, polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF.
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (char ch : bytes) c = table[(c ^ static_cast<unsigned char>(ch)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string with_png_phys(const std::string& png, double dpi) {
  // Signature (8 bytes), then IHDR: length 13, "IHDR", 13 bytes of data, CRC: 33 bytes in all.
  constexpr std::size_t ihdr_end = 8 + 4 + 4 + 13 + 4;
  if (png.size() < ihdr_end || std::string_view(png).substr(0, 8) != signature ||
      get_u32(png, 8) != 13 || png.compare(12, 4, "IHDR") != 0)
    throw std::invalid_argument("with_png_phys: not a PNG stream starting with IHDR");
  for (std::size_t at = ihdr_end; at + 8 <= png.size();) {
    const std::string_view type = std::string_view(png).substr(at + 4, 4);
    if (type == "IDAT") break;
    if (type == "pHYs") throw std::invalid_argument("with_png_phys: the PNG has a pHYs chunk");
    at += 12 + get_u32(png, at);
  }
  if (!(dpi > 0) || !std::isfinite(dpi))
    throw std::invalid_argument("with_png_phys: dpi must be positive");
  // Pixels per metre: 1 inch = 0.0254 m exactly. 200 dpi -> 7874 (199.9996 dpi read back).
  const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::string chunk = "pHYs";
  put_u32(chunk, ppm);
  put_u32(chunk, ppm);
  chunk += '\x01';  // unit: the metre
  std::string out = png.substr(0, ihdr_end);
  put_u32(out, 9);
  out += chunk;
  put_u32(out, static_cast<std::uint32_t>(png_crc(chunk)));
  out.append(png, ihdr_end, std::string::npos);
  return out;
}

}  // namespace offtrack::render::detail

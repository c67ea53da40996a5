#include "offtrack/render/colour_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace offtrack::render {

namespace {

// CIE Lab (D65) -> linear sRGB (IEC 61966-2-1 matrix).
std::array<double, 3> lab_to_linear_rgb(double L, double a, double b) {
  const double fy = (L + 16) / 116, fx = fy + a / 500, fz = fy - b / 200;
  auto finv = [](double t) {
    constexpr double e = 6.0 / 29.0;
    return t > e ? t * t * t : 3 * e * e * (t - 4.0 / 29.0);
  };
  const double X = 0.95047 * finv(fx), Y = finv(fy), Z = 1.08883 * finv(fz);
  return {3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
          0.0557 * X - 0.2040 * Y + 1.0570 * Z};
}

bool in_gamut(const std::array<double, 3>& c) {
  for (const double v : c)
    if (v < 0 || v > 1) return false;
  return true;
}

std::uint8_t encode(double linear) {
  const double v = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

}  // namespace

Rgba sequential_colour(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double L = 42 + 54 * t;
  const double hue = (285 - 190 * t) * std::numbers::pi / 180;  // blue-violet -> yellow
  const double chroma = 38 + 30 * t;
  auto rgb = [&](double C) { return lab_to_linear_rgb(L, C * std::cos(hue), C * std::sin(hue)); };
  double lo = 0, hi = chroma;
  if (!in_gamut(rgb(hi))) {
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (in_gamut(rgb(mid)) ? lo : hi) = mid;
    }
    hi = lo;
  }
  const auto c = rgb(hi);
  return {encode(c[0]), encode(c[1]), encode(c[2]), 255};
}

double lightness(const Rgba& c) {
  auto lin = [](std::uint8_t u) {
    const double v = u / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double Y = 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
  constexpr double e = 216.0 / 24389.0, k = 24389.0 / 27.0;
  return Y > e ? 116 * std::cbrt(Y) - 16 : k * Y;
}

RoleStyle colour_map_style(int k) {
  RoleStyle r;
  r.fill = sequential_colour(static_cast<double>(k) / (colour_map_size - 1));
  r.stroke = Rgba{0, 0, 0, 0};
  return r;
}

std::optional<int> colour_map_index(std::string_view role) {
  constexpr std::string_view prefix = "colour_map_";
  if (role.size() != prefix.size() + 2 || !role.starts_with(prefix)) return std::nullopt;
  const char a = role[prefix.size()], b = role[prefix.size() + 1];
  if (a < '0' || a > '9' || b < '0' || b > '9') return std::nullopt;
  const int k = 10 * (a - '0') + (b - '0');
  if (k >= colour_map_size) return std::nullopt;
  return k;
}

std::string colour_map_role(int k) {
  if (k < 0 || k >= colour_map_size)
    throw std::invalid_argument(fmt::format("colour map role {} out of range", k));
  return fmt::format("colour_map_{:02}", k);
}

std::string colour_map_band_role(int band, int bands) {
  if (bands < 1 || bands > colour_map_size || band < 0 || band >= bands)
    throw std::invalid_argument(
        fmt::format("colour map band {} of {} (at most {} bands)", band, bands, colour_map_size));
  if (bands == 1) return colour_map_role(0);
  return colour_map_role(static_cast<int>(
      std::lround(static_cast<double>(band) * (colour_map_size - 1) / (bands - 1))));
}

}  // namespace offtrack::render

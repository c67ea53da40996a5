// A sequential colour map for filled contour maps that survives greyscale printing: CIE L* rises
// linearly from 42 (dark blue-violet) to 96 (pale yellow) while the hue turns through teal and
// green (CIE LCh, D65), so the grey value of every colour is monotone in the data. Colours out of
// the sRGB gamut keep their L* and hue and lose chroma (bisection), so lightness stays exact
// before the 8-bit rounding (< 0.3 L* units).
//
// The style roles colour_map_00 .. colour_map_15 take these colours by default (style.cpp); a
// style file may override any of them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "offtrack/render/colour.hpp"
#include "offtrack/render/style.hpp"

namespace offtrack::render {

/// Number of colour-map roles (colour_map_00 .. colour_map_15).
inline constexpr int colour_map_size = 16;

/// The colour at t in [0, 1] (clamped): t = 0 darkest, t = 1 lightest.
Rgba sequential_colour(double t);

/// CIE L* (0..100) of an 8-bit sRGB colour (alpha ignored): the grey value a greyscale copy keeps.
double lightness(const Rgba& c);

/// The role of colour k (0 <= k < colour_map_size): "colour_map_07".
std::string colour_map_role(int k);

/// The role for band `band` of `bands` (0 <= band < bands <= colour_map_size), spread evenly over
/// the map: band 0 darkest, band bands-1 lightest.
std::string colour_map_band_role(int band, int bands);

/// The default style of role colour_map_k: filled with sequential_colour(k / 15), not stroked
/// (contour maps paint the bands upwards, so they leave no seams). Style files start these roles
/// from this, not from their [defaults].
RoleStyle colour_map_style(int k);

/// k for a role "colour_map_k" (two digits), nullopt for any other role.
std::optional<int> colour_map_index(std::string_view role);

}  // namespace offtrack::render

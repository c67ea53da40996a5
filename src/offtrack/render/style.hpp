// Style sheets: how each named ROLE is drawn, in paper units.
//
// A style maps every role in known_roles() to a RoleStyle. Units: line width, dash lengths, arrow
// length and hatch spacing in mm on paper; font size in pt (1/72 in); angles in degrees in files
// and radians here. Files are TOML (styles/NAME.toml), read by compose::read_style()
// (compose/style_file.hpp); render knows styles only as values.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "offtrack/render/colour.hpp"

namespace offtrack::render {

/// The DejaVu faces. regular, bold and mono are a role's font; serif and serif_italic set the
/// mathematics of marked-up text (math_text.hpp: upright signs, italic variables).
enum class FontFace { regular, bold, mono, serif, serif_italic };

/// Hatching applied to every Polygon and Circle of a role (in addition to the fill).
struct HatchStyle {
  double angle = 0.7853981633974483;  ///< radians CCW from +x on paper
  double spacing_mm = 2.0;            ///< > 0, mm on paper
};

struct RoleStyle {
  double line_width_mm = 0.25;  ///< > 0, mm on paper
  Rgba stroke{0, 0, 0, 255};    ///< alpha 0 ("none"): nothing stroked
  std::optional<Rgba> fill;     ///< nullopt: not filled (polygons, circles, arrowheads use stroke)
  std::vector<double> dash_mm;  ///< on/off lengths, mm on paper, each >= 0; empty = solid
  double font_size_pt = 8.0;    ///< > 0, pt
  FontFace font = FontFace::regular;
  double arrow_mm = 3.0;            ///< arrowhead length (dimensions), > 0 mm; width = length / 3
  std::optional<HatchStyle> hatch;  ///< hatch polygons and circles of this role
  Rgba text_colour{0, 0, 0, 255};   ///< colour of text and dimension labels
};

/// Every role a scene may use, in a stable order. Template roles first, then plot roles.
const std::vector<std::string>& known_roles();

struct Style {
  std::string name;                ///< e.g. "aashto"
  std::optional<Rgba> background;  ///< nullopt: transparent page (film overlays; PNG with alpha)
  bool grid = false;               ///< whether sheets should draw a grid (role "grid")
  double grid_spacing_m = 5.0;     ///< grid spacing in world metres, > 0
  std::map<std::string, RoleStyle, std::less<>> roles;  ///< one entry per known role

  /// The style of `role`; throws std::invalid_argument naming it if it is not a known role.
  const RoleStyle& role(std::string_view key) const;
};

/// Black 0.25 mm lines on a white page for every role: the fallback and a test fixture.
Style default_style();

}  // namespace offtrack::render

#include "offtrack/compose/style_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/toml_reader.hpp"
#include "offtrack/render/colour_map.hpp"

namespace offtrack::compose {

namespace {

std::optional<render::Rgba> read_colour(const io::Table& t, std::string_view key) {
  const auto text = t.optional_string(key);
  if (!text) return std::nullopt;
  if (auto c = render::parse_colour(*text)) return c;
  throw t.error(key, fmt::format("not a colour: \"{}\"", *text),
                "write \"#RRGGBB\", \"#RRGGBBAA\" (hex; AA = alpha, ff opaque) or \"none\"");
}

render::RoleStyle read_role(const io::Table& t, render::RoleStyle s) {
  if (t.has("line_width_mm")) s.line_width_mm = t.positive("line_width_mm", "line width (mm)");
  if (auto c = read_colour(t, "stroke")) s.stroke = *c;
  if (auto c = read_colour(t, "fill")) s.fill = c->visible() ? c : std::nullopt;
  if (auto c = read_colour(t, "text_colour")) s.text_colour = *c;
  if (auto d = t.optional_numbers("dash_mm")) {
    double sum = 0;
    for (double x : *d) {
      if (!(std::isfinite(x) && x >= 0))
        throw t.error("dash_mm", fmt::format("dash lengths must be finite and >= 0 (got {})", x));
      sum += x;
    }
    if (!d->empty() && !(sum > 0))
      throw t.error("dash_mm", "dash lengths must not all be zero", "use [] for a solid line");
    s.dash_mm = *d;
  }
  if (t.has("font_size_pt")) s.font_size_pt = t.positive("font_size_pt", "font size (pt)");
  if (t.has("font")) {
    const std::string f = t.choice("font", {"regular", "bold", "mono"});
    s.font = f == "bold"   ? render::FontFace::bold
             : f == "mono" ? render::FontFace::mono
                           : render::FontFace::regular;
  }
  if (t.has("arrow_mm")) s.arrow_mm = t.positive("arrow_mm", "arrow length (mm)");
  if (t.has("hatch_spacing_mm") || t.has("hatch_angle_deg")) {
    render::HatchStyle h = s.hatch.value_or(render::HatchStyle{});
    if (t.has("hatch_spacing_mm"))
      h.spacing_mm = t.positive("hatch_spacing_mm", "hatch spacing (mm)");
    if (t.has("hatch_angle_deg")) h.angle = geom::rad(t.finite("hatch_angle_deg", "angle (deg)"));
    s.hatch = h;
  }
  t.finish();
  return s;
}

render::Style read_document(const io::Table& doc, const std::string& file) {
  render::Style s;
  s.name = doc.optional_string("name").value_or(std::filesystem::path(file).stem().string());
  doc.allow("description");
  if (doc.has("background")) {
    const auto c = read_colour(doc, "background");
    s.background = c && c->visible() ? c : std::nullopt;
  } else {
    s.background = render::Rgba{255, 255, 255, 255};
  }
  s.grid = doc.optional_boolean("grid").value_or(false);
  if (doc.has("grid_spacing_m")) s.grid_spacing_m = doc.positive("grid_spacing_m", "length (m)");

  render::RoleStyle base;
  if (auto d = doc.optional_table("defaults")) base = read_role(*d, base);
  const auto roles = doc.optional_table("role");
  for (const std::string& r : render::known_roles()) {
    // Colour-map bands start from their sequential colour, not from [defaults].
    const auto band = render::colour_map_index(r);
    const render::RoleStyle from = band ? render::colour_map_style(*band) : base;
    if (roles && roles->has(r))
      s.roles.emplace(r, read_role(roles->table(r), from));
    else
      s.roles.emplace(r, from);
  }
  if (roles) roles->finish();  // an unknown role: "did you mean" among render::known_roles()
  doc.finish();
  return s;
}

}  // namespace

render::Style read_style(const std::string& path) {
  return read_document(io::parse_file(path), path);
}

render::Style read_style_string(std::string_view text, const std::string& name) {
  return read_document(io::parse_string(text, name), name);
}

std::string find_style(const std::string& name_or_path, const std::string& styles_dir) {
  namespace fs = std::filesystem;
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.ends_with(".toml"));
  const std::string path =
      is_path ? name_or_path : (fs::path(styles_dir) / (name_or_path + ".toml")).string();
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return path;

  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(styles_dir, ec))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (is_path) throw InputError({path, 0, 0}, "", "style file not found");
  const std::string near = closest_match(name_or_path, names);
  throw InputError({}, "",
                   fmt::format("unknown style '{}'{}", name_or_path,
                               near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)),
                   list.empty() ? fmt::format("no styles in {}", styles_dir)
                                : fmt::format("styles in {}: {}", styles_dir, list));
}

}  // namespace offtrack::compose

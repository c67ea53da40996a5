// Plans: format dispatch, units, local origin, layer look-up. See plan.hpp.
#include "offtrack/io/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>

#include "offtrack/io/input_file.hpp"
#include "offtrack/io/limits.hpp"

namespace offtrack::io {

std::optional<double> plan_units(const std::string& name) {
  if (name == "m") return 1.0;
  if (name == "mm") return 0.001;
  if (name == "cm") return 0.01;
  if (name == "ft") return 0.3048;
  if (name == "in") return 0.0254;
  if (name == "us_ft") return 1200.0 / 3937.0;
  return std::nullopt;
}

bool same_layer(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::vector<const PlanShape*> Plan::on_layer(const std::string& layer, const Location& where,
                                             const std::string& key) const {
  std::vector<const PlanShape*> out;
  for (const PlanShape& s : shapes)
    if (same_layer(s.layer, layer)) out.push_back(&s);
  if (out.empty()) {
    std::string list;
    for (const std::string& l : layers) list += (list.empty() ? "" : ", ") + l;
    throw InputError(where, key, fmt::format("plan '{}' has no shapes on layer '{}'", file, layer),
                     fmt::format("the layers with lines, arcs or circles are: {}", list));
  }
  return out;
}

namespace detail {

void localise(Plan& plan, const Location& where) {
  if (plan.shapes.empty())
    throw InputError(where, "",
                     fmt::format("plan '{}' is empty: no LINE, LWPOLYLINE, POLYLINE, ARC or CIRCLE "
                                 "(GeoJSON: LineString, MultiLineString, Polygon)",
                                 plan.file),
                     "draw the kerbs and the centreline in model space");
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  for (const PlanShape& s : plan.shapes)
    for (const geom::Vec2& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw InputError(where, "",
                         fmt::format("plan '{}': entity {} ({}) has a non-finite coordinate",
                                     plan.file, s.handle, s.entity),
                         "fix the drawing");
      xmin = std::min(xmin, p.x());
      ymin = std::min(ymin, p.y());
    }
  const double ox = std::floor(xmin / 1000.0) * 1000.0, oy = std::floor(ymin / 1000.0) * 1000.0;
  const double k = plan.metres_per_unit;
  plan.origin = geom::Vec2(ox * k, oy * k);
  std::set<std::string> layers;
  for (PlanShape& s : plan.shapes) {
    for (geom::Vec2& p : s.points) p = geom::Vec2((p.x() - ox) * k, (p.y() - oy) * k);
    layers.insert(s.layer);
  }
  plan.layers.assign(layers.begin(), layers.end());
}

}  // namespace detail

Plan read_plan(const std::string& file, const std::optional<std::string>& units,
               const Location& where) {
  if (units && !plan_units(*units))
    throw InputError(where, "units", fmt::format("unknown plan units '{}'", *units),
                     "use m, mm, cm, ft, in or us_ft");
  // The input-file policy (input_file.hpp): a regular file, at most max_plan_bytes; a FIFO or
  // a device is refused before a byte is read.
  const std::string text = read_input_file(file, limits::max_plan_bytes, where);
  const std::string_view head = std::string_view(text).substr(0, 256);
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && head[first] == '{')
    return detail::read_geojson_plan(file, text, units, where);
  // An ASCII DXF starts with group code 0 and SECTION (possibly after 999 comments); a binary
  // DXF with its sentinel, which the DXF reader refuses by name.
  if (text.starts_with("AutoCAD Binary DXF"))
    return detail::read_dxf_plan(file, text, units, where);
  if (head.find("SECTION") != std::string::npos && first != std::string::npos &&
      (head[first] == '0' || head.compare(first, 3, "999") == 0))
    return detail::read_dxf_plan(file, text, units, where);
  throw InputError(where, "",
                   fmt::format("'{}' is neither an ASCII DXF (0 / SECTION ...) nor GeoJSON", file),
                   "save the drawing as ASCII DXF (R12 or later), or give a .geojson file");
}

}  // namespace offtrack::io

// Reading a plan from GeoJSON (RFC 7946 structure; coordinates taken as planar x east, y north
// in the plan's units, as CAD exports them): LineString, MultiLineString, Polygon and
// MultiPolygon geometries of a FeatureCollection, a Feature or a bare geometry. A feature's layer
// is its "layer" property (default "0"); its handle is "feature N" (0-based, file order). The
// units come from `units`, else from a top-level "units" member (as `offtrack envelope` writes).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "offtrack/io/plan.hpp"
#include "offtrack/io/plan_extent.hpp"

namespace offtrack::io::detail {

namespace {

using nlohmann::json;

/// Nesting deeper than this is refused before parsing. A plan needs 5 levels (FeatureCollection,
/// features, Feature, geometry, MultiPolygon coordinates: 4 more); GeometryCollections nest a
/// few more. 100 000 levels overflowed the stack in the reader's recursion (issue 25).
constexpr int max_geojson_depth = 64;

/// Refuses nesting deeper than max_geojson_depth at its line:col, in one pass outside strings.
void check_depth(const std::string& file, const std::string& text) {
  int depth = 0, line = 1, col = 0;
  bool in_string = false, escaped = false;
  for (const char ch : text) {
    ++col;
    if (ch == '\n') {
      ++line;
      col = 0;
    }
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
      continue;
    }
    if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > max_geojson_depth)
        throw InputError(Location{file, line, col}, "",
                         fmt::format("GeoJSON nested more than {} levels deep", max_geojson_depth),
                         "a plan's FeatureCollection needs 5 levels: flatten the "
                         "GeometryCollections");
    } else if (ch == ']' || ch == '}') {
      --depth;  // a stray close is the parser's error, at its position
    }
  }
}

struct Reader {
  const std::string& file;
  const Location& where;
  Plan& plan;

  /// `at` is the JSON path of the offending value ("features[3].geometry.coordinates[0]").
  [[noreturn]] void fail(const std::string& at, const std::string& what,
                         const std::string& hint) const {
    throw InputError(where, "", fmt::format("plan '{}': {}: {}", file, at, what), hint);
  }

  /// The member `key` of object `o`, or nullptr (no copies: a copy per nesting level made
  /// 5 000 nested GeometryCollections take 4.9 GB).
  static const json* member(const json& o, const char* key) {
    if (!o.is_object()) return nullptr;
    const auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
  }

  std::vector<geom::Vec2> positions(const json& a, const std::string& at) const {
    if (!a.is_array()) fail(at, "coordinates must be an array of positions", "[[x, y], ...]");
    std::vector<geom::Vec2> out;
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const json& p = a[i];
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
        fail(fmt::format("{}[{}]", at, i), "a position must be [x, y] numbers", "[[x, y], ...]");
      const double x = p[0].get<double>(), y = p[1].get<double>();
      if (!std::isfinite(x) || !std::isfinite(y))
        fail(fmt::format("{}[{}]", at, i), "a coordinate must be a finite number",
             "numbers must be below 1.8e308");
      out.emplace_back(x, y);
    }
    return out;
  }

  void add(std::vector<geom::Vec2> pts, bool closed, const std::string& layer,
           const std::string& handle, const std::string& type) const {
    if (closed && pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
    if (pts.size() < 2) return;
    PlanShape s;
    s.layer = layer;
    s.handle = handle;
    s.entity = type;
    s.bulges.assign(pts.size(), 0.0);
    s.points = std::move(pts);
    s.closed = closed;
    plan.shapes.push_back(std::move(s));
  }

  /// Arrays of `c`'s elements, each checked, as (element, its path).
  template <class F>
  void each_array(const json& c, const std::string& at, const char* what, F&& f) const {
    if (!c.is_array()) fail(at, fmt::format("{} must be an array", what), "see RFC 7946");
    for (std::size_t i = 0; i < c.size(); ++i) f(c[i], fmt::format("{}[{}]", at, i));
  }

  void geometry(const json& g, const std::string& layer, const std::string& handle,
                const std::string& at) const {
    if (g.is_null()) return;
    const json* t = member(g, "type");
    if (!t || !t->is_string())
      fail(at, "geometry without a type", "a GeoJSON geometry has a \"type\" member");
    const std::string& type = t->get_ref<const std::string&>();
    if (type == "GeometryCollection") {
      const json* subs = member(g, "geometries");
      if (!subs) return;
      each_array(*subs, at + ".geometries", "geometries",
                 [&](const json& sub, const std::string& sub_at) {
                   geometry(sub, layer, handle, sub_at);
                 });
      return;
    }
    if (type == "Point" || type == "MultiPoint") return;  // no extent to collide with
    const json* c = member(g, "coordinates");
    if (!c) fail(at, type + " without coordinates", "add \"coordinates\"");
    const std::string cat = at + ".coordinates";
    if (type == "LineString") {
      add(positions(*c, cat), false, layer, handle, type);
    } else if (type == "MultiLineString" || type == "Polygon") {
      each_array(*c, cat, "coordinates", [&](const json& part, const std::string& part_at) {
        add(positions(part, part_at), type == "Polygon", layer, handle, type);
      });
    } else if (type == "MultiPolygon") {
      each_array(*c, cat, "coordinates", [&](const json& poly, const std::string& poly_at) {
        each_array(poly, poly_at, "a polygon", [&](const json& ring, const std::string& ring_at) {
          add(positions(ring, ring_at), true, layer, handle, type);
        });
      });
    } else {
      fail(at, "unknown geometry type '" + type + "'",
           "use LineString, MultiLineString or Polygon");
    }
  }

  void feature(const json& f, std::size_t index, const std::string& at) const {
    if (!f.is_object()) fail(at, "a feature must be an object", "{\"type\": \"Feature\", ...}");
    const std::string handle = fmt::format("feature {}", index);
    std::string layer = "0";
    if (const json* p = member(f, "properties"))
      if (const json* l = member(*p, "layer"); l && l->is_string()) layer = l->get<std::string>();
    if (const json* g = member(f, "geometry")) geometry(*g, layer, handle, at + ".geometry");
  }
};

}  // namespace

Plan read_geojson_plan(const std::string& file, const std::string& text,
                       const std::optional<std::string>& units, const Location& where) {
  check_depth(file, text);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number past the double range (1e400): fuzzing,
    // fuzz/regressions/plan/number-overflow, was an uncaught exception.
    throw InputError(where, "", fmt::format("plan '{}' is not valid JSON: {}", file, e.what()),
                     "check the file with a JSON validator; numbers must be below 1.8e308");
  }
  Plan plan;
  plan.file = file;
  const Reader r{file, where, plan};
  const json* type_member = Reader::member(doc, "type");
  if (!type_member)
    r.fail("the top level", "not a GeoJSON object (no \"type\")", "give a FeatureCollection");
  const json* units_member = Reader::member(doc, "units");
  if (units) {
    plan.units = *units;
  } else if (units_member && units_member->is_string() &&
             plan_units(units_member->get<std::string>())) {
    plan.units = units_member->get<std::string>();
  } else {
    throw InputError(where, "units", fmt::format("plan '{}' does not say its length unit", file),
                     "give the plan's units (units = \"m\", \"ft\", ... or --plan-units)");
  }
  plan.metres_per_unit = *plan_units(plan.units);
  const std::string type = type_member->is_string() ? type_member->get<std::string>() : "";
  if (type == "FeatureCollection") {
    if (const json* features = Reader::member(doc, "features")) {
      if (!features->is_array())
        r.fail("features", "must be an array of features", "\"features\": [{...}, ...]");
      for (std::size_t i = 0; i < features->size(); ++i)
        r.feature((*features)[i], i, fmt::format("features[{}]", i));
    }
  } else if (type == "Feature") {
    r.feature(doc, 0, "the feature");
  } else {
    r.geometry(doc, "0", "feature 0", "the geometry");
  }
  check_plan_extent(plan, where);
  localise(plan, where);
  return plan;
}

}  // namespace offtrack::io::detail

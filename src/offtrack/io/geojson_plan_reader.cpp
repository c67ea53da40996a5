// Reading a plan from GeoJSON (RFC 7946 structure; coordinates taken as planar x east, y north
// in the plan's units, as CAD exports them): LineString, MultiLineString, Polygon and
// MultiPolygon geometries of a FeatureCollection, a Feature or a bare geometry. A feature's layer
// is its "layer" property (default "0"); its handle is "feature N" (0-based, file order). The
// units come from `units`, else from a top-level "units" member (as `offtrack envelope` writes).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "offtrack/io/plan.hpp"

namespace offtrack::io::detail {

namespace {

using nlohmann::json;

struct Reader {
  const std::string& file;
  const Location& where;
  Plan& plan;

  [[noreturn]] void fail(const std::string& what, const std::string& hint) const {
    throw InputError(where, "", fmt::format("plan '{}': {}", file, what), hint);
  }

  std::vector<geom::Vec2> positions(const json& a, const std::string& at) const {
    if (!a.is_array()) fail(at + ": coordinates must be an array of positions", "[[x, y], ...]");
    std::vector<geom::Vec2> out;
    for (const json& p : a) {
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
        fail(at + ": a position must be [x, y] numbers", "[[x, y], ...]");
      out.emplace_back(p[0].get<double>(), p[1].get<double>());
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

  void geometry(const json& g, const std::string& layer, const std::string& handle) const {
    if (g.is_null()) return;
    if (!g.is_object() || !g.contains("type") || !g["type"].is_string())
      fail(handle + ": geometry without a type", "a GeoJSON geometry has a \"type\" member");
    const std::string type = g["type"];
    if (type == "GeometryCollection") {
      for (const json& sub : g.value("geometries", json::array())) geometry(sub, layer, handle);
      return;
    }
    if (type == "Point" || type == "MultiPoint") return;  // no extent to collide with
    if (!g.contains("coordinates"))
      fail(handle + ": " + type + " without coordinates", "add \"coordinates\"");
    const json& c = g["coordinates"];
    const std::string at = handle + " (" + type + ")";
    if (type == "LineString") {
      add(positions(c, at), false, layer, handle, type);
    } else if (type == "MultiLineString" || type == "Polygon") {
      if (!c.is_array()) fail(at + ": coordinates must be an array", "see RFC 7946");
      for (const json& part : c) add(positions(part, at), type == "Polygon", layer, handle, type);
    } else if (type == "MultiPolygon") {
      if (!c.is_array()) fail(at + ": coordinates must be an array", "see RFC 7946");
      for (const json& poly : c) {
        if (!poly.is_array()) fail(at + ": a polygon must be an array of rings", "see RFC 7946");
        for (const json& ring : poly) add(positions(ring, at), true, layer, handle, type);
      }
    } else {
      fail(at + ": unknown geometry type", "use LineString, MultiLineString or Polygon");
    }
  }

  void feature(const json& f, std::size_t index) const {
    const std::string handle = fmt::format("feature {}", index);
    std::string layer = "0";
    if (f.contains("properties") && f["properties"].is_object()) {
      const json& p = f["properties"];
      if (p.contains("layer") && p["layer"].is_string()) layer = p["layer"];
    }
    geometry(f.value("geometry", json()), layer, handle);
  }
};

}  // namespace

Plan read_geojson_plan(const std::string& file, const std::string& text,
                       const std::optional<std::string>& units, const Location& where) {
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
  if (!doc.is_object() || !doc.contains("type"))
    r.fail("not a GeoJSON object (no \"type\")", "give a FeatureCollection");
  if (units) {
    plan.units = *units;
  } else if (doc.contains("units") && doc["units"].is_string() &&
             plan_units(doc["units"].get<std::string>())) {
    plan.units = doc["units"].get<std::string>();
  } else {
    throw InputError(where, "units", fmt::format("plan '{}' does not say its length unit", file),
                     "give the plan's units (units = \"m\", \"ft\", ... or --plan-units)");
  }
  plan.metres_per_unit = *plan_units(plan.units);
  const std::string type = doc["type"].is_string() ? doc["type"].get<std::string>() : "";
  if (type == "FeatureCollection") {
    const json& features = doc.value("features", json::array());
    for (std::size_t i = 0; i < features.size(); ++i) r.feature(features[i], i);
  } else if (type == "Feature") {
    r.feature(doc, 0);
  } else {
    r.geometry(doc, "0", "feature 0");
  }
  localise(plan, where);
  return plan;
}

}  // namespace offtrack::io::detail

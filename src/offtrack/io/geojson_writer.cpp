#include "offtrack/io/geojson_writer.hpp"

#include <array>

namespace offtrack::io {

namespace {

/// Twice the signed area of a ring (> 0: counter-clockwise).
double signed_area2(const geom::Ring& r) {
  double a = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) a += geom::cross(r[k], r[(k + 1) % r.size()]);
  return a;
}

}  // namespace

GeoJsonWriter::GeoJsonWriter(std::ostream& out, Units units) : w_(out), to_m_(metres_per(units)) {
  w_.begin_object();
  w_.key("type");
  w_.value("FeatureCollection");
  w_.key("units");
  w_.value(unit_symbol(units));
  w_.key("features");
  w_.begin_array();
}

void GeoJsonWriter::begin_feature(const GeoJsonProperties& properties) {
  w_.begin_object();
  w_.key("type");
  w_.value("Feature");
  w_.key("properties");
  w_.begin_object(true);
  for (const auto& [key, value] : properties) {
    w_.key(key);
    std::visit([this](const auto& v) { w_.value(v); }, value);
  }
  w_.end_object();
  w_.key("geometry");
}

void GeoJsonWriter::position(const geom::Vec2& p) {
  const std::array<double, 2> xy{p.x() / to_m_, p.y() / to_m_};
  w_.array(xy);
}

void GeoJsonWriter::ring(const geom::Ring& r, bool ccw) {
  w_.begin_array();
  if (!r.empty()) {
    // Closed ring; reversed (keeping the first position first) when the orientation is wrong.
    const bool reverse = (signed_area2(r) > 0) != ccw;
    position(r[0]);
    for (std::size_t k = 1; k < r.size(); ++k) position(r[reverse ? r.size() - k : k]);
    position(r[0]);
  }
  w_.end_array();
}

void GeoJsonWriter::polygon(const geom::PolygonWithHoles& p) {
  w_.begin_array();
  ring(p.outer, true);
  for (const geom::Ring& h : p.holes) ring(h, false);
  w_.end_array();
}

void GeoJsonWriter::polygons(std::span<const geom::PolygonWithHoles> parts,
                             const GeoJsonProperties& properties) {
  begin_feature(properties);
  if (parts.empty()) {
    w_.null();
  } else {
    w_.begin_object();
    w_.key("type");
    w_.value(parts.size() == 1 ? "Polygon" : "MultiPolygon");
    w_.key("coordinates");
    if (parts.size() == 1) {
      polygon(parts[0]);
    } else {
      w_.begin_array();
      for (const auto& p : parts) polygon(p);
      w_.end_array();
    }
    w_.end_object();
  }
  w_.end_object();
}

void GeoJsonWriter::line_string(std::span<const geom::Vec2> points,
                                const GeoJsonProperties& properties) {
  begin_feature(properties);
  if (points.empty()) {
    w_.null();
  } else {
    w_.begin_object();
    w_.key("type");
    w_.value("LineString");
    w_.key("coordinates");
    w_.begin_array();
    for (const auto& p : points) position(p);
    if (points.size() == 1) position(points[0]);
    w_.end_array();
    w_.end_object();
  }
  w_.end_object();
}

void GeoJsonWriter::finish() {
  w_.end_array();
  w_.end_object();
  w_.finish();
}

}  // namespace offtrack::io

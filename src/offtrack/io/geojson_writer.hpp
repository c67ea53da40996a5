// A deterministic GeoJSON (RFC 7946) writer for swept paths: one FeatureCollection of Polygon /
// MultiPolygon and LineString features, streamed through JsonWriter (fixed layout, shortest
// round-trip numbers, members in the order written).
//
// Coordinates are local plane coordinates (x east, y north) in the writer's length unit, not
// WGS 84 longitude/latitude: the collection carries the foreign member "units" ("m" or "ft") to
// say so (RFC 7946 §6.1), and a GIS should load the file in a local projected CRS. Rings are
// written closed (the first position repeated at the end) with the outer ring counter-clockwise
// and holes clockwise (RFC 7946 §3.1.6), whatever the orientation handed in.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "offtrack/base/units.hpp"
#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/json_writer.hpp"

namespace offtrack::io {

/// A property value: a string, a finite number, or an integer.
using GeoJsonValue = std::variant<std::string, double, std::int64_t>;
/// Feature properties, written in this order.
using GeoJsonProperties = std::vector<std::pair<std::string, GeoJsonValue>>;

class GeoJsonWriter {
 public:
  /// Begins the FeatureCollection on `out`. Positions handed in are in metres and are written
  /// in `units`; property values are written as given (the caller converts them).
  GeoJsonWriter(std::ostream& out, Units units);

  /// One feature whose geometry is a Polygon (one part), a MultiPolygon (several) or null (none).
  void polygons(std::span<const geom::PolygonWithHoles> parts, const GeoJsonProperties& properties);
  /// One LineString feature (a single point is repeated: a LineString needs two positions; an
  /// empty list gives a null geometry).
  void line_string(std::span<const geom::Vec2> points, const GeoJsonProperties& properties);

  /// Closes the collection and ends the document with a newline.
  void finish();

 private:
  void begin_feature(const GeoJsonProperties& properties);
  void position(const geom::Vec2& p);
  void ring(const geom::Ring& r, bool ccw);
  void polygon(const geom::PolygonWithHoles& p);

  JsonWriter w_;
  double to_m_;
};

}  // namespace offtrack::io

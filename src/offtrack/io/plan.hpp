// A base plan read from CAD (DXF) or GIS (GeoJSON): the kerbs, islands and centrelines a maneuver
// is checked against, by layer.
//
// Every shape is a "bulge polyline": vertices and, for the piece from vertex i to vertex i+1, a
// bulge b_i = tan(sweep_i / 4) (DXF group 42: 0 straight, > 0 counter-clockwise arc, < 0
// clockwise). A DXF LINE is two vertices, an ARC two vertices with one bulge, a CIRCLE a closed
// two-vertex polyline with bulges 1, 1 (two half circles); GeoJSON has only straight pieces.
//
// Precision. State-plane coordinates are ~10^6 m; a double holds them to ~1e-10 m, but sums and
// products of them (areas, offsets, Clipper's integer grid) would not. The reader therefore picks
// a local origin (the lower-left corner of the drawing's extent rounded down to 1000 file units,
// exact in binary) and stores every vertex as (raw - origin) * metres_per_unit: the subtraction
// is exact (Sterbenz) for raw within a factor 2 of the origin and otherwise loses < 1e-12 m.
// Plan coordinates are recovered as origin + local (to ~1e-10 m at 10^6 m).
//
// Bad input (InputError, exit 2): a file that is not a DXF or GeoJSON, an empty plan, unknown
// units (no $INSUNITS, or 0 "unitless", and none given), a layer that does not exist (the message
// lists the layers that do).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/geom/core/vec.hpp"

namespace offtrack::io {

struct PlanShape {
  std::string layer;   ///< DXF layer, or GeoJSON property "layer" (default "0")
  std::string handle;  ///< DXF entity handle (hex, as CAD shows it) or "feature N" (0-based)
  std::string entity;  ///< "LINE", "LWPOLYLINE", "POLYLINE", "ARC", "CIRCLE", "LineString", ...
  std::vector<geom::Vec2> points;  ///< metres, relative to Plan::origin
  std::vector<double> bulges;      ///< one per point: bulge of the piece leaving point i
  bool closed = false;             ///< a piece from the last point back to the first
};

struct Plan {
  std::string file;
  std::string units;  ///< "m", "mm", "cm", "ft", "in", "us_ft"
  double metres_per_unit = 1.0;
  geom::Vec2 origin{0.0, 0.0};    ///< metres: plan coordinates (x * metres_per_unit) of local (0,0)
  std::vector<PlanShape> shapes;  ///< in file order
  std::vector<std::string> layers;  ///< every layer holding a shape, sorted

  /// The shapes on `layer` (case-insensitive, as AutoCAD's layer names); InputError at
  /// `where`/`key` listing the layers that exist otherwise.
  std::vector<const PlanShape*> on_layer(const std::string& layer, const Location& where,
                                         const std::string& key) const;
};

/// Whether two layer names are the same ignoring ASCII case (AutoCAD's rule).
bool same_layer(const std::string& a, const std::string& b);

/// Metres per unit for "m", "mm", "cm", "ft", "in", "us_ft" (US survey foot, 1200/3937 m).
std::optional<double> plan_units(const std::string& name);

/// Reads a plan: DXF (by content: a "0 / SECTION" start; ASCII DXF only) or GeoJSON (".geojson" /
/// ".json" or a leading '{'). `units` (a plan_units name) overrides the file's $INSUNITS and is
/// required for GeoJSON without a "units" member. `where` locates the key naming the file, for
/// messages. The file must be a regular file of at most limits::max_plan_bytes (input_file.hpp).
/// Throws InputError.
Plan read_plan(const std::string& file, const std::optional<std::string>& units = std::nullopt,
               const Location& where = {});

namespace detail {
/// The readers of the two forms, on the file's `text` (read by read_plan under the input-file
/// policy); `file` names it in messages.
Plan read_dxf_plan(const std::string& file, const std::string& text,
                   const std::optional<std::string>& units, const Location& where);
Plan read_geojson_plan(const std::string& file, const std::string& text,
                       const std::optional<std::string>& units, const Location& where);
/// Chooses the local origin, converts raw file coordinates (stored in shapes) to local metres.
void localise(Plan& plan, const Location& where);
}  // namespace detail

}  // namespace offtrack::io

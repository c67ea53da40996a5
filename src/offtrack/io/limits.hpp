// The physical range of every input quantity and the size caps of input files.
//
// Every length, radius, coordinate and angle read from a file or the command line is converted to
// SI first and then checked here, once, against the range below: a value that is fine in feet but
// underflows in metres, or a subnormal, is refused at its key like any other. The ranges are those
// of road vehicles and road geometry with a wide margin; they keep every job's arithmetic in the
// range where the engine's error bounds hold (arc length s and coordinates keep millimetres:
// ulp(1e8 m) = 1.5e-8 m), and with the work caps (geom/solve/work.hpp) they bound time and memory.
//
//   quantity                                   range (SI)
//   unit wheelbase, width, track, length       0.1 m ... 100 m
//   hitch offset, front overhang               |x| <= 100 m
//   axle position behind the front point       0 ... 200 m
//   segment length (straight, arc, spiral)     1 mm ... 100 km
//   radius (arc, spiral end, design turn,      1 mm ... 100 km (spiral ends also inf)
//     --radius)
//   start x, y                                 |x| <= 1e8 m (state-plane coordinates fit)
//   start heading, unit headings               any finite angle, reduced to (-180, 180] degrees
//   path length (sum of segments)              <= 1000 km
//   bicycle wheelbase, wheel radii             1 cm ... 10 m
//   bicycle trail                              |x| <= 10 m
//   bicycle crown (tyre) radii                 0 (knife edge) or 0.1 mm ... 10 m, and below
//                                              the wheel radius
//   units per vehicle                          <= 32
//   segments per path                          <= 200 000
//   input file size                            <= 16 MiB (TOML), <= 128 MiB (a DXF/GeoJSON plan)
#pragma once

#include <cstddef>
#include <cstdint>

namespace offtrack::io::limits {

struct Range {
  double lo, hi;
};

inline constexpr Range dimension{0.1, 100.0};       ///< wheelbase, width, track, length (m)
inline constexpr double max_offset = 100.0;         ///< |hitch|, |front_overhang| (m)
inline constexpr Range axle{0.0, 200.0};            ///< axle position behind the front point (m)
inline constexpr Range segment_length{1e-3, 1e5};   ///< one segment (m)
inline constexpr Range radius{1e-3, 1e5};           ///< any radius (m)
inline constexpr double max_coordinate = 1e8;       ///< |x|, |y| of the start (m)
inline constexpr double max_path_length = 1e6;      ///< sum of the segment lengths (m)
inline constexpr Range bicycle_length{1e-2, 10.0};  ///< bicycle wheelbase, wheel radius (m)
inline constexpr double max_bicycle_trail = 10.0;   ///< |trail| (m)
inline constexpr Range bicycle_crown{1e-4, 10.0};   ///< crown radius other than 0 (m)
inline constexpr std::size_t max_units = 32;
inline constexpr std::size_t max_segments = 200'000;
inline constexpr std::uintmax_t max_input_bytes = 16u << 20;
inline constexpr std::uintmax_t max_plan_bytes = 128u << 20;

}  // namespace offtrack::io::limits

#include <string>

namespace offtrack::io::limits {

/// "" when `value` (in a unit of `to_m` metres) is, in metres, finite and within `range`; else
/// the message: "must be a length of 1 mm to 100 km (got 1e-300 ft = 3.048e-301 m)".
std::string length_problem(double value, double to_m, Range range);
/// As length_problem for a signed length with |value * to_m| <= max_abs.
std::string offset_problem(double value, double to_m, double max_abs);
/// `metres` for people: "1 mm", "0.1 m", "100 km".
std::string format_metres(double metres);
/// A finite angle in degrees reduced modulo 360 to (-180, 180], exactly (fmod is exact, and so
/// is the shift by 360 of a remainder); angles already in (-180, 180] are returned unchanged.
double reduce_degrees(double degrees);

}  // namespace offtrack::io::limits

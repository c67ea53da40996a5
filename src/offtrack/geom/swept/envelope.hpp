// The envelope of a sampled motion: the pieces swept by each body edge between samples, and their
// union in integer coordinates (Clipper). The method and its error bound are described in
// swept.hpp (sweep() is the caller); the proof of the pieces is in envelope.cpp.
#pragma once

#include <span>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

/// Clipper integer units per metre for the envelope: 1 unit = 1 micrometre.
inline constexpr double kEnvelopeScale = 1e6;

using Ring = std::vector<Vec2>;  ///< closed implicitly (last point != first), metres

/// A polygon with holes: outer ring counter-clockwise, holes clockwise. Each ring starts at its
/// lexicographically smallest (x, then y) vertex.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;  ///< sorted by area, largest first
};

namespace detail {
/// The envelope pieces (simple counter-clockwise polygons, metres) for states at the samples.
std::vector<Ring> envelope_pieces(const Vehicle& vehicle, std::span<const VehicleState> states);
/// Union of simple polygons (any orientation is normalised to counter-clockwise first) at
/// kEnvelopeScale; the result is independent of the order of `pieces`. `area` receives m^2.
std::vector<PolygonWithHoles> union_pieces(const std::vector<Ring>& pieces, double* area = nullptr);
}  // namespace detail

}  // namespace offtrack::geom

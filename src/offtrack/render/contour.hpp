// Contours of a scalar field sampled on a rectilinear grid: iso-lines by marching squares and the
// superlevel regions {z >= level} as rings, for the filled contour maps of plot.hpp.
//
// Interpolation: z is linear along every grid edge, so a level crosses an edge at exactly
// t = (level - z_a) / (z_b - z_a) (computed once per edge, so neighbouring cells share the point
// bit for bit). Corners with z >= level are "high". Inside a cell the crossings are joined along
// the cell boundary walk (counter-clockwise); in a saddle cell (high, low, high, low) the two high
// corners are taken as connected. Lines and regions use the same rule, so every line is exactly
// the boundary of its region (tests/render/plot_contour_test.cpp). For a field that is linear in
// x and y both are exact (up to rounding, ~1e-15 relative).
//
// Orientation: polylines run with the high side on their LEFT; rings are counter-clockwise and
// abut (fill them with FillRule::nonzero).
#pragma once

#include <cstddef>
#include <vector>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::render {

using geom::Vec2;

/// z at (xs[i], ys[j]) is values[j * xs.size() + i]. xs, ys strictly increasing, >= 2 each; all
/// values finite.
struct ScalarGrid {
  std::vector<double> xs, ys;
  std::vector<double> values;

  double at(std::size_t i, std::size_t j) const { return values[j * xs.size() + i]; }
};

/// Throws std::invalid_argument unless the grid is as documented above.
void validate(const ScalarGrid& g);

/// The iso-lines z = level, joined into polylines (closed ones repeat their first point), high
/// side on the left.
std::vector<std::vector<Vec2>> contour_polylines(const ScalarGrid& g, double level);

/// The region z >= level as counter-clockwise rings (runs of whole cells merged per row, cut
/// cells as their boundary-walk polygons); their union is the region (nonzero rule).
std::vector<std::vector<Vec2>> superlevel_rings(const ScalarGrid& g, double level);

}  // namespace offtrack::render

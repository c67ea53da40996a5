// Overlap of convex polygons (vehicle body rectangles), exact up to rounding.
//
// convex_intersection() clips one convex polygon by the other (Sutherland–Hodgman against each
// edge of the clip polygon): exact for convex inputs of either orientation, O(n m). The area is
// the shoelace formula of the result. Rounding: relative error ~ 1e-15 of the polygons' extent
// squared; degenerate (touching) overlaps give 0 area.
#pragma once

#include <vector>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {

/// Signed area of a closed ring (last point joins the first), m^2: + counter-clockwise.
double signed_area(const std::vector<Vec2>& ring);

/// The intersection of convex polygons `subject` and `clip` (each >= 3 points, either
/// orientation), counter-clockwise; empty when they do not overlap.
std::vector<Vec2> convex_intersection(const std::vector<Vec2>& subject,
                                      const std::vector<Vec2>& clip);

/// Area of the intersection of two convex polygons, m^2 (>= 0).
double convex_overlap_area(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace offtrack::geom

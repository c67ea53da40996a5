// Arcs and circles whose radius dwarfs the page, as polylines of the part that can show.
//
// Cairo turns an arc into Bézier curves with a search loop and a segment count that grow with the
// radius over its tolerance (both in device units), and an image surface flattens each curve into
// about span x sqrt(radius / (8 tolerance)) lines: an arc of radius 1e129 mm on paper never
// finished (fuzzing: fuzz/regressions/render/arc-timeout). Past `far_radius_factor` times the
// page's half-diagonal, the part of such a circle that can reach the page is short and nearly
// straight, so the backends draw it as a polyline instead: only the part within the view disc's
// angular extent (seen from the centre), with chords `far_arc_sagitta_mm` or less from the
// circle. The point count is then bounded by the view alone (see far_arc_pieces).
//
// Pure geometry, in any frame where a point at angle t is c + r (cos t, sin t) (paper mm with y
// up, or Cairo's y-down user space: the angles are then Cairo's).
#pragma once

#include <vector>

#include "offtrack/render/scene.hpp"

namespace offtrack::render {

/// A circle is "far" (drawn through this file) when its radius exceeds this many times the
/// page's half-diagonal: 182 m on an A4 sheet, far beyond any drawn curve.
inline constexpr double far_radius_factor = 1000;

/// Chord error of the polylines, mm on paper: 1 µm, 1/20 of a pixel at the 1200 dpi maximum.
inline constexpr double far_arc_sagitta_mm = 0.001;

/// At most this many points per piece, whatever the arguments (with a far radius the sagitta
/// bound gives at most sqrt(reach / (2000 sagitta)) + 2 points: 22 for an A0 sheet).
inline constexpr int max_far_arc_points = 4096;

/// The disc that holds everything that can show: e.g. the page's centre and its half-diagonal plus
/// the line width. mm.
struct ViewDisc {
  Vec2 centre;
  double reach = 0;
};

/// The pieces (none, one or two) of the arc of centre `c` and radius `r` from angle `t0` to `t1`
/// (radians, either direction, |t1 - t0| <= 2 pi) that lie within the angular extent of `view`
/// as seen from `c`: each a polyline running from t0 towards t1, its vertices on the circle, its
/// chords at most `sagitta` from the arc (r (1 - cos(dt / 2)) <= r dt^2 / 8 = sagitta for the
/// angle step dt = sqrt(8 sagitta / r)) unless max_far_arc_points binds. Empty when the circle
/// misses the view (|r - |c - view.centre|| >= view.reach). Every point of the arc within the
/// view is within `sagitta` of a piece.
std::vector<Ring> far_arc_pieces(const Vec2& c, double r, double t0, double t1,
                                 const ViewDisc& view, double sagitta);

/// A filled circle of far radius (r > 2 view.reach) against the view.
struct FarDisc {
  enum class Cover { none, part, all } cover = Cover::none;
  Ring outline;   ///< part: the circle within the view's angular extent (far_arc_pieces)
  Ring interior;  ///< part: `outline` closed inwards past the view; the circle's inside there
};
FarDisc far_disc(const Vec2& c, double r, const ViewDisc& view, double sagitta);

/// Sides of the regular polygon inscribed in a circle of radius `r` whose sagitta is at most
/// `sagitta` (same unit): ceil(pi / acos(1 - sagitta / r)), at least 16 (also for r <= sagitta)
/// and at most 65536 (the sagitta then grows to r (1 - cos(pi / 65536)), 1.1e-9 r: 0.01 mm for
/// r = 8.7 km on paper). Hatching clips to such polygons.
int circle_polygon_sides(double r, double sagitta);

}  // namespace offtrack::render

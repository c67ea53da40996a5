// Clearance and conflicts: the swept envelope grown by a clearance, and where it crosses the
// obstacle lines and polygons of a plan (kerbs, islands).
//
// Offset. offset_envelope() grows the envelope by C metres with Clipper's ClipperOffset (round
// joins) on the envelope's integer grid (kEnvelopeScale). Clipper approximates each round join by
// chords whose sagitta is at most `arc_tolerance` (default 1 mm), lying inside the true circle,
// so the offset boundary is within arc_tolerance + 1 um inside the exact Minkowski sum of the
// computed envelope and a disc of radius C; with the envelope's own bound (swept.hpp) the error
// against the exact swept area plus C is at most envelope tolerance + arc_tolerance.
//
// Conflicts. Each obstacle (a bulge polyline: arcs are flattened to chords of sagitta <=
// flatten_tolerance, default 1 mm, which lie inside the arc) is cut at every crossing with the
// region's boundary; the runs of pieces inside the region, joined across vertices, are the
// conflicts. Crossings are found through a uniform grid over the region's edges (cell size from
// the mean edge length), so the cost is O((n + m) * k) for n obstacle segments, m region edges
// and k edges per cell, not O(n m); obstacle segments outside the region's bounding box cost one
// test. A conflict's max_intrusion is the greatest distance, over the obstacle run inside the
// region, to the region's boundary: how far the envelope reaches past the line there. The
// distance is 1-Lipschitz along the run, so branch and bound on the bound (d_a + d_b + l) / 2 of
// each interval finds the maximum to within sample_step / 2 (default 1 mm) with a few dozen
// distance queries per run. `where` is the point of greatest intrusion.
//
// s_from, s_to. locate() scans the trajectory's samples: the first and last lead-path arc length
// at which some unit's body rectangle, grown by the clearance, comes within the sample chord
// bound (swept.hpp) of the conflict's run.
#pragma once

#include <cstddef>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::geom {

struct Obstacle {
  std::vector<Vec2> points;    ///< metres
  std::vector<double> bulges;  ///< one per point (empty: all straight)
  bool closed = false;
};

struct ConflictOptions {
  double flatten_tolerance = 0.001;  ///< metres: chord sagitta for obstacle arcs
  double sample_step = 0.002;        ///< metres: twice the intrusion's error bound
};

struct Conflict {
  std::size_t obstacle = 0;     ///< index into the obstacles
  std::vector<Vec2> run;        ///< the obstacle's polyline inside the region, metres
  double max_intrusion = 0;     ///< metres
  Vec2 where{0.0, 0.0};         ///< point of greatest intrusion, metres
  double s_from = 0, s_to = 0;  ///< lead-path arc lengths, metres (see locate())
};

/// The envelope grown by `clearance` metres (>= 0; 0 returns the envelope), round joins.
std::vector<PolygonWithHoles> offset_envelope(const std::vector<PolygonWithHoles>& envelope,
                                              double clearance, double arc_tolerance = 0.001);

/// An obstacle as straight segments (arcs flattened), metres.
std::vector<Vec2> flatten(const Obstacle& obstacle, double flatten_tolerance);

/// Every run of an obstacle inside `region`, ordered by obstacle then along it.
std::vector<Conflict> find_conflicts(const std::vector<PolygonWithHoles>& region,
                                     const std::vector<Obstacle>& obstacles,
                                     const ConflictOptions& options = {});

/// Fills s_from / s_to of each conflict from the trajectory sampled at `samples` (SweptPath's).
void locate(std::vector<Conflict>& conflicts, const Trajectory& trajectory,
            const std::vector<double>& samples, double clearance, double tolerance);

}  // namespace offtrack::geom

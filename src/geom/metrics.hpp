// Design metrics of a maneuver, for the whole maneuver and as functions of the lead-path arc
// length s: swept width, offtracking, articulation, steering, and the radii a turning template
// dimensions about the first arc's centre.
#pragma once

#include <optional>
#include <vector>

#include "geom/swept.hpp"
#include "geom/trajectory.hpp"

namespace offtrack::geom {

/// Radii about the centre of the path's first arc (only when the path has an arc), metres.
struct ArcMetrics {
  std::size_t segment = 0;  ///< index of the first arc segment
  Vec2 centre;              ///< its centre
  int turn_side = 0;        ///< +1 left turn, -1 right turn
  double ctr = 0;           ///< centreline turning radius: the lead point's radius on the arc
  double outer_front_wheel_radius = 0;     ///< largest radius of the outer front wheel (outer tyre
                                           ///< face) while the lead point is on the arc
  double outer_front_overhang_radius = 0;  ///< largest radius of the outer front body corner then
  double min_inside_radius = 0;  ///< closest approach of the swept area to the centre over the
                                 ///< whole maneuver (0 if the envelope covers the centre)
};

struct Metrics {
  double swept_area = 0;                  ///< m^2
  double max_swept_width = 0;             ///< metres
  std::vector<double> max_offtracking;    ///< per unit: largest distance of its effective rear
                                          ///< axle from the lead point's path, metres
  std::vector<double> max_articulation;   ///< per coupling: largest |articulation|, radians
  double max_steer = 0;                   ///< largest |steer| of unit 1 (bicycle model), radians
  std::optional<ArcMetrics> arc;

  // The same as functions of s (one entry per sample in `s`).
  std::vector<double> s;                          ///< metres
  std::vector<double> swept_width;                ///< metres: the envelope's extent along the
                                                  ///< lead path's normal through the lead point
  std::vector<std::vector<double>> offtracking;   ///< [unit][sample], metres
  std::vector<std::vector<double>> articulation;  ///< [coupling][sample], radians, signed
  std::vector<double> steer;                      ///< radians, signed (+ left)
};

/// The side the maneuver turns to: the sign of the first arc's (or spiral's) curvature; for a
/// path without curvature, +1.
int turn_side(const Path& path);

/// Computes the metrics, sampling every `step` metres of s (> 0) and at the end.
Metrics analyze(const Trajectory& trajectory, const SweptPath& swept, double step = 0.05);

}  // namespace offtrack::geom

// Design metrics of a maneuver, for the whole maneuver and as functions of the lead-path arc
// length s: swept width, offtracking, articulation, steering, and the radii a turning template
// dimensions about the first arc's centre.
//
// Definitions and accuracy (tol = SweptPath::tolerance, the envelope's Hausdorff bound; every
// "max" is the largest value over the samples s = 0, step, 2 step, ... and the end, so a peak
// between two samples is missed by at most step x its slope there):
//  - swept_area: SweptPath::area. Error <= perimeter x tol (plus the Clipper grid, 1 um).
//  - swept width at s: the length of the interval, on the line through the lead point along the
//    lead path's normal, that lies inside the envelope and contains the lead point (the lead point
//    is inside unit 1's body when front_overhang >= 0; otherwise the interval nearest to it is
//    taken), cut at the lead path's centre of curvature (p + n / kappa) when kappa != 0: a radial
//    measurement, so that once the swept area covers the turn centre (a long tight turn) the far
//    side of the turn is not counted. Each end is within tol of the continuous envelope's (the
//    cut is exact): error <= 2 tol. Limitation: the envelope is the whole maneuver's, so where the
//    vehicle sweeps across the same line at another time (the approach of a turn of 270 degrees
//    or more lies beside the turn's own swept area) that area is counted too: Sayers Table 1 on
//    his 360-degree turn measures 90 ft across the approach straight.
//  - offtracking of unit j at s: the distance from its effective rear axle R_j(s) to the lead
//    point's path, searched over the path within D of arc length of s (D = the chain length
//    sum(L_j + |lambda_j|), which bounds |R_j - lead point|), with the path extended beyond both
//    ends along its end tangents (the vehicle arrived along the start tangent and leaves along the
//    end tangent). A path that returns near itself after more than D of travel is not counted.
//    The nearest chord of a coarse polyline of the path (chords of at most 0.5 m) is found first,
//    then the foot point is refined on the analytic path by Newton's method on
//    (P(t) - R_j) . P'(t) = 0 to within kOfftrackingChordTolerance; R_j comes from the trajectory
//    (the solver's tolerance).
//  - articulation (VehicleState::articulation) and steer (VehicleState::steer): exact at the
//    samples, to the solver's tolerance.
//  - ctr: exact (the arc's radius); outer_front_wheel_steady / outer_front_overhang_steady: exact
//    (closed form, turn_radii.hpp). outer_front_wheel_radius / outer_front_overhang_radius: the
//    largest distance from the centre of the track (SweptPath, sampled at SweptPath::samples)
//    while the lead point is on the arc, the track being taken as the polyline through its
//    samples and cut at the arc's ends by linear interpolation: error <= tol (the sweep's chord
//    bound). min_inside_radius: the inner rear wheels' closest approach (turn_radii.hpp), error
//    <= tol. swept_inner_radius: the distance from the centre to the envelope polygons (0 when
//    the centre is inside), error <= tol. swept_path_width: error <= 2 tol.
#pragma once

#include <optional>
#include <vector>

#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::geom {

/// Accuracy (metres) of the offtracking foot-point search on the analytic lead path.
inline constexpr double kOfftrackingChordTolerance = 1e-6;

/// Radii about the centre of the path's first arc (only when the path has an arc), metres: the
/// numbers a turning template dimensions. Design values (what AASHTO prints and the sheet
/// dimensions): ctr, outer_front_wheel_steady (the design radius of the outer front wheel: for an
/// AASHTO design turn, the value the turn was built on), outer_front_overhang_steady and
/// min_inside_radius; swept_path_width is derived from them. Transient maxima (reached while
/// entering the arc, for the title block, named as such): outer_front_wheel_radius and
/// outer_front_overhang_radius.
struct ArcMetrics {
  std::size_t segment = 0;  ///< index of the first arc segment
  Vec2 centre;              ///< its centre, metres
  int turn_side = 0;        ///< the arc's side: +1 centre on the vehicle's left, -1 right
  double ctr = 0;           ///< centreline turning radius: the lead point's radius on the arc
  /// Steady radius of unit 1's outer front wheel (outer tyre face) on the arc, closed form
  /// (turn_radii.hpp): the design radius. 0 when ctr <= L1 (no steady state).
  double outer_front_wheel_steady = 0;
  /// Steady radius of unit 1's outer front body corner on the arc, closed form; 0 as above.
  double outer_front_overhang_steady = 0;
  double outer_front_wheel_radius = 0;     ///< TRANSIENT MAXIMUM: largest radius of the outer
                                           ///< front wheel while the lead point is on the arc
  double outer_front_overhang_radius = 0;  ///< TRANSIENT MAXIMUM of the outer front body corner
  /// Minimum inside radius (AASHTO): closest approach of the path of any unit's inner rear wheel
  /// (tyre face at track/2, effective rear axle) to the centre over the whole maneuver.
  double min_inside_radius = 0;
  /// Closest approach of the swept area to the centre over the whole maneuver (0 if the envelope
  /// covers the centre): below min_inside_radius where a body is wider than its track.
  double swept_inner_radius = 0;
  /// Max swept path width, radial definition: outer_front_overhang_radius minus the inner edge
  /// of the swept path, min(min_inside_radius, swept_inner_radius): the band between the path of
  /// the outer front overhang and that of the inner rear wheel about the turn centre, as an
  /// AASHTO turning-path exhibit bounds it, widened where a body cuts inside the wheel's path
  /// (a turn that ends before the trailer has settled).
  double swept_path_width = 0;
};

struct Metrics {
  double swept_area = 0;       ///< m^2
  double max_swept_width = 0;  ///< metres: largest swept_width over every sample
  /// Largest swept_width over the samples where the lead path curves (kappa != 0): the width
  /// along the lead path's normal within the turn only, metres.
  double max_swept_width_in_turn = 0;
  std::vector<double> max_offtracking;   ///< per unit: largest distance of its effective rear
                                         ///< axle from the lead point's path, metres
  std::vector<double> max_articulation;  ///< per coupling: largest |articulation|, radians
  double max_steer = 0;                  ///< largest |steer| of unit 1 (bicycle model), radians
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

/// Computes the metrics of `swept` (the sweep of `trajectory`), sampling every `step` metres of s
/// and at the end (an interior sample within 1e-9 m of the end is dropped). Throws
/// std::invalid_argument unless step is finite and > 0.
Metrics analyze(const Trajectory& trajectory, const SweptPath& swept, double step = 0.05);

}  // namespace offtrack::geom

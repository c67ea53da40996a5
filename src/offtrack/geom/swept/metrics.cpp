// Design metrics of a maneuver. See metrics.hpp for the definitions and their accuracy.
//
// Notation: s the lead point's arc length; P(s) the lead point, h(s) the facing heading, kappa the
// facing curvature, sigma the driving direction (path.hpp); R_j the effective rear axle of unit j
// (trajectory.hpp); D the chain length sum_j (L_j + |lambda_j|), a bound on |R_j - P|.
#include "offtrack/geom/swept/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "offtrack/geom/core/roots.hpp"
#include "offtrack/geom/swept/polygon_query.hpp"
#include "offtrack/geom/swept/turn_radii.hpp"

namespace offtrack::geom {

namespace {

using detail::Edge;
using detail::EdgeGrid;
using detail::envelope_edges;
using detail::inside;
using detail::segment_distance;

/// Length of the interval of the line p + t n (|n| = 1) inside the envelope that contains t = 0
/// (or, if p is outside, the interval nearest to it; 0 if the line misses the envelope), cut at
/// t = 1/kappa, the lead path's centre of curvature, when kappa != 0.
double chord_width(const EdgeGrid& grid, const Vec2& p, const Vec2& n, double kappa) {
  const Vec2 m(n.y(), -n.x());  // along the path: the line is {q : (q - p) . m = 0}
  std::vector<double> ts;
  grid.along_line(p, n, [&](const Edge& e) {
    const double da = (e.a - p).dot(m), db = (e.b - p).dot(m);
    if ((da > 0) == (db > 0)) return;  // half-open: a vertex on the line counts once
    const Vec2 x = e.a + (e.b - e.a) * (da / (da - db));
    ts.push_back((x - p).dot(n));
  });
  if (ts.size() < 2) return 0.0;
  std::sort(ts.begin(), ts.end());
  // Inside intervals are [ts[0], ts[1]], [ts[2], ts[3]], ...
  double best_gap = std::numeric_limits<double>::infinity(), width = 0.0;
  double lo_best = 0.0, hi_best = 0.0;
  for (std::size_t k = 0; k + 1 < ts.size(); k += 2) {
    const double lo = ts[k], hi = ts[k + 1];
    const double gap = lo > 0 ? lo : (hi < 0 ? -hi : 0.0);
    if (gap < best_gap) {
      best_gap = gap;
      width = hi - lo;
      lo_best = lo;
      hi_best = hi;
    }
    if (gap == 0.0) break;
  }
  if (kappa != 0) {
    const double c = 1.0 / kappa;
    if (c > 0)
      hi_best = std::min(hi_best, c);
    else
      lo_best = std::max(lo_best, c);
    width = std::max(0.0, hi_best - lo_best);
  }
  return width;
}

/// The lead path as a coarse polyline (chords of at most 0.5 m), extended by its end tangents over
/// `extension` metres before s = 0 and after the end; distances are refined on the analytic path.
struct PathPolyline {
  const Path& path;
  std::vector<double> s;
  std::vector<Vec2> p;

  PathPolyline(const Path& path_, double extension) : path(path_) {
    const PathPoint first = path.at(0.0);
    s.push_back(-extension);
    p.push_back(first.position - extension * first.direction * unit(first.heading));
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Segment& seg = path.segment(i);
      const double s0 = path.segment_start(i);
      const auto n = static_cast<std::size_t>(std::ceil(seg.length / 0.5));
      for (std::size_t k = 0; k < n; ++k) {
        const double sk = s0 + seg.length * static_cast<double>(k) / static_cast<double>(n);
        s.push_back(sk);
        p.push_back(path.at(sk, i).position);
      }
    }
    const PathPoint last = path.at(path.length());
    s.push_back(path.length());
    p.push_back(last.position);
    s.push_back(path.length() + extension);
    p.push_back(last.position + extension * last.direction * unit(last.heading));
  }

  /// Distance from q to the path over the arc-length window [lo, hi]: the nearest coarse chord,
  /// then Newton on the analytic path from the chord's foot point (the extensions are straight,
  /// their chords exact).
  double distance(const Vec2& q, double lo, double hi) const {
    auto first = std::upper_bound(s.begin(), s.end(), lo);
    std::size_t k = first == s.begin() ? 0 : static_cast<std::size_t>(first - s.begin()) - 1;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_k = k;
    for (; k + 1 < s.size() && s[k] <= hi; ++k) {
      const double d = segment_distance(q, p[k], p[k + 1]);
      if (d < best) {
        best = d;
        best_k = k;
      }
    }
    if (!std::isfinite(best) || best_k == 0 || best_k + 2 >= s.size()) return best;  // extension
    // Bracket: the chords either side of the nearest one (the foot is within a chord of it).
    const double a = s[best_k - 1], b = s[std::min(best_k + 2, s.size() - 2)];
    const Vec2 ab = p[best_k + 1] - p[best_k];
    double t = s[best_k] + (s[best_k + 1] - s[best_k]) *
                               std::clamp((q - p[best_k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    // Newton on g(t) = (P(t) - q) . P'(t), g' = 1 + kappa (P - q) . n, kept inside [a, b]; g' is
    // floored at 1e-3 so that a point beyond the centre of curvature still steps towards the
    // nearest foot (geom/core/roots.hpp).
    t = newton_root(
        [&](double x) {
          const PathPoint pt = path.at(x);
          const Vec2 d = pt.position - q;
          const Vec2 tangent = pt.direction * unit(pt.heading);  // dP/ds
          const double g = d.dot(tangent);
          const double dg = 1.0 + pt.curvature * d.dot(left_normal(pt.heading));
          return std::pair<double, double>(g, std::max(dg, 1e-3));
        },
        t, a, b, kOfftrackingChordTolerance);
    // Not min() with the chord distance: on the inside of a curve a chord is nearer than the arc.
    return (path.at(t).position - q).norm();
  }
};

/// Largest |q - c| over the track's polyline cut to lead arc lengths [sa, sb] (the distance from
/// a point is convex along each chord, so the vertices and the two cut points suffice).
double max_radius(const Track& track, const Vec2& c, double sa, double sb) {
  const std::vector<double>& ts = track.s;
  const std::vector<Vec2>& ps = track.points;
  double best = 0.0;
  auto at = [&](double s) {  // linear interpolation within the track's range
    auto it = std::upper_bound(ts.begin(), ts.end(), s);
    if (it == ts.begin()) return ps.front();
    if (it == ts.end()) return ps.back();
    const std::size_t k = static_cast<std::size_t>(it - ts.begin());
    const double w = (s - ts[k - 1]) / (ts[k] - ts[k - 1]);
    return Vec2(ps[k - 1] + w * (ps[k] - ps[k - 1]));
  };
  if (ts.empty()) return 0.0;
  best = std::max((at(sa) - c).norm(), (at(sb) - c).norm());
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (ts[k] >= sa && ts[k] <= sb) best = std::max(best, (ps[k] - c).norm());
  return best;
}

}  // namespace

int turn_side(const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& seg = path.segment(i);
    if (seg.kind == SegmentKind::straight) continue;
    // A spiral may start straight: its sign is that of whichever end is curved.
    const double k = seg.kappa_from != 0 ? seg.kappa_from : seg.kappa_to;
    if (k != 0) return k > 0 ? +1 : -1;
  }
  return +1;
}

Metrics analyze(const Trajectory& trajectory, const SweptPath& swept, double step) {
  if (!(std::isfinite(step) && step > 0))
    throw std::invalid_argument("analyze: the sampling step must be a positive, finite length");
  const Vehicle& vehicle = trajectory.vehicle();
  const Path& path = trajectory.path();
  const std::size_t n = vehicle.size();
  const double length = trajectory.length();

  double chain = 0.0;  // D
  for (const Unit& u : vehicle.units) chain += u.wheelbase + std::abs(u.hitch);
  // On a circle the radial foot of R_j lies at most (pi/2) L behind the lead point: 2D covers it.
  const double window = 2.0 * chain;

  const std::vector<Edge> edges = envelope_edges(swept.envelope);
  const EdgeGrid grid(edges);
  const PathPolyline polyline(path, window);

  Metrics m;
  m.swept_area = swept.area;
  m.offtracking.assign(n, {});
  m.articulation.assign(n - 1, {});
  m.max_offtracking.assign(n, 0.0);
  m.max_articulation.assign(n - 1, 0.0);

  VehicleState st;
  auto sample = [&](double s) {
    trajectory.at(s, st);
    m.s.push_back(s);
    const double w =
        chord_width(grid, st.lead.position, left_normal(st.lead.heading), st.lead.curvature);
    m.swept_width.push_back(w);
    m.max_swept_width = std::max(m.max_swept_width, w);
    if (st.lead.curvature != 0) m.max_swept_width_in_turn = std::max(m.max_swept_width_in_turn, w);
    for (std::size_t j = 0; j < n; ++j) {
      const double d = polyline.distance(st.rear[j], s - window, s + window);
      m.offtracking[j].push_back(d);
      m.max_offtracking[j] = std::max(m.max_offtracking[j], d);
    }
    for (std::size_t j = 0; j + 1 < n; ++j) {
      const double a = st.articulation(j);
      m.articulation[j].push_back(a);
      m.max_articulation[j] = std::max(m.max_articulation[j], std::abs(a));
    }
    const double steer = st.steer();
    m.steer.push_back(steer);
    m.max_steer = std::max(m.max_steer, std::abs(steer));
  };
  for (std::size_t k = 0;; ++k) {
    const double s = static_cast<double>(k) * step;
    if (!(s < length - 1e-9)) break;
    sample(s);
  }
  sample(length);

  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& seg = path.segment(i);
    if (seg.kind != SegmentKind::arc) continue;
    ArcMetrics a;
    a.segment = i;
    const Pose& start = path.segment_start_pose(i);
    const double kappa = seg.kappa_from;  // facing curvature: its sign names the centre's side
    a.centre = start.position + (1.0 / kappa) * left_normal(start.heading);
    a.turn_side = kappa > 0 ? +1 : -1;
    a.ctr = 1.0 / std::abs(kappa);
    const double sa = path.segment_start(i), sb = path.segment_start(i + 1);
    a.outer_front_wheel_radius = max_radius(swept.outer_front_wheel(a.turn_side), a.centre, sa, sb);
    a.outer_front_overhang_radius =
        max_radius(swept.outer_front_corner(a.turn_side), a.centre, sa, sb);
    if (!inside(edges, a.centre)) {
      double d = std::numeric_limits<double>::infinity();
      for (const Edge& e : edges) d = std::min(d, segment_distance(a.centre, e.a, e.b));
      a.swept_inner_radius = std::isfinite(d) ? d : 0.0;
    }
    const Unit& first = vehicle.units.front();
    a.outer_front_wheel_steady = steady_radius(first, a.ctr, first.wheelbase, 0.5 * first.track);
    a.outer_front_overhang_steady =
        steady_radius(first, a.ctr, first.wheelbase + first.front_overhang, 0.5 * first.width);
    a.min_inside_radius = inner_rear_wheel_radius(trajectory, swept, a.centre, a.turn_side);
    a.swept_path_width =
        a.outer_front_overhang_radius - std::min(a.min_inside_radius, a.swept_inner_radius);
    m.arc = a;
    break;
  }
  return m;
}

}  // namespace offtrack::geom

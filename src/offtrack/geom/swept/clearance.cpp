// Clearance offset and conflicts. See clearance.hpp.
#include "offtrack/geom/swept/clearance.hpp"
#include "offtrack/geom/swept/convex_overlap.hpp"

#include "offtrack/geom/swept/segment_grid.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace offtrack::geom {

namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;

Ring canonical_ring(Ring r) {
  auto lo = std::min_element(r.begin(), r.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::rotate(r.begin(), lo, r.end());
  return r;
}

}  // namespace

std::vector<PolygonWithHoles> offset_envelope(const std::vector<PolygonWithHoles>& envelope,
                                              double clearance, double arc_tolerance) {
  if (!(std::isfinite(clearance) && clearance >= 0))
    throw std::invalid_argument("clearance must be finite and >= 0");
  if (clearance == 0 || envelope.empty()) return envelope;
  double ox = std::numeric_limits<double>::infinity(), oy = ox;
  for (const auto& p : envelope)
    for (const Vec2& q : p.outer) {
      ox = std::min(ox, q.x());
      oy = std::min(oy, q.y());
    }
  ox = std::floor(ox);
  oy = std::floor(oy);
  auto to_path = [&](const Ring& r) {
    ClipperLib::Path p;
    for (const Vec2& q : r)
      p.emplace_back(static_cast<cInt>(std::llround((q.x() - ox) * kEnvelopeScale)),
                     static_cast<cInt>(std::llround((q.y() - oy) * kEnvelopeScale)));
    return p;
  };
  ClipperLib::ClipperOffset co(2.0, arc_tolerance * kEnvelopeScale);
  for (const auto& p : envelope) {
    co.AddPath(to_path(p.outer), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
    for (const Ring& h : p.holes)
      co.AddPath(to_path(h), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  }
  ClipperLib::PolyTree tree;
  co.Execute(tree, clearance * kEnvelopeScale);
  auto to_ring = [&](const ClipperLib::Path& p) {
    Ring r;
    for (const IntPoint& q : p)
      r.emplace_back(ox + static_cast<double>(q.X) / kEnvelopeScale,
                     oy + static_cast<double>(q.Y) / kEnvelopeScale);
    return canonical_ring(std::move(r));
  };
  std::vector<PolygonWithHoles> out;
  std::vector<const ClipperLib::PolyNode*> stack(tree.Childs.begin(), tree.Childs.end());
  while (!stack.empty()) {
    const ClipperLib::PolyNode* n = stack.back();
    stack.pop_back();
    PolygonWithHoles pw;
    pw.outer = to_ring(n->Contour);
    if (signed_area(pw.outer) < 0) std::reverse(pw.outer.begin() + 1, pw.outer.end());
    for (const ClipperLib::PolyNode* h : n->Childs) {
      Ring hr = to_ring(h->Contour);
      if (signed_area(hr) > 0) std::reverse(hr.begin() + 1, hr.end());
      pw.holes.push_back(std::move(hr));
      for (const ClipperLib::PolyNode* island : h->Childs) stack.push_back(island);
    }
    std::sort(pw.holes.begin(), pw.holes.end(), [](const Ring& a, const Ring& b) {
      return std::abs(signed_area(a)) > std::abs(signed_area(b));
    });
    out.push_back(std::move(pw));
  }
  std::sort(out.begin(), out.end(), [](const PolygonWithHoles& a, const PolygonWithHoles& b) {
    const double aa = signed_area(a.outer), ab = signed_area(b.outer);
    if (aa != ab) return aa > ab;
    return a.outer.front().x() < b.outer.front().x();
  });
  return out;
}

std::vector<Vec2> flatten(const Obstacle& o, double tol) {
  std::vector<Vec2> out;
  const std::size_t n = o.points.size();
  if (n == 0) return out;
  const std::size_t count = o.closed ? n : n - 1;
  out.push_back(o.points[0]);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 a = o.points[i], b = o.points[(i + 1) % n];
    const double bulge = o.bulges.empty() ? 0.0 : o.bulges[i];
    if (bulge != 0) {
      const Vec2 chord = b - a;
      const double c = chord.norm(), sweep = 4 * std::atan(bulge);
      const double r = c / (2 * std::abs(std::sin(sweep / 2)));
      const double step = r > tol ? 2 * std::acos(1 - tol / r) : pi / 2;
      const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / step)));
      const double h0 = std::atan2(chord.y(), chord.x()) - sweep / 2, k = (sweep > 0 ? 1 : -1) / r;
      const double len = r * std::abs(sweep);
      for (int j = 1; j < pieces; ++j) {
        const double s = len * j / pieces;
        out.push_back(a + s * (sinc(k * s) * unit(h0) + versinc(k * s) * left_normal(h0)));
      }
    }
    out.push_back(b);
  }
  return out;
}

namespace {

using detail::segment_segment;
using detail::SegmentGrid;

/// Greatest boundary distance along a run. The distance is 1-Lipschitz along the run, so on an
/// interval of length l with end values d_a, d_b it is at most (d_a + d_b + l) / 2: branch and
/// bound on that bound until it is within step / 2 of the best value found (Piyavskii's rule).
void intrusion(const SegmentGrid& g, Conflict& c, double step) {
  struct Interval {
    Vec2 a, b;
    double da, db, bound;
    bool operator<(const Interval& o) const { return bound < o.bound; }
  };
  std::vector<Interval> heap;
  double best = -1;
  Vec2 where = c.run.front();
  auto consider = [&](const Vec2& p, double d) {
    if (d > best) best = d, where = p;
  };
  std::vector<double> dv(c.run.size());
  for (std::size_t i = 0; i < c.run.size(); ++i) {
    dv[i] = g.distance(c.run[i]);
    consider(c.run[i], dv[i]);
  }
  for (std::size_t i = 0; i + 1 < c.run.size(); ++i) {
    const double l = (c.run[i + 1] - c.run[i]).norm();
    heap.push_back({c.run[i], c.run[i + 1], dv[i], dv[i + 1], (dv[i] + dv[i + 1] + l) / 2});
  }
  std::make_heap(heap.begin(), heap.end());
  while (!heap.empty() && heap.front().bound > best + step / 2) {
    std::pop_heap(heap.begin(), heap.end());
    const Interval iv = heap.back();
    heap.pop_back();
    const Vec2 m = 0.5 * (iv.a + iv.b);
    const double dm = g.distance(m), half = (iv.b - iv.a).norm() / 2;
    consider(m, dm);
    for (const Interval& sub : {Interval{iv.a, m, iv.da, dm, (iv.da + dm + half) / 2},
                                Interval{m, iv.b, dm, iv.db, (dm + iv.db + half) / 2}}) {
      if (sub.bound <= best + step / 2) continue;
      heap.push_back(sub);
      std::push_heap(heap.begin(), heap.end());
    }
  }
  c.max_intrusion = std::max(0.0, best);
  c.where = where;
}

}  // namespace

std::vector<Conflict> find_conflicts(const std::vector<PolygonWithHoles>& region,
                                     const std::vector<Obstacle>& obstacles,
                                     const ConflictOptions& options) {
  std::vector<Conflict> out;
  const SegmentGrid grid = SegmentGrid::of_rings(region);
  if (grid.empty()) return out;
  std::vector<double> ts;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const std::vector<Vec2> line = flatten(obstacles[k], options.flatten_tolerance);
    std::vector<Conflict> runs;
    Conflict cur;
    cur.obstacle = k;
    bool open = false, first_open_at_start = false;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Vec2 p = line[i], q = line[i + 1];
      if (!grid.overlaps(p.cwiseMin(q), p.cwiseMax(q))) {
        if (open) runs.push_back(cur), open = false;
        continue;
      }
      ts.assign({0.0, 1.0});
      grid.crossings(p, q, ts);
      std::sort(ts.begin(), ts.end());
      for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
        if (ts[j + 1] - ts[j] <= 0) continue;
        const Vec2 a = p + ts[j] * (q - p), b = p + ts[j + 1] * (q - p);
        if (grid.inside(0.5 * (a + b))) {
          if (!open) {
            cur.run = {a};
            open = true;
            if (i == 0 && j == 0) first_open_at_start = true;
          }
          cur.run.push_back(b);
        } else if (open) {
          runs.push_back(cur);
          open = false;
        }
      }
    }
    const bool last_open = open;
    if (open) runs.push_back(cur);
    // A closed obstacle's run through its first vertex is one run.
    if (obstacles[k].closed && first_open_at_start && last_open && runs.size() > 1) {
      Conflict& last = runs.back();
      last.run.insert(last.run.end(), runs.front().run.begin() + 1, runs.front().run.end());
      runs.front() = last;
      runs.pop_back();
    }
    for (Conflict& c : runs) {
      intrusion(grid, c, options.sample_step);
      out.push_back(std::move(c));
    }
  }
  return out;
}

void locate(std::vector<Conflict>& conflicts, const Trajectory& trajectory,
            const std::vector<double>& samples, double clearance, double tolerance) {
  if (conflicts.empty() || samples.empty()) return;
  const Vehicle& v = trajectory.vehicle();
  std::vector<bool> found(conflicts.size(), false);
  VehicleState st;
  for (double s : samples) {
    trajectory.at(s, st);
    for (std::size_t j = 0; j < v.size(); ++j) {
      const auto body = body_corners(v, st, j);
      Vec2 lo = body[0], hi = body[0];
      for (const Vec2& p : body) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const double reach = clearance + tolerance;
      for (std::size_t c = 0; c < conflicts.size(); ++c) {
        Conflict& k = conflicts[c];
        bool near = false;
        for (std::size_t i = 0; i + 1 < k.run.size() && !near; ++i) {
          const Vec2 a = k.run[i], b = k.run[i + 1];
          const Vec2 slo = a.cwiseMin(b), shi = a.cwiseMax(b);
          if (slo.x() > hi.x() + reach || slo.y() > hi.y() + reach || shi.x() < lo.x() - reach ||
              shi.y() < lo.y() - reach)
            continue;
          // Inside the rectangle, or within reach of one of its edges.
          const Vec2 e0 = body[1] - body[2], e1 = body[3] - body[2];
          const Vec2 m = 0.5 * (a + b) - body[2];
          const double u = m.dot(e0) / e0.squaredNorm(), w = m.dot(e1) / e1.squaredNorm();
          if (u >= 0 && u <= 1 && w >= 0 && w <= 1) near = true;
          for (int e = 0; e < 4 && !near; ++e)
            if (segment_segment(a, b, body[static_cast<std::size_t>(e)],
                                body[static_cast<std::size_t>((e + 1) % 4)]) <= reach)
              near = true;
        }
        if (!near) continue;
        if (!found[c]) k.s_from = s;
        found[c] = true;
        k.s_to = s;
      }
    }
  }
}

}  // namespace offtrack::geom

// An independent oracle for swept envelopes: the union of body rectangles at a very fine step of
// lead travel, rasterised by scan lines (rows of constant y and columns of constant x, each an
// exact union of x- or y-intervals), plus the geometry needed to compare it with a polygon set.
//
// It shares nothing with swept.cpp beyond Trajectory::at: no Clipper, its own rectangle corners
// (from theta and the rear axle), its own point-in-polygon and distance code.
//
// Oracle error: the discrete poses miss at most the travel of a body point over one step (v * ds,
// v <= max |dP/ds|) near the boundary; boundary points are sampled every `d` along both axes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::test {

using geom::Vec2;

/// Union of intervals on a set of parallel scan lines.
class ScanLines {
 public:
  ScanLines(double origin, double spacing, std::size_t n) : o_(origin), d_(spacing), lines_(n) {}
  double coord(std::size_t i) const { return o_ + (static_cast<double>(i) + 0.5) * d_; }
  std::size_t size() const { return lines_.size(); }
  const std::vector<std::pair<double, double>>& line(std::size_t i) const { return lines_[i]; }
  double spacing() const { return d_; }
  /// Index range [i0, i1) of lines with coord in [lo, hi].
  std::pair<std::size_t, std::size_t> range(double lo, double hi) const {
    const double a = std::ceil((lo - o_) / d_ - 0.5), b = std::floor((hi - o_) / d_ - 0.5);
    const auto n = static_cast<double>(lines_.size());
    const double i0 = std::clamp(a, 0.0, n), i1 = std::clamp(b + 1, 0.0, n);
    return {static_cast<std::size_t>(i0), static_cast<std::size_t>(std::max(i0, i1))};
  }
  void insert(std::size_t i, double lo, double hi) {
    auto& v = lines_[i];
    for (std::size_t k = 0; k < v.size();) {
      if (v[k].first <= hi && v[k].second >= lo) {
        lo = std::min(lo, v[k].first);
        hi = std::max(hi, v[k].second);
        v[k] = v.back();
        v.pop_back();
      } else {
        ++k;
      }
    }
    v.emplace_back(lo, hi);
  }
  /// Nearest line index to coordinate c (clamped).
  std::size_t nearest(double c) const {
    const double i = std::round((c - o_) / d_ - 0.5);
    return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(lines_.size() - 1)));
  }

 private:
  double o_, d_;
  std::vector<std::vector<std::pair<double, double>>> lines_;
};

/// A bucket grid of points or segments for nearest queries.
class Buckets {
 public:
  explicit Buckets(double cell) : c_(cell) {}
  void add_segment(const Vec2& a, const Vec2& b) {
    const std::size_t id = a_.size();
    a_.push_back(a);
    b_.push_back(b);
    const auto [i0, j0] = key(a.cwiseMin(b));
    const auto [i1, j1] = key(a.cwiseMax(b));
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) map_[pack(i, j)].push_back(id);
  }
  /// Distance from q to the nearest segment within `rmax` (rmax if none is that close).
  double distance(const Vec2& q, double rmax) const {
    double best = rmax;
    const auto [i0, j0] = key(q - Vec2(rmax, rmax));
    const auto [i1, j1] = key(q + Vec2(rmax, rmax));
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) {
        const auto it = map_.find(pack(i, j));
        if (it == map_.end()) continue;
        for (std::size_t id : it->second) {
          const Vec2 a = a_[id], ab = b_[id] - a_[id];
          const double l2 = ab.squaredNorm();
          const double t = l2 > 0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
          best = std::min(best, (a + t * ab - q).norm());
        }
      }
    return best;
  }

 private:
  std::pair<long, long> key(const Vec2& p) const {
    return {static_cast<long>(std::floor(p.x() / c_)), static_cast<long>(std::floor(p.y() / c_))};
  }
  static std::uint64_t pack(long i, long j) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
           static_cast<std::uint32_t>(j);
  }
  double c_;
  std::vector<Vec2> a_, b_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> map_;
};

/// Corners of unit j's body rectangle at a state, from theta and the rear axle only.
inline std::array<Vec2, 4> oracle_corners(const geom::Unit& u, const geom::VehicleState& st,
                                          std::size_t j) {
  const Vec2 e(std::cos(st.theta[j]), std::sin(st.theta[j])), n(-e.y(), e.x());
  const double xf = u.wheelbase + u.front_overhang, xr = xf - u.length, hw = u.width / 2;
  const Vec2 r = st.rear[j];
  return {r + xf * e + hw * n, r + xr * e + hw * n, r + xr * e - hw * n, r + xf * e - hw * n};
}

struct RasterOracle {
  ScanLines rows, cols;  ///< rows: intervals in x at fixed y; cols: intervals in y at fixed x
  double area() const {
    double a = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (const auto& iv : rows.line(i)) a += iv.second - iv.first;
    return a * rows.spacing();
  }
  bool inside(const Vec2& p) const {
    for (const auto& iv : rows.line(rows.nearest(p.y())))
      if (p.x() >= iv.first && p.x() <= iv.second) return true;
    return false;
  }
  std::vector<Vec2> boundary_points() const {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (const auto& iv : rows.line(i)) {
        out.emplace_back(iv.first, rows.coord(i));
        out.emplace_back(iv.second, rows.coord(i));
      }
    for (std::size_t i = 0; i < cols.size(); ++i)
      for (const auto& iv : cols.line(i)) {
        out.emplace_back(cols.coord(i), iv.first);
        out.emplace_back(cols.coord(i), iv.second);
      }
    return out;
  }
};

/// Intersection of the line {coordinate axis `a` = c} with a convex quadrilateral: the interval
/// of the other coordinate. Returns false if it misses.
inline bool slice(const std::array<Vec2, 4>& q, int a, double c, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  const int b = 1 - a;
  for (int k = 0; k < 4; ++k) {
    const Vec2& p = q[k];
    const Vec2& r = q[(k + 1) % 4];
    const double pa = p[a], ra = r[a];
    if ((pa - c) * (ra - c) > 0 || pa == ra) continue;
    const double t = (c - pa) / (ra - pa);
    const double v = p[b] + t * (r[b] - p[b]);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return lo <= hi;
}

/// Rasterises every unit's body at lead-travel steps of `ds` over the box [lo, hi] with scan
/// lines every `d` metres.
inline RasterOracle raster_oracle(const geom::Trajectory& t, double ds, double d, Vec2 lo,
                                  Vec2 hi) {
  const auto nr = static_cast<std::size_t>(std::ceil((hi.y() - lo.y()) / d));
  const auto nc = static_cast<std::size_t>(std::ceil((hi.x() - lo.x()) / d));
  RasterOracle o{ScanLines(lo.y(), d, nr), ScanLines(lo.x(), d, nc)};
  const auto n = static_cast<long>(std::ceil(t.length() / ds));
  geom::VehicleState st;
  for (long k = 0; k <= n; ++k) {
    t.at(std::min(t.length(), static_cast<double>(k) * t.length() / static_cast<double>(n)), st);
    for (std::size_t j = 0; j < t.vehicle().size(); ++j) {
      const auto q = oracle_corners(t.vehicle().units[j], st, j);
      Vec2 mn = q[0], mx = q[0];
      for (const Vec2& p : q) {
        mn = mn.cwiseMin(p);
        mx = mx.cwiseMax(p);
      }
      double a, b;
      const auto [r0, r1] = o.rows.range(mn.y(), mx.y());
      for (std::size_t i = r0; i < r1; ++i)
        if (slice(q, 1, o.rows.coord(i), a, b)) o.rows.insert(i, a, b);
      const auto [c0, c1] = o.cols.range(mn.x(), mx.x());
      for (std::size_t i = c0; i < c1; ++i)
        if (slice(q, 0, o.cols.coord(i), a, b)) o.cols.insert(i, a, b);
    }
  }
  return o;
}

/// Point in a polygon set with holes (crossing number over every ring).
class EnvelopeIndex {
 public:
  EnvelopeIndex(const std::vector<geom::PolygonWithHoles>& env, double cell)
      : edges_(cell), band_(cell) {
    for (const auto& p : env) {
      add(p.outer);
      for (const auto& h : p.holes) add(h);
    }
  }
  bool inside(const Vec2& q) const {
    const auto it = bands_.find(static_cast<long>(std::floor(q.y() / band_)));
    if (it == bands_.end()) return false;
    bool in = false;
    for (std::size_t id : it->second) {
      const Vec2 &a = a_[id], &b = b_[id];
      if ((a.y() > q.y()) != (b.y() > q.y())) {
        const double x = a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        if (x > q.x()) in = !in;
      }
    }
    return in;
  }
  double boundary_distance(const Vec2& q, double rmax) const { return edges_.distance(q, rmax); }
  /// Points along every edge, at most `step` apart (vertices included).
  std::vector<Vec2> boundary_points(double step) const {
    std::vector<Vec2> out;
    for (std::size_t id = 0; id < a_.size(); ++id) {
      const int n = std::max(1, static_cast<int>(std::ceil((b_[id] - a_[id]).norm() / step)));
      for (int k = 0; k < n; ++k) out.push_back(a_[id] + (b_[id] - a_[id]) * (double(k) / n));
    }
    return out;
  }
  double perimeter() const {
    double p = 0;
    for (std::size_t id = 0; id < a_.size(); ++id) p += (b_[id] - a_[id]).norm();
    return p;
  }

 private:
  void add(const geom::Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Vec2 a = r[k], b = r[(k + 1) % r.size()];
      const std::size_t id = a_.size();
      a_.push_back(a);
      b_.push_back(b);
      edges_.add_segment(a, b);
      const long j0 = static_cast<long>(std::floor(std::min(a.y(), b.y()) / band_));
      const long j1 = static_cast<long>(std::floor(std::max(a.y(), b.y()) / band_));
      for (long j = j0; j <= j1; ++j) bands_[j].push_back(id);
    }
  }
  Buckets edges_;
  double band_;
  std::vector<Vec2> a_, b_;
  std::unordered_map<long, std::vector<std::size_t>> bands_;
};

struct EnvelopeErrors {
  double truth_outside = 0;     ///< largest distance of an oracle boundary point outside the
                                ///< envelope (the envelope misses swept area)
  double envelope_outside = 0;  ///< largest distance of an envelope boundary point outside the
                                ///< oracle (the envelope overshoots)
  double area_oracle = 0, area_envelope = 0, perimeter = 0;
  double hausdorff() const { return std::max(truth_outside, envelope_outside); }
};

/// Compares sweep() output with a raster oracle (ds, d in metres).
inline EnvelopeErrors compare_with_oracle(const geom::Trajectory& t, const geom::SweptPath& sw,
                                          double ds, double d) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : sw.envelope)
    for (const Vec2& q : p.outer) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  lo -= Vec2(0.2, 0.2);
  hi += Vec2(0.2, 0.2);
  const RasterOracle o = raster_oracle(t, ds, d, lo, hi);
  const EnvelopeIndex env(sw.envelope, 0.05);
  const double rmax = 0.5;
  EnvelopeErrors e;
  e.area_oracle = o.area();
  e.area_envelope = sw.area;
  e.perimeter = env.perimeter();
  for (const Vec2& q : o.boundary_points())
    if (!env.inside(q)) e.truth_outside = std::max(e.truth_outside, env.boundary_distance(q, rmax));
  Buckets ob(0.05);
  for (const Vec2& q : o.boundary_points()) ob.add_segment(q, q);
  for (const Vec2& p : env.boundary_points(d))
    if (!o.inside(p)) e.envelope_outside = std::max(e.envelope_outside, ob.distance(p, rmax));
  return e;
}

}  // namespace offtrack::test

// Queries on the envelope's polygons: their edges, a uniform grid of the edges for line queries
// (the spatial index behind the swept width), point-in-polygon and point-to-segment distance.
// Exact in floating point: no tolerance is involved.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/swept/envelope.hpp"

namespace offtrack::geom::detail {

struct Edge {
  Vec2 a, b;
};

/// Every edge of every ring (outer rings and holes alike: the rings of a union never cross, so
/// even-odd counting over all of them tells inside from outside).
std::vector<Edge> envelope_edges(const std::vector<PolygonWithHoles>& envelope);

/// Distance (metres) from q to the segment ab.
double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b);

/// A uniform grid over the envelope's edges, so a line query visits only the edges near the line
/// (about sqrt(E) cells instead of all E edges). Exact: every edge meeting the line is found.
class EdgeGrid {
 public:
  /// Bins `edges` (kept by reference: they must outlive the grid) into about sqrt(E) x sqrt(E)
  /// square cells over their bounding box.
  explicit EdgeGrid(const std::vector<Edge>& edges);

  /// Calls f(edge) once for every edge in a cell that the line p + t u (|u| = 1) crosses.
  template <class F>
  void along_line(const Vec2& p, const Vec2& u, F&& f) const {
    if (edges_.empty()) return;
    ++epoch_;
    // Clip the line to the grid's box, then visit the cells at half-cell steps plus their
    // neighbours (a line can graze a cell corner between two steps).
    double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
    for (int d = 0; d < 2; ++d) {
      if (std::abs(u[d]) < 1e-300) {
        if (p[d] < lo_[d] - cell_ || p[d] > hi_[d] + cell_) return;
        continue;
      }
      double a = (lo_[d] - cell_ - p[d]) / u[d], b = (hi_[d] + cell_ - p[d]) / u[d];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 > t1) return;
    for (double t = t0; t <= t1 + 0.5 * cell_; t += 0.5 * cell_) {
      const Vec2 q = p + t * u;
      const int ci = ix(q.x()), cj = iy(q.y());
      for (int i = std::max(ci - 1, 0); i <= std::min(ci + 1, nx_ - 1); ++i)
        for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, ny_ - 1); ++j)
          for (std::size_t k : bins_[j * nx_ + i])
            if (stamp_[k] != epoch_) {
              stamp_[k] = epoch_;
              f(edges_[k]);
            }
    }
  }

 private:
  int ix(double x) const { return std::clamp(static_cast<int>((x - lo_.x()) / cell_), 0, nx_ - 1); }
  int iy(double y) const { return std::clamp(static_cast<int>((y - lo_.y()) / cell_), 0, ny_ - 1); }
  const std::vector<Edge>& edges_;
  Vec2 lo_{0, 0}, hi_{0, 0};
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> bins_;
  mutable std::vector<unsigned> stamp_;
  mutable unsigned epoch_ = 0;
};

/// Even-odd point-in-envelope test (a ray towards +x, half-open in y).
bool inside(const std::vector<Edge>& edges, const Vec2& q);

}  // namespace offtrack::geom::detail

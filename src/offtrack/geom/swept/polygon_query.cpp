// Envelope polygon queries. See polygon_query.hpp.
#include "offtrack/geom/swept/polygon_query.hpp"

namespace offtrack::geom::detail {

std::vector<Edge> envelope_edges(const std::vector<PolygonWithHoles>& envelope) {
  std::vector<Edge> edges;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k)
      edges.push_back({ring[k], ring[(k + 1) % ring.size()]});
  };
  for (const PolygonWithHoles& p : envelope) {
    add_ring(p.outer);
    for (const Ring& h : p.holes) add_ring(h);
  }
  return edges;
}

double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

EdgeGrid::EdgeGrid(const std::vector<Edge>& edges) : edges_(edges), stamp_(edges.size(), 0) {
  if (edges.empty()) return;
  lo_ = hi_ = edges.front().a;
  for (const Edge& e : edges) {
    lo_ = lo_.cwiseMin(e.a).cwiseMin(e.b);
    hi_ = hi_.cwiseMax(e.a).cwiseMax(e.b);
  }
  const Vec2 size = (hi_ - lo_).cwiseMax(Vec2(1e-9, 1e-9));
  const double cells = std::max(1.0, std::sqrt(static_cast<double>(edges.size())));
  cell_ = std::max(size.x(), size.y()) / cells;
  nx_ = static_cast<int>(size.x() / cell_) + 1;
  ny_ = static_cast<int>(size.y() / cell_) + 1;
  bins_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Vec2 a = edges[k].a.cwiseMin(edges[k].b), b = edges[k].a.cwiseMax(edges[k].b);
    for (int i = ix(a.x()); i <= ix(b.x()); ++i)
      for (int j = iy(a.y()); j <= iy(b.y()); ++j) bins_[j * nx_ + i].push_back(k);
  }
}

bool inside(const std::vector<Edge>& edges, const Vec2& q) {
  bool in = false;
  for (const Edge& e : edges) {
    if ((e.a.y() > q.y()) == (e.b.y() > q.y())) continue;
    const double x = e.a.x() + (q.y() - e.a.y()) * (e.b.x() - e.a.x()) / (e.b.y() - e.a.y());
    if (x > q.x()) in = !in;
  }
  return in;
}

}  // namespace offtrack::geom::detail

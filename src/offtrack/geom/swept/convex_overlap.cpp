#include "offtrack/geom/swept/convex_overlap.hpp"

#include <cmath>

namespace offtrack::geom {
namespace {

std::vector<Vec2> counter_clockwise(std::vector<Vec2> ring) {
  if (signed_area(ring) < 0) return {ring.rbegin(), ring.rend()};
  return ring;
}

}  // namespace

double signed_area(const std::vector<Vec2>& ring) {
  double twice = 0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) twice += cross(ring[i], ring[(i + 1) % n]);
  return 0.5 * twice;
}

std::vector<Vec2> convex_intersection(const std::vector<Vec2>& subject,
                                      const std::vector<Vec2>& clip) {
  if (subject.size() < 3 || clip.size() < 3) return {};
  std::vector<Vec2> out = counter_clockwise(subject);
  const std::vector<Vec2> c = counter_clockwise(clip);
  for (std::size_t i = 0; i < c.size() && !out.empty(); ++i) {
    const Vec2 a = c[i], b = c[(i + 1) % c.size()];
    const Vec2 d = b - a;
    // Inside = on the left of a -> b (the clip polygon is counter-clockwise).
    auto side = [&](const Vec2& p) { return cross(d, p - a); };
    std::vector<Vec2> in;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Vec2 p = out[k], q = out[(k + 1) % out.size()];
      const double sp = side(p);
      const double sq = side(q);
      if (sp >= 0) in.push_back(p);
      if ((sp >= 0) != (sq >= 0)) in.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    out = std::move(in);
  }
  return out.size() >= 3 ? out : std::vector<Vec2>{};
}

double convex_overlap_area(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return std::max(0.0, signed_area(convex_intersection(a, b)));
}

}  // namespace offtrack::geom

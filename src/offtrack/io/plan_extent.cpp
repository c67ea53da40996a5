// The extent check of a plan. See plan_extent.hpp.
#include "offtrack/io/plan_extent.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "offtrack/io/limits.hpp"

namespace offtrack::io::detail {

namespace {

/// The upper median of `v` (reorders it): linear time, the copy is the only memory.
double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// The mid-point of the bulge arc from a to b: the chord's mid-point moved by the sagitta
/// s = b * |ab| / 2 to the right of a -> b for b > 0 (DXF reference: bulge = tan(sweep / 4), a
/// positive bulge turns counter-clockwise, so its arc bows to the right of the chord).
geom::Vec2 arc_middle(const geom::Vec2& a, const geom::Vec2& b, double bulge) {
  const geom::Vec2 d = b - a;
  return 0.5 * (a + b) + 0.5 * bulge * geom::Vec2(d.y(), -d.x());
}

}  // namespace

void check_plan_extent(const Plan& plan, const Location& where) {
  std::vector<double> xs, ys;
  for (const PlanShape& s : plan.shapes)
    for (const geom::Vec2& p : s.points) {
      xs.push_back(p.x());
      ys.push_back(p.y());
    }
  if (xs.empty()) return;  // localise() reports the empty plan
  for (const PlanShape& s : plan.shapes)
    for (std::size_t i = 0; i < s.points.size(); ++i)
      if (!std::isfinite(s.points[i].x()) || !std::isfinite(s.points[i].y()) ||
          !std::isfinite(s.bulges[i]))
        throw InputError(where, "",
                         fmt::format("plan '{}': entity {} ({}) on layer '{}' has a non-finite "
                                     "{} at its vertex {}",
                                     plan.file, s.handle, s.entity, s.layer,
                                     std::isfinite(s.bulges[i]) ? "coordinate" : "bulge", i + 1),
                         "fix the drawing: every coordinate and bulge must be a finite number");
  const geom::Vec2 m(median(xs), median(ys));
  const double k = plan.metres_per_unit, cap = limits::max_coordinate;
  const auto outside = [&](const geom::Vec2& p) {
    const double dx = std::abs(p.x() - m.x()) * k, dy = std::abs(p.y() - m.y()) * k;
    return !(dx <= cap && dy <= cap);  // also an overflow to inf in the arc's mid-point
  };
  for (const PlanShape& s : plan.shapes) {
    const std::size_t n = s.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const geom::Vec2& p = s.points[i];
      const bool piece = s.bulges[i] != 0 && (i + 1 < n || s.closed);
      const geom::Vec2 far = piece ? arc_middle(p, s.points[(i + 1) % n], s.bulges[i]) : p;
      if (!outside(p) && !outside(far)) continue;
      const geom::Vec2& q = outside(p) ? p : far;
      throw InputError(
          where, "",
          fmt::format(
              "plan '{}': entity {} ({}) on layer '{}' reaches ({:g}, {:g}) {}, farther "
              "than {} in x or y from the middle of the plan's other vertices ({:g}, {:g})",
              plan.file, s.handle, s.entity, s.layer, q.x(), q.y(),
              q == p ? fmt::format("at its vertex {}", i + 1)
                     : fmt::format("with the bulge {:g} after its vertex {}", s.bulges[i], i + 1),
              limits::format_metres(cap), m.x(), m.y()),
          "a plan covers at most 100 000 km around its drawing: delete the stray entity, or check "
          "the plan's units");
    }
  }
}

}  // namespace offtrack::io::detail

// Radii of a turning template about a turn centre. See turn_radii.hpp.
#include "offtrack/geom/swept/turn_radii.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offtrack::geom {

double steady_radius(const Unit& first, double ctr, double x, double y) {
  const double L = first.wheelbase;
  if (!(ctr > L)) return 0.0;
  const double r = std::sqrt(ctr * ctr - L * L);
  return std::hypot(r + y, x);
}

double inner_rear_wheel_radius(const Trajectory& trajectory, const SweptPath& swept,
                               const Vec2& centre, int turn_side) {
  const Vehicle& v = trajectory.vehicle();
  const std::size_t n = v.size();
  std::vector<Vec2> previous(n);
  double best = std::numeric_limits<double>::infinity();
  VehicleState st;
  for (std::size_t k = 0; k < swept.samples.size(); ++k) {
    trajectory.at(swept.samples[k], st);
    for (std::size_t j = 0; j < n; ++j) {
      const Vec2 w = st.rear[j] + (turn_side * 0.5 * v.units[j].track) * left_normal(st.theta[j]);
      if (k == 0) {
        best = std::min(best, (w - centre).norm());
      } else {  // the chord from the previous sample
        const Vec2 ab = w - previous[j];
        const double len2 = ab.squaredNorm();
        const double t =
            len2 > 0 ? std::clamp((centre - previous[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (previous[j] + t * ab - centre).norm());
      }
      previous[j] = w;
    }
  }
  return std::isfinite(best) ? best : 0.0;
}

}  // namespace offtrack::geom

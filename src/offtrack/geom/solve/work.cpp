// Work estimates and caps. See work.hpp.
#include "offtrack/geom/solve/work.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "offtrack/geom/solve/adaptive.hpp"
#include "offtrack/geom/swept/clearance.hpp"

namespace offtrack::geom {
namespace {

double shortest_wheelbase(const Vehicle& v) {
  double l = v.units.front().wheelbase;
  for (const Unit& u : v.units) l = std::min(l, u.wheelbase);
  return l;
}

// Largest distance of a body point from the lead point's unit's rear axle, metres: bounds the
// lever arm of every body point (the overall length laid out straight plus the widths).
double reach(const Vehicle& v) {
  double r = 0;
  for (const Unit& u : v.units)
    r += u.wheelbase + std::abs(u.hitch) + std::abs(u.front_overhang) + u.length + u.width;
  return r;
}

double largest_curvature(const Segment& seg) {
  return std::max(std::abs(seg.kappa_from), std::abs(seg.kappa_to));
}

}  // namespace

double estimate_integration_work(const Vehicle& vehicle, const Path& path, double tolerance) {
  // Dormand–Prince 5(4): the local error of a step h is ~ h^5 |theta^(5)|, and the headings vary
  // on the length scale l = min(shortest wheelbase, radius), so h ~ c l tol_h^(1/5) at the start
  // of a segment. Driving forwards, the transient after a change of curvature decays like
  // exp(-s / l) (the tractrix contracts), theta^(5) with it, and the step grows like
  // exp(s / (5 l)): a segment costs at most ~5 l / (c l tol_h^(1/5)) steps however long it is.
  // Reversing does not contract: the whole length counts, and the target is tightened by
  // exp(-min(length / L, 20)) (adaptive.cpp). c is calibrated on the test cases of
  // tests/geom/work_test.cpp, which keep the estimate above the count and within a factor 3.
  const double tol_h = detail::heading_tolerance_for(vehicle, tolerance);
  const double lmin = shortest_wheelbase(vehicle);
  constexpr double c = 6.0;
  double steps = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& seg = path.segment(i);
    const double k = largest_curvature(seg);
    const double scale = 1.0 / (1.0 / lmin + k);
    double t = tol_h, distance = std::min(seg.length, 5 * scale);
    if (seg.direction < 0) {
      t *= std::exp(-std::min(seg.length / lmin, 20.0));
      distance = seg.length;
    }
    steps += 1 + distance / (c * scale * std::pow(t, 0.2));
  }
  return steps * static_cast<double>(vehicle.size());
}

double estimate_event_work(const Vehicle& vehicle, const Path& path) {
  // events.cpp: one state per grid step of min(0.1 m, L / 50) over the whole path.
  const double h = std::min(0.1, shortest_wheelbase(vehicle) / 50);
  return (std::ceil(path.length() / h) + 1) * static_cast<double>(vehicle.size());
}

double estimate_sweep_work(const Vehicle& vehicle, const Path& path, double tolerance) {
  // swept.cpp: steps h <= 1 m, h^2/8 * 2 a <= tolerance and h * omega <= 0.05 rad, where a is
  // the largest |d^2P/ds^2| of a body corner (~ kappa (1 + kappa D) on an arc, D the reach) and
  // omega the heading rate (~ kappa). Transients after a change of curvature add little.
  const double d = reach(vehicle);
  double samples = 1;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& seg = path.segment(i);
    const double k = largest_curvature(seg);
    const double a = k * (1 + k * d);
    const double per_metre = std::max({1.0, std::sqrt(2 * a / (8 * tolerance)), k / 0.05});
    samples += 1 + seg.length * per_metre;
  }
  return samples * static_cast<double>(vehicle.size());
}

double estimate_obstacle_work(const std::vector<Obstacle>& obstacles, double tol) {
  // As flatten() (clearance.cpp) counts: an arc of sweep 4 atan(b) on radius r = c / (2
  // sin(sweep/2)) takes ceil(|sweep| / (2 acos(1 - tol / r))) chords; a straight piece one.
  double vertices = 0;
  for (const Obstacle& o : obstacles) {
    const std::size_t n = o.points.size();
    if (n == 0) continue;
    vertices += 1;
    const std::size_t count = o.closed ? n : n - 1;
    for (std::size_t i = 0; i < count; ++i) {
      const double bulge = o.bulges.empty() ? 0.0 : o.bulges[i];
      double pieces = 1;
      if (bulge != 0) {
        const double c = (o.points[(i + 1) % n] - o.points[i]).norm();
        const double sweep = 4 * std::atan(std::abs(bulge));
        const double r = c / (2 * std::sin(sweep / 2));
        const double step = r > tol ? 2 * std::acos(1 - tol / r) : 1.5707963267948966;
        pieces = std::max(1.0, std::ceil(sweep / step));
        if (!std::isfinite(pieces)) pieces = 1e300;  // a zero step: refused by the cap
      }
      vertices += pieces;
    }
  }
  return vertices;
}

void check_work(double estimate, double cap, const std::string& what, const std::string& hint) {
  if (estimate <= cap) return;
  throw WorkLimitError(fmt::format("the job needs about {:.3g} {}, over the cap of {:.3g} ({})",
                                   estimate, what, cap, hint));
}

}  // namespace offtrack::geom

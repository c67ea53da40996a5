// The EU 12.50 m / 5.30 m annulus in steady state. See eu_annulus.hpp.
#include "offtrack/geom/theory/eu_annulus.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/theory/steady.hpp"

namespace offtrack::geom {
namespace {

struct Extremes {
  double outer = 0, inner = std::numeric_limits<double>::infinity();
  std::size_t outer_unit = 0, inner_unit = 0;
};

/// Distance from o to the rectangle [x0, x1] x [y0, y1] (0 inside).
double to_rect(const Vec2& o, double x0, double x1, double y0, double y1) {
  const double dx = std::max({x0 - o.x(), 0.0, o.x() - x1});
  const double dy = std::max({y0 - o.y(), 0.0, o.y() - y1});
  return std::hypot(dx, dy);
}

/// The outermost and innermost radii at the steady state `st` (eu_annulus.hpp).
Extremes extremes(const Vehicle& v, const SteadyState& st) {
  Extremes e;
  for (std::size_t j = 0; j < v.size(); ++j) {
    const Unit& u = v.units[j];
    const Vec2 o = st.centre[j];  // unit frame, origin at R_j
    const double hw = 0.5 * u.width, ht = 0.5 * u.track;
    auto outer = [&](double x, double y) {
      const double r = (Vec2(x, y) - o).norm();
      if (r > e.outer) e = {r, e.inner, j, e.inner_unit};
    };
    auto inner = [&](double r) {
      if (r < e.inner) e = {e.outer, r, e.outer_unit, j};
    };
    for (double x : {u.body_front_x(), u.body_rear_x()})
      for (double y : {-hw, hw}) outer(x, y);
    inner(to_rect(o, u.body_rear_x(), u.body_front_x(), -hw, hw));
    for (double a : physical_axles(u, j == 0)) {
      const double x = u.wheelbase - a;
      outer(x, -ht);
      outer(x, ht);
      inner(to_rect(o, x, x, -ht, ht));
    }
  }
  return e;
}

std::optional<SteadyState> steady_at(const Vehicle& v, double radius) {
  if (!(radius > 0)) return std::nullopt;
  SteadyState st = steady_state(v, radius);
  if (!st.feasible) return std::nullopt;
  return st;
}

/// The lead radius of unit 1 at full lock (eu_annulus.hpp), or 0 without a lock.
double radius_at_lock(const Unit& first) {
  if (!first.max_steer) return 0.0;
  const double psi = *first.max_steer;
  if (first.steer.mode != SteerMode::rear) return first.wheelbase / std::sin(psi);
  double phi = -first.steer.gain * psi;
  if (first.steer.lock) phi = std::clamp(phi, -*first.steer.lock, *first.steer.lock);
  return first.wheelbase * std::cos(phi) / std::sin(psi - phi);
}

}  // namespace

AnnulusResult eu_annulus(const Vehicle& vehicle, const AnnulusTest& test) {
  validate(vehicle);
  if (!(std::isfinite(test.outer_limit) && test.inner_limit > 0 &&
        test.inner_limit < test.outer_limit))
    throw std::invalid_argument("annulus: need 0 < inner radius < outer radius, finite");
  AnnulusResult out;
  // Bisection for the largest R whose outermost point stays within the outer circle: an R at
  // which some unit has no steady state is too small (go up); f(R) > limit: too large.
  double lo = 0.0, hi = 4 * test.outer_limit;
  for (int k = 0; k < 200 && hi - lo > 1e-12; ++k) {
    const double mid = 0.5 * (lo + hi);
    const std::optional<SteadyState> st = steady_at(vehicle, mid);
    if (!st || extremes(vehicle, *st).outer <= test.outer_limit)
      lo = mid;
    else
      hi = mid;
  }
  double R = lo;
  const double locked = radius_at_lock(vehicle.units.front());
  std::string why;
  if (locked > R) {
    why = fmt::format(
        "the steering lock holds the front-axle centre on a radius of at least {:.3f} m, wider "
        "than the {:.3f} m at which the vehicle touches the outer circle",
        locked, R);
    R = locked;
  }
  std::optional<SteadyState> st = steady_at(vehicle, R);
  if (!(R > 1e-9)) {
    out.reason = fmt::format("no steady circle keeps the vehicle's outermost point within {:.2f} m",
                             test.outer_limit);
    return out;
  }
  if (!st) {
    out.lead_radius = R;
    out.reason = fmt::format(
        "the vehicle has no steady circle whose outermost point stays within {:.2f} m: {}",
        test.outer_limit, steady_state(vehicle, R).reason);
    return out;
  }
  const Extremes e = extremes(vehicle, *st);
  out.lead_radius = R;
  out.outer_radius = e.outer;
  out.inner_radius = e.inner;
  out.outer_unit = e.outer_unit;
  out.inner_unit = e.inner_unit;
  out.steer = vehicle.units.front().steer.steered()
                  ? std::atan2(-st->centre[0].x() + vehicle.units[0].wheelbase, st->centre[0].y())
                  : std::asin(vehicle.units.front().wheelbase / R);
  if (!why.empty() && e.outer > test.outer_limit) {
    out.reason = fmt::format("outer circle exceeded ({:.3f} m > {:.2f} m): {}", e.outer,
                             test.outer_limit, why);
  } else if (e.inner < test.inner_limit) {
    out.reason = fmt::format(
        "unit {} ({}) reaches {:.3f} m from the centre, inside the {:.2f} m inner circle",
        e.inner_unit + 1, vehicle.units[e.inner_unit].name, e.inner, test.inner_limit);
  }
  out.pass = out.reason.empty();
  return out;
}

}  // namespace offtrack::geom

// Steady-state radii by repeated Pythagoras: Sayers 1986 eqs. (1)-(3). See steady.hpp.
#include "offtrack/geom/theory/steady.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {
namespace {

/// A unit's steady state in its own frame (origin at F_j, x forward, y left, a left turn): the
/// centre O and the rolling angle of its rear axle.
struct UnitSteady {
  Vec2 centre;
  double phi = 0.0;
};

/// The rear axle's rolling angle for a velocity angle psi of the front point (steady.hpp: S1).
double commanded_phi(const AxleSteer& st, double psi, double beta) {
  const double angle = st.mode == SteerMode::rear ? psi : psi - beta;
  double phi = -st.gain * angle;
  if (st.lock) phi = std::clamp(phi, -*st.lock, *st.lock);
  return phi;
}

/// Solves (S1) of steady.hpp for one unit whose front point runs on radius rf; beta: the angle
/// of the front point's velocity from the unit ahead's axis (command steering). Empty if none.
std::optional<UnitSteady> unit_steady(const Unit& u, double rf, double beta) {
  const double L = u.wheelbase;
  const AxleSteer& st = u.steer;
  auto centre_at = [rf](double psi) { return Vec2(-rf * std::sin(psi), rf * std::cos(psi)); };
  if (!st.steered() || st.mode == SteerMode::self) {
    if (rf < L) return std::nullopt;
    const double q = std::sqrt(rf * rf - L * L);
    UnitSteady out{Vec2(-L, q), 0.0};
    if (st.mode == SteerMode::self) {
      const double d = st.at;
      const double free_angle = std::atan2(L - d, q);
      if (std::abs(free_angle) <= *st.lock) {
        out.phi = free_angle;
        return out;
      }
      const double phi = free_angle > 0 ? *st.lock : -*st.lock;
      const double s1 = L + d, s2 = L * L + d * d, t = d * std::tan(phi);
      const double arg = s2 / (rf * std::hypot(s1, t));
      if (arg > 1) return std::nullopt;
      out = {centre_at(std::atan2(t, s1) + std::asin(arg)), phi};
    }
    return out;
  }
  auto g = [&](double psi) {
    const double phi = commanded_phi(st, psi, beta);
    return rf * std::sin(psi - phi) - L * std::cos(phi);
  };
  // First sign change of g from psi = -pi/2 upwards (the forward branch), then bisection until
  // the bracket cannot shrink.
  constexpr int kScan = 4096;
  double lo = -pi / 2, glo = g(lo);
  for (int i = 1; i <= kScan; ++i) {
    double hi = -pi / 2 + pi * i / kScan;
    const double ghi = g(hi);
    if (glo <= 0 && ghi > 0) {
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (g(mid) <= 0 ? lo : hi) = mid;
      }
      const double psi = 0.5 * (lo + hi);
      return UnitSteady{centre_at(psi), commanded_phi(st, psi, beta)};
    }
    lo = hi;
    glo = ghi;
  }
  return std::nullopt;
}

SteadyState steered_steady_state(const Vehicle& vehicle, double radius) {
  SteadyState out;
  out.radius = radius;
  double rf = radius, beta = 0.0;
  for (std::size_t j = 0; j < vehicle.units.size(); ++j) {
    const Unit& u = vehicle.units[j];
    const std::optional<UnitSteady> us = unit_steady(u, rf, beta);
    if (!us) {
      out.feasible = false;
      out.failing_unit = j;
      out.reason = fmt::format(
          "unit {} ({}) has no steady state: its front point runs on a radius of {:.4g} m, and "
          "with its {} rear axle no centre satisfies the rolling constraint, so it is eventually "
          "pushed backwards",
          j + 1, u.name, rf, u.steer.steered() ? "steered" : "fixed");
      return out;
    }
    const Vec2 o = us->centre;
    out.axle_radii.push_back((o - Vec2(-u.wheelbase, 0.0)).norm());
    out.centre.push_back(o + Vec2(u.wheelbase, 0.0));
    out.axle_steer.push_back(us->phi);
    if (j + 1 < vehicle.units.size()) {
      const double hx = u.hitch - u.wheelbase;
      rf = (o - Vec2(hx, 0.0)).norm();
      out.hitch_radii.push_back(rf);
      beta = std::atan2(hx - o.x(), o.y());  // the hitch's velocity from this unit's axis
    }
  }
  out.offtracking = radius - out.axle_radii.back();
  return out;
}

}  // namespace

SteadyState steady_state(const Vehicle& vehicle, double radius) {
  if (!(std::isfinite(radius) && radius > 0))
    throw std::invalid_argument("steady: radius must be positive and finite");
  if (vehicle.any_steered()) return steered_steady_state(vehicle, radius);
  SteadyState out;
  out.radius = radius;
  out.axle_steer.assign(vehicle.units.size(), 0.0);
  double front2 = radius * radius;  // squared radius of the current unit's front point
  for (std::size_t j = 0; j < vehicle.units.size(); ++j) {
    const Unit& u = vehicle.units[j];
    const double r2 = front2 - u.wheelbase * u.wheelbase;  // eq. (1) / (3)
    if (r2 < 0) {
      out.feasible = false;
      out.failing_unit = j;
      out.reason = fmt::format(
          "unit {} ({}) has no steady state: its front point runs on a radius of {:.4g} m, shorter "
          "than its wheelbase {:.4g} m, so it is eventually pushed backwards",
          j + 1, u.name, std::sqrt(front2), u.wheelbase);
      return out;
    }
    out.axle_radii.push_back(std::sqrt(r2));
    out.centre.emplace_back(0.0, out.axle_radii.back());
    if (j + 1 < vehicle.units.size()) {
      front2 = r2 + u.hitch * u.hitch;  // eq. (2)
      out.hitch_radii.push_back(std::sqrt(front2));
    }
  }
  out.offtracking = radius - out.axle_radii.back();
  return out;
}

}  // namespace offtrack::geom

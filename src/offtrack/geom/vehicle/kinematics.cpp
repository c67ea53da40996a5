// Rolling kinematics of a chain of units. See kinematics.hpp.
//
// Glossary: theta_j unit heading (R_j -> F_j); e_j, n_j its unit vector and left normal; w_j the
// rear axle's speed along e_j; L_j wheelbase; lambda_j hitch offset; sigma the driving direction.
#include "offtrack/geom/vehicle/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {
namespace {

/// Heading rate dtheta/ds and the rear axle's lateral speed n_j . v_R of a unit with a steered
/// rear axle; `relative` is the unwrapped angle of the previous axis (or the lead heading) from
/// this unit's axis. The formulas are in kinematics.hpp.
void steered_rate(const Unit& u, double relative, double along, double across, double& rate,
                  double& lateral) {
  const AxleSteer& st = u.steer;
  const double L = u.wheelbase;
  if (st.mode == SteerMode::self) {
    const double free_rate = across / L;
    const double castor_across = across - free_rate * st.at;
    const double lock = *st.lock;
    if (std::abs(castor_across) <= std::tan(lock) * std::abs(along)) {
      rate = free_rate;
      lateral = 0.0;
      return;
    }
    const double phi = (castor_across * along >= 0) ? lock : -lock;
    const double d = st.at;
    rate = (across * (L + d) - along * d * std::tan(phi)) / (L * L + d * d);
    lateral = across - L * rate;
    return;
  }
  double phi = -st.gain * wrap_pi(relative);
  if (st.lock) phi = std::clamp(phi, -*st.lock, *st.lock);
  const double t = std::tan(phi);
  rate = (across - along * t) / L;
  lateral = along * t;
}

}  // namespace

void unit_rates(const Vehicle& vehicle, const PathPoint& lead, std::span<const double> theta,
                std::span<double> dtheta, std::span<double> w) {
  // Velocity of the current front point expressed by its speed along and across the unit axis
  // ahead: v_F = a e_prev + b n_prev, starting from the lead, v_F1 = sigma (cos h, sin h).
  double prev = lead.heading;
  double a = lead.direction;  // along e(prev)
  double b = 0.0;             // along n(prev)
  const std::size_t n = vehicle.units.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Unit& u = vehicle.units[j];
    const double d = prev - theta[j];  // angle of the previous axis relative to this unit's
    const double cd = std::cos(d), sd = std::sin(d);
    // e_prev = cd e_j + sd n_j ; n_prev = -sd e_j + cd n_j.
    const double along = a * cd - b * sd;   // e_j . v_F
    const double across = a * sd + b * cd;  // n_j . v_F
    w[j] = along;
    double lateral = 0.0;  // n_j . v_R: zero for a fixed axle
    if (u.steer.steered())
      steered_rate(u, d, along, across, dtheta[j], lateral);
    else
      dtheta[j] = across / u.wheelbase;
    // v_{F_{j+1}} = w_j e_j + (n_j . v_R + lambda_j dtheta_j) n_j.
    prev = theta[j];
    a = along;
    b = u.steer.steered() ? lateral + u.hitch * dtheta[j] : u.hitch * dtheta[j];
  }
}

void unit_positions(const Vehicle& vehicle, const Vec2& lead, std::span<const double> theta,
                    std::span<Vec2> front, std::span<Vec2> rear) {
  Vec2 f = lead;
  for (std::size_t j = 0; j < vehicle.units.size(); ++j) {
    const Unit& u = vehicle.units[j];
    const Vec2 e = unit(theta[j]);
    front[j] = f;
    rear[j] = f - u.wheelbase * e;
    f = rear[j] + u.hitch * e;  // the hitch H_j = F_{j+1}
  }
}

}  // namespace offtrack::geom

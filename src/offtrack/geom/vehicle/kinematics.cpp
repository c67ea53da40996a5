// Rolling kinematics of a chain of units. See kinematics.hpp.
//
// Glossary: theta_j unit heading (R_j -> F_j); e_j, n_j its unit vector and left normal; w_j the
// rear axle's speed along e_j; L_j wheelbase; lambda_j hitch offset; sigma the driving direction.
#include "offtrack/geom/vehicle/kinematics.hpp"

#include <cmath>

namespace offtrack::geom {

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
    dtheta[j] = across / u.wheelbase;
    // v_{F_{j+1}} = w_j e_j + lambda_j dtheta_j n_j.
    prev = theta[j];
    a = along;
    b = u.hitch * dtheta[j];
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

// The vehicle Euler–Savary relation on simulated motion. See euler_savary.hpp.
//
// Glossary (Alexander–Maddocks 1988, §3): x_0 = R_j rear axle, x_1 = F_j front (steering) point;
// Omega = dphi/ds the body's angular velocity (phi = theta_j, A–M's Theta_b); theta_i angle from
// the body direction to x_i's direction of travel; omega_i its rate; r_i signed distance to the
// instant centre (Omega r_i >= 0); kappa_i curvature of x_i's path; L = |x_0 x_1|. Kinematic
// recursion (kinematics.hpp): v_F = a e_prev + b n_prev, w = e_j . v_F, Omega = n_j . v_F / L.
// A trailing prime (a_d, b_d, ...) is the derivative with respect to s.
#include "offtrack/geom/theory/euler_savary.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace offtrack::geom {

namespace {

/// Signed curvature of a path with velocity v and acceleration dv (per unit parameter).
double curvature(const Vec2& v, const Vec2& dv) {
  const double speed = v.norm();
  return speed > 0 ? cross(v, dv) / (speed * speed * speed) : undefined;
}

/// Rate of the direction angle of v.
double turn_rate(const Vec2& v, const Vec2& dv) {
  const double sq = v.squaredNorm();
  return sq > 0 ? cross(v, dv) / sq : undefined;
}

}  // namespace

UnitInstant unit_instant(const Trajectory& trajectory, double s, std::size_t j) {
  const Vehicle& vehicle = trajectory.vehicle();
  if (j >= vehicle.size()) throw std::out_of_range("unit_instant: unit index out of range");
  const VehicleState st = trajectory.at(s);

  // Forward-mode pass through the chain: (a, b) are the components of the current front point's
  // velocity along e(prev), n(prev); a_d, b_d their s-derivatives; prev_d = d prev/ds.
  double prev = st.lead.heading;
  double prev_d = st.lead.direction * st.lead.curvature;  // dh/ds = sigma kappa (path.hpp)
  double a = st.lead.direction, b = 0.0, a_d = 0.0, b_d = 0.0;
  UnitInstant k;
  for (std::size_t i = 0;; ++i) {
    const Unit& u = vehicle.units[i];
    const double th = st.theta[i];
    const double d = prev - th;
    const double cd = std::cos(d), sd = std::sin(d);
    const double along = a * cd - b * sd;
    const double across = a * sd + b * cd;
    const double Omega = across / u.wheelbase;
    // d/ds of along and across; d' = prev' - Omega.
    const double d_d = prev_d - Omega;
    const double along_d = a_d * cd - b_d * sd - across * d_d;
    const double across_d = a_d * sd + b_d * cd + along * d_d;
    const double Omega_d = across_d / u.wheelbase;
    if (i == j) {
      const Vec2 ep = unit(prev), np = left_normal(prev);
      k.v_front = a * ep + b * np;
      const Vec2 dv_front = a_d * ep + b_d * np + prev_d * (a * np - b * ep);
      const Vec2 e = unit(th), n = left_normal(th);
      k.v_rear = along * e;
      const Vec2 dv_rear = along_d * e + along * Omega * n;
      k.s = st.lead.s;
      k.unit = j;
      k.L = u.wheelbase;
      k.rear = st.rear[j];
      k.front = st.front[j];
      k.Omega = Omega;
      k.translating = Omega == 0.0;
      k.theta0 = along >= 0 ? 0.0 : pi;
      k.theta1 = k.v_front.squaredNorm() > 0
                     ? wrap_pi(std::atan2(k.v_front.y(), k.v_front.x()) - th)
                     : undefined;
      k.omega1 = turn_rate(k.v_front, dv_front) - Omega;
      k.kappa0 = curvature(k.v_rear, dv_rear);
      k.kappa1 = curvature(k.v_front, dv_front);
      if (k.translating) {
        k.centre = Vec2(undefined, undefined);
        k.r0 = std::copysign(std::numeric_limits<double>::infinity(), along);
        k.r1 = std::numeric_limits<double>::infinity();
      } else {
        // Prop. 1: the centre lies on the rear-axle line R + t n and on the normal to v_F
        // through F: (R + t n - F) . v_F = 0  =>  t = L (e . v_F) / (n . v_F).
        const double t = u.wheelbase * along / across;
        k.centre = k.rear + t * n;
        const double sgn = Omega > 0 ? 1.0 : -1.0;
        k.r0 = sgn * (k.rear - k.centre).norm();
        k.r1 = sgn * (k.front - k.centre).norm();
      }
      return k;
    }
    // v_{F_{i+1}} = w e_i + lambda_i Omega_i n_i, expressed on e_i, n_i; prev becomes theta_i.
    prev = th;
    prev_d = Omega;
    a = along;
    b = u.hitch * Omega;
    a_d = along_d;
    b_d = u.hitch * Omega_d;
  }
}

EulerSavaryResiduals euler_savary_residuals(const UnitInstant& k) {
  EulerSavaryResiduals r;
  if (k.translating) {
    r.es0 = r.es1 = r.cr0 = r.cr1 = undefined;
    return r;
  }
  r.es0 = k.kappa0 * k.r0 - 1.0;                         // (3.7) = (3.1) with omega_0 = 0
  r.es1 = k.kappa1 * k.r1 - (1.0 + k.omega1 / k.Omega);  // (3.1)
  const double sn = std::sin(k.theta1 - k.theta0);
  r.cr0 = k.r0 - k.L * std::cos(k.theta1) / sn;  // (3.8), i = 0
  r.cr1 = k.r1 - k.L * std::cos(k.theta0) / sn;  // (3.8), i = 1
  return r;
}

}  // namespace offtrack::geom

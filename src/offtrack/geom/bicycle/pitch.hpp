// Rear-body pitch of the toroidal-wheel bicycle from the two holonomic contact constraints
// (Wang 2016, eqs. 2 and 3, section 3).
//
// Eq. (2)  H_r = w s1 - d (s1 cos(lambda) - c1 c7 sin(lambda)) + (R_r - R_f) c1 c7
//                - R_r sqrt(c1^2 c7^2 + s1^2) + x6 - r_r = 0
// Eq. (3)  H_f = d a2 - R_f sqrt(a1^2 + a2^2) + x6 - r_f = 0,
//          a1 = -s1 sin(lambda) - c1 c7 cos(lambda),
//          a2 = -cos(lambda) s1 c8 + c1 s7 s8 + sin(lambda) c1 c7 c8
// (s1 = sin x1, c7 = cos x7, ...). Both are checked, as printed, against the lowest point of the
// tori of bicycle_chain.hpp (closed form there, and direct numerical minimisation in the tests).
// H_r - H_f = 0 eliminates x6 and leaves F(x1; x7, x8) = 0 for the pitch x1.
//
// Solver: Newton's method (boost::math::tools::newton_raphson_iterate, derivative by a Taylor
// jet) inside the bracket [-pitch_limit, pitch_limit], where F changes sign for every admissible
// (roll, steer) (F(-pi/2) < 0 < F(pi/2) when w exceeds the wheel sizes; checked first, else
// NoContactSolution). Boost keeps the iterate in the shrinking bracket (bisection when a step
// leaves it). Iteration stops when the Newton correction |F / F'| is below 1e-15 rad; one more
// Newton correction is applied and the result accepted only if |F / F'| <= 1e-14 rad there, so
//
//   accuracy bound: |x1 - x1_exact| <= 1e-14 rad (F' is ~w, F is simple), tested against a
//   50-digit bisection root of the same equations, the knife-edge closed-form quartic
//   (bicycle_quartic.hpp, to 1e-12) and the upright closed form below.
//
// Physical range: |roll| < 90 degrees (at 90 degrees the rear wheel lies flat and the contact is
// not a point), |steer| <= 180 degrees; outside it, or without a sign change, NoContactSolution.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "offtrack/geom/bicycle/chain.hpp"
#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::geom::bicycle {

/// No configuration with both tyres on the road (or input outside the physical range).
class NoContactSolution : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Eq. (2) as printed: the height of the rear contact point, m.
template <class S>
S rear_height_eq2(const BicycleParams& p, const S& x1, const S& x7, const S& x6) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S s1 = sin(x1), c1 = cos(x1), c7 = cos(x7);
  const double sl = std::sin(p.lambda), cl = std::cos(p.lambda), d = p.d();
  return p.w * s1 - d * (s1 * cl - c1 * c7 * sl) + (p.R_r - p.R_f) * c1 * c7 -
         p.R_r * sqrt(c1 * c1 * c7 * c7 + s1 * s1) + x6 - p.r_r;
}

/// Eq. (3) as printed: the height of the front contact point, m.
template <class S>
S front_height_eq3(const BicycleParams& p, const S& x1, const S& x7, const S& x8, const S& x6) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S s1 = sin(x1), c1 = cos(x1), s7 = sin(x7), c7 = cos(x7), s8 = sin(x8), c8 = cos(x8);
  const double sl = std::sin(p.lambda), cl = std::cos(p.lambda);
  const S a1 = -s1 * sl - c1 * c7 * cl;
  const S a2 = -cl * s1 * c8 + c1 * s7 * s8 + sl * c1 * c7 * c8;
  return p.d() * a2 - p.R_f * sqrt(a1 * a1 + a2 * a2) + x6 - p.r_f;
}

/// F = H_r - H_f (x6 cancels), m. Its root in x1 is the pitch.
template <class S>
S pitch_residual(const BicycleParams& p, const S& x1, const S& x7, const S& x8) {
  return rear_height_eq2(p, x1, x7, S(0)) - front_height_eq3(p, x1, x7, x8, S(0));
}

/// Half-width of the pitch bracket, rad (just inside pi/2, where cos x1 > 0).
inline constexpr double pitch_limit = 1.5707963267;

struct PitchSolution {
  double pitch = 0;       ///< x1, rad
  double height = 0;      ///< x6: height of O_b above the road, m (from eq. 2)
  double rear_spin = 0;   ///< x9 at the rear contact (x9_rc), rad
  double rear_phi = 0;    ///< crown angle of the rear contact (phi_rc), rad
  double front_spin = 0;  ///< x3 at the front contact (x3_fc), rad
  double front_phi = 0;   ///< crown angle of the front contact (phi_fc), rad
  int iterations = 0;     ///< Newton steps taken
};

/// The pitch x1 (and x6, the contact angles) at roll x7 and steer x8 (rad). `guess` (rad, e.g.
/// the neighbour's pitch on a grid) starts Newton; default: the upright closed form. Throws
/// std::invalid_argument for bad parameters, NoContactSolution outside the physical range.
PitchSolution solve_pitch(const BicycleParams& p, double roll, double steer,
                          std::optional<double> guess = std::nullopt);

/// The pitch at roll = steer = 0 in closed form: both contacts lie straight below the wheel
/// centres, so w sin(x1) + (R_r - R_f) cos(x1) = R_r + r_r - R_f - r_f, i.e.
/// x1 = asin(K / rho) - atan2(R_r - R_f, w), rho = hypot(w, R_r - R_f), K = R_r + r_r - R_f - r_f.
double upright_pitch(const BicycleParams& p);

/// A full configuration satisfying both holonomic constraints: x7 = roll, x8 = steer, x1 and x6
/// from solve_pitch, the others as given (yaw, position of O_b in the plane, wheel angles).
Coords<double> configuration(const BicycleParams& p, double roll, double steer, double yaw = 0,
                             double x = 0, double y = 0, double front_spin = 0,
                             double rear_spin = 0);

}  // namespace offtrack::geom::bicycle

// Closed-form tractrix of a line or circle (Möbius / Riccati form). See exact_tractrix.hpp.
//
// Glossary (Alexander–Maddocks 1988 §5): L wheelbase, kappa path curvature, u the angle theta of
// A–M between the unit axis and the front point's direction of motion, tau arc length s.
#include "offtrack/geom/solve/exact_tractrix.hpp"

#include <cmath>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {
namespace {

// C = cosh(sqrt(x)), S = sinh(sqrt(x))/sqrt(x) continued to x < 0 (cos, sin) — entire functions of
// x = omega^2 tau^2, by series near 0.
void cosh_sinhc(double x, double& C, double& S) {
  if (std::abs(x) < 1e-3) {
    // Taylor: C = sum x^k/(2k)!, S = sum x^k/(2k+1)!; 6 terms give < 1e-20.
    C = 1 + x / 2 * (1 + x / 12 * (1 + x / 30 * (1 + x / 56 * (1 + x / 90))));
    S = 1 + x / 6 * (1 + x / 20 * (1 + x / 42 * (1 + x / 72 * (1 + x / 110))));
  } else if (x > 0) {
    const double r = std::sqrt(x);
    C = std::cosh(r);
    S = std::sinh(r) / r;
  } else {
    const double r = std::sqrt(-x);
    C = std::cos(r);
    S = std::sin(r) / r;
  }
}

}  // namespace

double tractrix_steer(double u0, double kappa, double L, double tau) {
  if (tau == 0.0) return u0;
  const double w2 = (1.0 - (L * kappa) * (L * kappa)) / (4 * L * L);  // omega^2
  // Case III: reduce tau by whole half-periods pi/|omega|, over each of which exp(tau M) = -I and
  // u advances by exactly 2 pi in the direction of kappa (du/dtau has the sign of kappa there).
  double turns = 0.0;
  if (w2 < 0) {
    const double half = pi / std::sqrt(-w2);
    const double n = std::trunc(tau / half);
    tau -= n * half;
    turns = n * (kappa > 0 ? 2 * pi : -2 * pi);
  }
  const double x = w2 * tau * tau;
  double C, S;
  if (x > 1600) {
    // Case I far along: cosh and sinh are equal to rounding; divide both by cosh to avoid overflow.
    C = 1.0;
    S = (tau > 0 ? 1.0 : -1.0) / std::sqrt(w2) / tau;  // sinh/omega/cosh = tanh/omega -> sign/omega
  } else {
    cosh_sinhc(x, C, S);
  }
  S *= tau;  // now S = sinh(omega tau)/omega
  const double p0 = std::sin(0.5 * u0), r0 = std::cos(0.5 * u0);
  const double a = -0.5 / L, b = 0.5 * kappa;  // M = [[a, b], [-b, -a]]
  const double p = C * p0 + S * (a * p0 + b * r0);
  const double r = C * r0 + S * (-b * p0 - a * r0);
  // Angle turned by (r, p) from (r0, p0), in (-pi, pi]; u changes by twice that.
  double d = std::atan2(r0 * p - p0 * r, r0 * r + p0 * p);
  if (w2 < 0) {
    // Within a half-period the rotation lies in [0, pi) in the direction of kappa * tau; only a
    // rotation close to pi can come out of atan2 with the wrong sign.
    const bool positive = (kappa > 0) == (tau > 0);
    if (positive && d < -0.5 * pi) d += 2 * pi;
    if (!positive && d > 0.5 * pi) d -= 2 * pi;
  }
  return u0 + turns + 2.0 * d;
}

}  // namespace offtrack::geom

// Fresnel integrals and the clothoid integral J(b, c, u). See fresnel.hpp.
#include "offtrack/geom/core/fresnel.hpp"

#include <cmath>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {
namespace {

using cplx = std::complex<double>;

// F(x) = sum_k (i pi/2)^k x^(2k+1) / (k! (2k+1)); for |x| < 1.5 the largest term is < 8, so the
// sum loses at most one digit.
cplx fresnel_series(double x) {
  const double x2 = x * x;
  const cplx q(0.0, 0.5 * pi * x2);  // i pi x^2 / 2
  cplx term(x, 0.0);                 // (i pi x^2/2)^k x / k!
  cplx sum = term;
  for (int k = 1; k < 60; ++k) {
    term *= q / static_cast<double>(k);
    const cplx add = term / static_cast<double>(2 * k + 1);
    sum += add;
    if (std::abs(add) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// erfc(z) for Re z > 0, |z| >= 1.8, by the continued fraction
//   erfc(z) = exp(-z^2)/sqrt(pi) * 1/(z + (1/2)/(z + 1/(z + (3/2)/(z + 2/(z + ...)))))
// evaluated with the modified Lentz method.
cplx erfc_cf(cplx z) {
  const double tiny = 1e-300;
  cplx f = z;  // b_0 = z
  cplx C = f, D = 0.0;
  for (int n = 1; n < 5000; ++n) {
    const double an = 0.5 * n;
    D = z + an * D;
    if (std::abs(D) < tiny) D = tiny;
    C = z + an / C;
    if (std::abs(C) < tiny) C = tiny;
    D = 1.0 / D;
    const cplx delta = C * D;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-z * z) / (std::sqrt(pi) * f);
}

// Taylor series of integral_0^u exp(i (b t + c t^2/2)) dt for small |b u| and |c| u^2: the
// integrand f = exp(g), g = i (b t + c t^2/2), has coefficients f_n = (i/n)(b f_{n-1} + c f_{n-2}).
cplx taylor_piece(double b, double c, double u) {
  cplx fm2 = 0.0, fm1 = 1.0;  // f_{n-2}, f_{n-1}; f_0 = 1
  cplx sum = u;               // f_0 u
  double upow = u;            // u^(n)
  for (int n = 1; n < 80; ++n) {
    const cplx fn = cplx(0.0, 1.0 / n) * (b * fm1 + c * fm2);
    upow *= u;
    const cplx add = fn * (upow / (n + 1));
    sum += add;
    // Stop after two consecutive negligible terms (odd terms vanish when b = 0).
    if (n > 2 && (std::abs(fn) + std::abs(fm1) / u) * upow < 1e-18 * u) break;
    fm2 = fm1;
    fm1 = fn;
  }
  return sum;
}

cplx clothoid_taylor(double b, double c, double u) {
  // Sub-intervals with |(b + c t) dt| <= 1/2 and |c| dt^2 <= 1/2.
  cplx sum = 0.0;
  double t = 0.0;
  while (t < u) {
    const double k = std::abs(b + c * t) + std::abs(c) * 1e-300;
    double dt = u - t;
    const double kend = std::abs(b + c * u);
    const double kmax = std::max(k, kend);
    if (kmax * dt > 0.5) dt = 0.5 / kmax;
    if (std::abs(c) * dt * dt > 0.5) dt = std::sqrt(0.5 / std::abs(c));
    if (t + dt > u) dt = u - t;
    const double phase = b * t + 0.5 * c * t * t;
    sum += std::polar(1.0, phase) * taylor_piece(b + c * t, c, dt);
    t += dt;
    if (u - t < 1e-15 * u) break;
  }
  return sum;
}

}  // namespace

cplx fresnel(double x) {
  if (x < 0) return -fresnel(-x);
  if (x < 1.5) return fresnel_series(x);
  const cplx z = 0.5 * std::sqrt(pi) * cplx(1.0, -1.0) * x;
  return cplx(0.5, 0.5) * (1.0 - erfc_cf(z));
}

cplx clothoid_integral(double b, double c, double u) {
  if (!(u > 0)) return 0.0;
  if (std::abs(c) * u * u < 1e-3 || b * b > 50 * std::abs(c)) return clothoid_taylor(b, c, u);
  if (c < 0) return std::conj(clothoid_integral(-b, -c, u));
  // b t + c t^2/2 = (c/2)(t + b/c)^2 - b^2/(2c); with w = (t + b/c) sqrt(c/pi) the square term is
  // (pi/2) w^2, so J = exp(-i b^2/(2c)) sqrt(pi/c) [F(w1) - F(w0)].
  const double scale = std::sqrt(c / pi);
  const double t0 = b / c;
  const cplx dF = fresnel((u + t0) * scale) - fresnel(t0 * scale);
  return std::polar(1.0 / scale, -0.5 * b * t0) * dF;
}

}  // namespace offtrack::geom

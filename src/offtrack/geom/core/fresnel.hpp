// Fresnel integrals and the integral of a unit vector whose angle is quadratic in arc length — the
// position along a clothoid.
#pragma once

#include <complex>

namespace offtrack::geom {

/// F(x) = C(x) + i S(x) = integral_0^x exp(i pi t^2 / 2) dt, for any real x (odd in x).
/// Power series for |x| < 1.5, the continued fraction of erfc beyond (F = (1+i)/2 erf(z),
/// z = sqrt(pi)/2 (1-i) x). Absolute error < 4e-15 (1 + x^2/100) — the growth is the rounding of
/// the phase pi x^2/2 (tested against Gauss–Legendre quadrature).
std::complex<double> fresnel(double x);

/// J(b, c, u) = integral_0^u exp(i (b t + c t^2 / 2)) dt  (u >= 0, any real b, c).
///
/// The unit-speed curve with heading b t + c t^2/2 (curvature b + c t) reaches J at arc length u.
/// Two evaluations, chosen by conditioning:
///  - Fresnel, after completing the square, when the clothoid part is well resolved
///    (|c| u^2 >= 1e-3 and b^2 / |c| <= 50);
///  - otherwise sub-intervals on which |local curvature * length| <= 1 and the Taylor series of the
///    integrand, exp of a quadratic, summed to rounding (no cancellation: all terms are bounded).
/// Absolute error < 1e-15 * (1 + u) for |c| u^2 <= 1e4.
std::complex<double> clothoid_integral(double b, double c, double u);

}  // namespace offtrack::geom

// Closed forms from the papers, transcribed here independently of the library, as test oracles.
// Each says which equation it is and whether the printed form was corrected (see
// the closing notes of issue 2).
#pragma once

#include <cmath>
#include <numbers>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::test {

using offtrack::geom::Vec2;

/// Figliolini 2023 eq. (1): the linear tractrix y(x), 0 < x <= a, for a drawbar of length a whose
/// front point A runs up the Y axis from the origin with B starting at (a, 0).
inline double figliolini_linear_y(double a, double x) {
  const double r = std::sqrt(a * a - x * x);
  return a * std::log((a + r) / x) - r;
}

/// Alexander–Maddocks 1988 eqs. (6.5)-(6.6): rear point after the front point has travelled s up
/// the Y axis (the same curve, parametrised by s).
inline Vec2 am_linear_tractrix(double L, double s) {
  return {L / std::cosh(s / L), s - L * std::tanh(s / L)};
}

/// Alexander–Maddocks (6.8)-(6.9): the point a perpendicular distance W outboard of the rear axle.
inline Vec2 am_corner_with_width(double L, double W, double s) {
  return {L / std::cosh(s / L) + W * std::tanh(s / L),
          s - L * std::tanh(s / L) + W / std::cosh(s / L)};
}

/// Figliolini 2023 eqs. (9)-(13): rear point B of the circular tractrix when A, on the circle of
/// radius rA about O, has swept phi (CCW) from (rA, 0). inner: B starts at (rA - a, 0); outer: B
/// starts at (rA + a, 0). Requires rA > a.
inline Vec2 figliolini_circular_B(double a, double rA, double phi, bool inner) {
  const double b = std::sqrt(rA * rA - a * a);
  const double k = b / a, s = b / (rA - a);
  const double e = std::exp(k * phi);
  const double gamma = inner ? 2 * std::atan(s * (e + 1) / (e - 1))   // eq. (13), first
                             : 2 * std::atan(s * (e - 1) / (e + 1));  // eq. (13), second
  return Vec2(rA * std::cos(phi), rA * std::sin(phi)) +
         a * Vec2(std::cos(phi - gamma), std::sin(phi - gamma));  // eqs. (9)-(11)
}

/// Alexander–Maddocks §5 Case I, |L kappa| < 1, in a corrected form (printed (5.3) does not
/// satisfy (4.8); the form below was re-derived from the Riccati equation and checked against
/// 30-digit integration):  sin((u - u+)/2) / sin((u - u-)/2) = C exp(-s cos(u+)/L),
/// u+ = asin(L kappa), u- = pi - u+. Returns the residual of that identity at (u, s) given u0.
inline double am_case1_residual(double u0, double u, double kappa, double L, double s) {
  const double up = std::asin(L * kappa), um = std::numbers::pi - up;
  auto r = [&](double v) { return std::sin(0.5 * (v - up)) / std::sin(0.5 * (v - um)); };
  return r(u) - r(u0) * std::exp(-s * std::cos(up) / L);
}

/// Case II, L kappa = 1, corrected form of (5.5): cot((u - pi/2)/2) = cot((u0 - pi/2)/2) - s/L.
/// Returns the residual, expressed as the difference of the two arctangents of the cotangents'
/// reciprocals (bounded, so it can be compared with an absolute tolerance).
inline double am_case2_residual(double u0, double u, double L, double s) {
  const double q = std::numbers::pi / 2;
  const double lhs = 1 / std::tan(0.5 * (u - q));
  const double rhs = 1 / std::tan(0.5 * (u0 - q)) - s / L;
  return std::atan(lhs) - std::atan(rhs);
}

/// Case III, L kappa > 1: eq. (5.7) with the mu function (5.8), mu(x) = (1 - Lk x)/(Lk - x),
/// holds with the sign of s reversed relative to the print:
///   mu(sin u(s)) = sin(psi0 - s sqrt((L kappa)^2 - 1) / L),
/// psi0 fixed by u0 and the initial rate. Returns the residual.
inline double am_case3_residual(double u0, double u, double kappa, double L, double s) {
  const double Lk = L * kappa;
  auto mu = [&](double x) { return (1 - Lk * x) / (Lk - x); };
  const double w = std::sqrt(Lk * Lk - 1) / L;
  // d/ds mu(sin u) at s = 0 = mu'(sin u0) cos(u0) u'(0), with u' = kappa - sin(u)/L (A–M 4.8).
  const double x0 = std::sin(u0);
  const double dmu = (Lk * Lk - 1) / ((Lk - x0) * (Lk - x0)) * -1.0;  // mu'(x)
  const double rate = dmu * std::cos(u0) * (kappa - x0 / L);
  const double psi0 = std::atan2(mu(x0), -rate / w);
  return mu(std::sin(u)) - std::sin(psi0 - s * w);
}

}  // namespace offtrack::test

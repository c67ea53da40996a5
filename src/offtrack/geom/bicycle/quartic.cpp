#include "offtrack/geom/bicycle/quartic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace offtrack::geom::bicycle {

namespace {

using Poly = std::array<double, 5>;  // coefficients by power, degree <= 4

Poly mul(const Poly& a, const Poly& b) {
  Poly r{};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; i + j < 5; ++j) r[i + j] += a[i] * b[j];
  return r;
}
Poly add(const Poly& a, const Poly& b, double k = 1) {
  Poly r{};
  for (int i = 0; i < 5; ++i) r[i] = a[i] + k * b[i];
  return r;
}

// Real roots of x^2 + b x + c = 0 (stable form).
void quadratic(double b, double c, std::vector<double>& out) {
  const double disc = b * b - 4 * c;
  if (disc < 0) return;
  const double s = std::sqrt(disc);
  const double q = -0.5 * (b + (b >= 0 ? s : -s));
  if (q == 0) {
    out.push_back(0);
    out.push_back(0);
    return;
  }
  out.push_back(q);
  out.push_back(c / q);
}

// Largest real root of m^3 + B m^2 + C m + D = 0.
double largest_cubic_root(double B, double C, double D) {
  const double P = C - B * B / 3, Q = 2 * B * B * B / 27 - B * C / 3 + D;
  const double disc = 0.25 * Q * Q + P * P * P / 27;
  double t;
  if (disc > 0) {
    const double s = std::sqrt(disc);
    t = std::cbrt(-0.5 * Q + s) + std::cbrt(-0.5 * Q - s);
  } else if (P == 0) {
    t = 0;
  } else {
    const double k = std::clamp(1.5 * Q / P * std::sqrt(-3 / P), -1.0, 1.0);
    t = 2 * std::sqrt(-P / 3) * std::cos(std::acos(k) / 3);
  }
  return t - B / 3;
}

}  // namespace

std::vector<double> quartic_real_roots(const std::array<double, 5>& a) {
  if (a[4] == 0) throw std::invalid_argument("quartic_real_roots: leading coefficient is zero");
  const double b = a[3] / a[4], c = a[2] / a[4], d = a[1] / a[4], e = a[0] / a[4];
  // T = y - b/4: y^4 + p y^2 + q y + r = 0.
  const double p = c - 3 * b * b / 8;
  const double q = d - b * c / 2 + b * b * b / 8;
  const double r = e - b * d / 4 + b * b * c / 16 - 3 * b * b * b * b / 256;
  std::vector<double> y;
  if (q == 0) {
    std::vector<double> z;
    quadratic(p, r, z);
    for (const double zi : z)
      if (zi >= 0) {
        y.push_back(std::sqrt(zi));
        y.push_back(-std::sqrt(zi));
      }
  } else {
    // (y^2 + p/2 + m)^2 = 2 m (y - q / (4 m))^2 with m > 0 a root of the resolvent cubic.
    const double m = largest_cubic_root(p, 0.25 * p * p - r, -0.125 * q * q);
    const double s = std::sqrt(2 * m);
    quadratic(-s, 0.5 * p + m + q / (2 * s), y);
    quadratic(s, 0.5 * p + m - q / (2 * s), y);
  }
  std::vector<double> roots;
  for (const double yi : y) roots.push_back(yi - b / 4);
  std::sort(roots.begin(), roots.end());
  return roots;
}

std::array<double, 5> knife_edge_quartic(const BicycleParams& p, double roll, double steer) {
  const double s7 = std::sin(roll), c7 = std::cos(roll), s8 = std::sin(steer), c8 = std::cos(steer);
  const double sl = std::sin(p.lambda), cl = std::cos(p.lambda), d = p.d();
  const double alpha = p.w - d * cl * (1 - c8);
  const double beta = d * sl * c7 * (1 - c8) + (p.R_r - p.R_f) * c7 - d * s7 * s8;
  const double g = s7 * s8 + sl * c7 * c8;
  const Poly L{beta, alpha, 0, 0, 0};
  const Poly Qr{c7 * c7, 0, 1, 0, 0};
  const Poly u{cl * c7, sl, 0, 0, 0}, v{g, -cl * c8, 0, 0, 0};
  const Poly Qf = add(mul(u, u), mul(v, v));
  const Poly P = add(add(mul(Qr, {p.R_r * p.R_r, 0, 0, 0, 0}), mul(L, L), -1), Qf, -p.R_f * p.R_f);
  return add(mul(P, P), mul(mul(L, L), Qf), -4 * p.R_f * p.R_f);
}

double knife_edge_pitch(const BicycleParams& p, double roll, double steer) {
  if (p.r_r != p.r_f)
    throw std::invalid_argument("knife_edge_pitch: needs equal crown radii r_r == r_f");
  const double s7 = std::sin(roll), c7 = std::cos(roll), s8 = std::sin(steer), c8 = std::cos(steer);
  const double sl = std::sin(p.lambda), cl = std::cos(p.lambda), d = p.d();
  const double alpha = p.w - d * cl * (1 - c8);
  const double beta = d * sl * c7 * (1 - c8) + (p.R_r - p.R_f) * c7 - d * s7 * s8;
  const double g = s7 * s8 + sl * c7 * c8;
  auto unsquared = [&](double T) {
    const double Qr = T * T + c7 * c7;
    const double u = sl * T + cl * c7, v = -cl * c8 * T + g;
    return alpha * T + beta - p.R_r * std::sqrt(Qr) + p.R_f * std::sqrt(u * u + v * v);
  };
  double best = std::numeric_limits<double>::infinity(), best_T = 0;
  for (const double T : quartic_real_roots(knife_edge_quartic(p, roll, steer))) {
    const double res = std::abs(unsquared(T));
    if (res < best) {
      best = res;
      best_T = T;
    }
  }
  if (!(best < 1e-9))
    throw std::invalid_argument("knife_edge_pitch: no root of the quartic solves the equation");
  return std::atan(best_T);
}

}  // namespace offtrack::geom::bicycle

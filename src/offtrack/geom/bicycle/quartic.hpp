// The knife-edge (and equal-crown) pitch equation of the bicycle as a quartic, solved in closed
// form: the oracle for the Newton solver of bicycle_pitch.hpp (Wang 2016, section 3: "where the
// equation contains two square root terms and can be converted into a quartic form").
//
// Derivation. With r_r = r_f the crown terms of eqs. (2) and (3) cancel in H_r - H_f (so the
// equal-crown case IS the knife-edge equation, with d = (R_f + r_f) sin(lambda) - c cos(lambda)).
// Divide by cos x1 > 0 and write T = tan x1:
//   L(T) - R_r sqrt(Q_r(T)) + R_f sqrt(Q_f(T)) = 0,
//   L   = alpha T + beta,  alpha = w - d cos(lambda) (1 - c8),
//                          beta  = d sin(lambda) c7 (1 - c8) + (R_r - R_f) c7 - d s7 s8,
//   Q_r = T^2 + c7^2,
//   Q_f = (sin(lambda) T + cos(lambda) c7)^2 + (-cos(lambda) c8 T + s7 s8 + sin(lambda) c7 c8)^2.
// Squaring twice: P = R_r^2 Q_r - L^2 - R_f^2 Q_f = 2 R_f L sqrt(Q_f), then
//   P(T)^2 - 4 R_f^2 L(T)^2 Q_f(T) = 0,  a quartic in T.
// Its real roots are found by Ferrari's method (depressed quartic, the largest root of the
// resolvent cubic by Cardano / the trigonometric form, two quadratics); the squaring adds roots
// of the other sign combinations, so the root returned is the one satisfying the unsquared
// equation (smallest residual, which must be below 1e-9 m).
//
// Accuracy: closed form, no iteration; for the well separated roots of the bicycle the pitch
// agrees with the Newton solver to 1e-12 rad (tests/geom/bicycle_quartic_test.cpp).
#pragma once

#include <array>
#include <vector>

#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::geom::bicycle {

/// Real roots of a4 T^4 + a3 T^3 + a2 T^2 + a1 T + a0 (a = {a0, a1, a2, a3, a4}, a4 != 0) by
/// Ferrari's method, ascending, repeated roots once per factor they come from.
std::vector<double> quartic_real_roots(const std::array<double, 5>& a);

/// The coefficients {a0..a4} of the knife-edge pitch quartic in T = tan x1.
std::array<double, 5> knife_edge_quartic(const BicycleParams& p, double roll, double steer);

/// The pitch x1 (rad) from the quartic; requires p.r_r == p.r_f (std::invalid_argument
/// otherwise, or if no real root satisfies the unsquared equation).
double knife_edge_pitch(const BicycleParams& p, double roll, double steer);

}  // namespace offtrack::geom::bicycle

// Linear and circular tractrices: Figliolini 2023 eqs. (1)-(13).
//
// Glossary (Figliolini 2023 symbol -> here):
//   a          drawbar length |AB|, metres                          -> a
//   A, B       front (directrix) and rear (tractrix) points          -> linear_A/B, A(), B()
//   x, y       coordinates of B on the linear tractrix (eq. 1)       -> linear_y(a, x)
//   rho_T      radius of curvature of the tractrix (eq. 2, 14)       -> linear_rho, rho()
//   x_Omega    evolute of the tractrix = catenary = fixed centrode   -> catenary_y, catenary
//   x_e, y_e   evolute of the catenary (eq. 4)                       -> catenary_evolute_y
//   F          the catenary family over a (eq. 5)                    -> catenary_family
//   r_A        radius of A's circle, metres                          -> rA
//   b          |OB| in the limit, sqrt(r_A^2 - a^2)                  -> b()
//   phi        angle swept by A from the X axis, radians             -> phi
//   gamma      angle of r_A relative to a (eq. 13)                   -> gamma()
//   k, s       b/a and b/(r_A - a) (eq. 13)                          -> k(), s()
//   x_lambda   first evolute = fixed centrode lambda (eqs. 21-22)    -> first_evolute
//   x_e        second evolute e (eqs. 23-24)                         -> second_evolute
#include "offtrack/geom/theory/tractrix_curves.hpp"

#include <cmath>

#include <stdexcept>
#include <string>
#include <utility>
#include "offtrack/geom/core/roots.hpp"
#include "offtrack/geom/theory/bresse.hpp"

namespace offtrack::geom::tractrix {

double linear_rho(double a, double x) {
  return a * std::sqrt(a * a - x * x) / x;
}

double catenary_y(double a, double x) {
  return a * std::log((x + std::sqrt(x * x - a * a)) / a);
}

double catenary_evolute_y(double a, double x_e) {
  const double r = std::sqrt(x_e * x_e - 4 * a * a);
  return -x_e / (4 * a) * r + a * std::log((x_e + r) / (2 * a));
}

double envelope_parameter() {
  // f(t) = t tanh t - 1 is convex and increasing for t > 0, f(1) < 0 < f(2); Newton from t = 1.2
  // converges monotonically after the first step, to full double precision (tol 1e-16 on a root
  // near 1.2). f'(t) = tanh t + t sech^2 t.
  return newton_root(
      [](double t) {
        const double th = std::tanh(t), sech = 1 / std::cosh(t);
        return std::pair<double, double>(t * th - 1, th + t * sech * sech);
      },
      1.2, 1.0, 2.0, 1e-16);
}

double envelope_slope() {
  return 1 / std::sinh(envelope_parameter());
}

double envelope_a(double x, double y) {
  return std::sqrt(x * x * y * y / (x * x + y * y));
}

double envelope_residual(double x, double y) {
  const double r = std::sqrt(x * x + y * y);
  return r / x - std::log((x + r) / y);
}

CircularTractrix::CircularTractrix(double a, double rA, Branch branch)
    : a_(a), rA_(rA), branch_(branch) {
  if (!(std::isfinite(a) && a > 0))
    throw std::invalid_argument(
        "circular tractrix: the drawbar length a must be positive and "
        "finite (got " +
        std::to_string(a) + ")");
  if (!(std::isfinite(rA) && rA > a))
    throw std::invalid_argument("circular tractrix: the closed forms need r_A > a (got r_A = " +
                                std::to_string(rA) + ", a = " + std::to_string(a) + ")");
  b_ = std::sqrt((rA - a) * (rA + a));
  k_ = b_ / a;
  s_ = b_ / (rA - a);
}

namespace {

// rho at a point where the curve may have a cusp: the limit there is 0 (a tractrix's cusp is an
// ordinary cusp of its involute-of-evolute kind, rho -> 0 linearly in arc length).
template <class C>
double rho_with_cusp(const C& c, double t) {
  const Vec2 v = velocity(c, t);
  if (v.x() == 0 && v.y() == 0) return 0.0;
  return radius_of_curvature(c, t);
}

}  // namespace

double CircularTractrix::rho(double phi) const {
  return rho_with_cusp(curve(), phi);
}

// The evolutes are taken through the fixed centrode I(phi) of the drawbar (bresse.hpp), which IS
// the first evolute (tested against the AD evolute of B away from the cusp) but, unlike the
// evolute formula applied to B, stays defined at the cusp where B' = 0.
namespace {
template <class FA, class FB>
Vec2 second_evolute_of(const FA& A, const FB& B, double t) {
  return center_of_curvature(fixed_centrode(A, B), t);
}
auto circular_A(const CircularTractrix& c) {
  return [c](const auto& phi) { return c.A(phi); };
}
auto linear_curve_A(double a) {
  return [a](const auto& s) { return linear_A(a, s); };
}
auto linear_curve(double a) {
  return [a](const auto& s) { return linear_B(a, s); };
}
}  // namespace

Vec2 CircularTractrix::first_evolute(double phi) const {
  return point(fixed_centrode(circular_A(*this), curve()), phi);
}

Vec2 CircularTractrix::second_evolute(double phi) const {
  return second_evolute_of(circular_A(*this), curve(), phi);
}

double linear_rho_ad(double a, double s) {
  return rho_with_cusp(linear_curve(a), s);
}

Vec2 linear_first_evolute(double a, double s) {
  return point(fixed_centrode(linear_curve_A(a), linear_curve(a)), s);
}

Vec2 linear_second_evolute(double a, double s) {
  return second_evolute_of(linear_curve_A(a), linear_curve(a), s);
}

}  // namespace offtrack::geom::tractrix

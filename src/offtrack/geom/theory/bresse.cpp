// Instantaneous kinematics of the drawbar: Figliolini 2023 sections 2 and 5, eqs. (35)-(43).
//
// Glossary (Figliolini 2023 symbol -> here):
//   I              instant centre of rotation (Chasles)            -> instant_center
//   lambda         fixed centrode (locus of I on the ground)       -> fixed_centrode()
//   l              moving centrode (rear-axle line, body frame)    -> moving_centrode()
//   Omega          centre of curvature of the tractrix (= I)       -> tractrix_center
//   rho_lambda     radius of curvature of lambda                   -> rho_lambda
//   Omega_lambda   centre of curvature of lambda (= R)             -> centrode_center
//   Delta          diameter of the inflection / return circles     -> inflection_diameter
//   W, R           inflection and cuspidal poles                   -> inflection_pole,
//   cuspidal_pole A'             inflection point of A (eqs. 35-36)              ->
//   inflection_point_A i, n_I, n_R    vector forms of the circles (eqs. 38-43)        ->
//   figliolini_circles phi, gamma     angle swept by A, angle of r_A relative to a    -> phi,
//   CircularTractrix::gamma
#include "offtrack/geom/theory/bresse.hpp"

#include <cmath>

namespace offtrack::geom {

DrawbarInvariants linear_drawbar(double a, double s) {
  const auto A = [a](const auto& t) { return tractrix::linear_A(a, t); };
  const auto B = [a](const auto& t) { return tractrix::linear_B(a, t); };
  return drawbar_invariants(A, B, s);
}

DrawbarInvariants circular_drawbar(const tractrix::CircularTractrix& c, double phi) {
  const auto A = [c](const auto& t) { return c.A(t); };
  const auto B = [c](const auto& t) { return c.B(t); };
  return drawbar_invariants(A, B, phi);
}

Vec2 figliolini_instant_center(double a, double rA, double phi, double gamma) {
  const double m = rA + a / std::cos(gamma);  // eq. (39)
  return {std::cos(phi) * m, std::sin(phi) * m};
}

double figliolini_rho_lambda(const Vec2& I, const Vec2& A_prime, double gamma) {
  return (A_prime - I).norm() / std::cos(pi - gamma);  // eq. (37)
}

FigliolinoCircles figliolini_circles(double rho_lambda, double phi, double gamma, const Vec2& i,
                                     bool halved) {
  const double r = halved ? 0.5 * rho_lambda : rho_lambda;
  const Vec2 n = r * unit(phi - gamma);  // eqs. (40), (42)
  return {i + n, i - n, std::abs(r)};    // eqs. (38), (41)
}

}  // namespace offtrack::geom

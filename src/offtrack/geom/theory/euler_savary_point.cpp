// The Euler–Savary construction for a body point (euler_savary_point.hpp).
#include "offtrack/geom/theory/euler_savary_point.hpp"

namespace offtrack::geom {

EulerSavaryPoint euler_savary_point(const DrawbarInvariants& r, const Vec2& P) {
  EulerSavaryPoint out;
  out.P = P;
  const Vec2 d = P - r.instant_center;
  const double p = d.norm();
  const Vec2 e = d / p;
  const double p_prime = (r.inflection_pole - r.instant_center).dot(e);
  out.inflection = r.instant_center + p_prime * e;
  out.rho = p * p / (p - p_prime);  // Figliolini (35): (IP)^2 = (Omega_P P)(P'P)
  out.centre = P - out.rho * e;
  return out;
}

Vec2 drawbar_point(const DrawbarInvariants& r, double x, double y) {
  const Vec2 u = (r.A - r.B).normalized();
  return r.B + x * u + y * Vec2(-u.y(), u.x());
}

}  // namespace offtrack::geom

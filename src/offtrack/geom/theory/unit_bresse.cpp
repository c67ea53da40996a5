// Bresse circles of any unit from its simulated motion. See unit_bresse.hpp.
//
// Glossary (Figliolini 2023 §4-5): I instant centre; F the unit's front point, Omega_F the centre
// of curvature of its path, F' its inflection point; Delta the diameter of the inflection and
// return circles; W, R the inflection and cuspidal poles; e the unit vector along the axle line.
#include "offtrack/geom/theory/unit_bresse.hpp"

#include <cmath>

namespace offtrack::geom {

UnitBresse unit_bresse(const UnitInstant& k) {
  UnitBresse b;
  if (k.translating || !std::isfinite(k.centre.x()) || !std::isfinite(k.kappa1)) return b;
  const Vec2 I = k.centre, F = k.front;
  const Vec2 fi = F - I;
  const double fi2 = fi.squaredNorm();
  if (!(fi2 > 0)) return b;
  Vec2 Fp = F;  // a front point moving straight lies on the inflection circle
  if (std::abs(k.kappa1) > 1e-12) {
    const Vec2 v = k.v_front.normalized();
    const Vec2 omega_f = F + Vec2(-v.y(), v.x()) / k.kappa1;  // centre of curvature of F's path
    const Vec2 d = fi / std::sqrt(fi2);
    const double t_omega = (omega_f - F).dot(d);
    if (t_omega == 0) return b;
    Fp = F + d * (fi2 / t_omega);  // Euler–Savary (35)-(36) along line IF
  }
  const Vec2 e = (k.front - k.rear).normalized();
  const Vec2 q = Fp - I;
  // Centre I + t e with |I + t e - F'| = |t|: t = |q|^2 / (2 q.e).
  const double t = q.squaredNorm() / (2 * q.dot(e));
  if (!std::isfinite(t)) return b;
  b.instant_center = I;
  b.inflection_center = I + t * e;
  b.inflection_pole = I + 2 * t * e;
  b.return_center = I - t * e;
  b.cuspidal_pole = I - 2 * t * e;
  b.diameter = 2 * std::abs(t);
  b.inflection_point_front = Fp;
  b.ok = true;
  return b;
}

UnitBresse unit_bresse(const Trajectory& trajectory, double s, std::size_t j) {
  return unit_bresse(unit_instant(trajectory, s, j));
}

}  // namespace offtrack::geom

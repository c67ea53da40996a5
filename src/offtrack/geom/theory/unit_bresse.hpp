// The inflection and return (Bresse) circles of any unit of any simulated vehicle, from its
// trajectory — the general-motion counterpart of bresse.hpp, which does the drawbar on a line or a
// circle in closed form (Figliolini 2023).
//
// For a unit with one fixed (rear) axle the instant centre I lies on the rear-axle line, which is
// therefore the moving centrode, and the pole tangent is that line's normal... precisely: the
// fixed and moving centrodes touch at I with the axle line as their common normal direction e
// (unit vector from the rear axle towards the front point). The inflection circle is tangent to
// the pole tangent at I, so its centre lies on I + t e; it passes through the inflection point F'
// of the unit's front point F, which Euler–Savary (Figliolini (35)-(36)) places on line IF with
//   |IF|^2 = (Omega_F - F) . (F' - F) measured along IF,
// Omega_F the centre of curvature of F's path (its curvature from euler_savary.hpp's UnitInstant,
// by forward-mode differentiation along the solved trajectory, no finite differences). With the
// moving centrode a line the return circle is the inflection circle mirrored in the pole tangent
// (equal diameters, Figliolini's rho_lambda = -Delta). A front point moving straight lies on the
// inflection circle itself (F' = F).
//
// Accuracy: that of the trajectory (solver tolerance) divided by the conditioning of the
// construction; the test checks it against bresse.hpp's closed forms to ~1e-9 relative.
// Degenerate cases: a translating unit (I at infinity) or a front point whose path has an
// undefined curvature gives ok = false.
#pragma once

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/theory/euler_savary.hpp"

namespace offtrack::geom {

struct UnitBresse {
  bool ok = false;              ///< false when translating (I at infinity) or degenerate
  Vec2 instant_center;          ///< I, metres
  Vec2 inflection_center;       ///< centre of the inflection circle, metres
  Vec2 inflection_pole;         ///< W: the point of the inflection circle opposite I
  Vec2 return_center;           ///< centre of the return circle (mirror of the inflection circle)
  Vec2 cuspidal_pole;           ///< R: the point of the return circle opposite I
  double diameter = 0;          ///< Delta, metres (both circles)
  Vec2 inflection_point_front;  ///< F', the inflection point of the front point F
};

/// The circles of unit j (0-based) at lead-path arc length s.
UnitBresse unit_bresse(const Trajectory& trajectory, double s, std::size_t j);
/// The same from an already computed UnitInstant.
UnitBresse unit_bresse(const UnitInstant& k);

}  // namespace offtrack::geom

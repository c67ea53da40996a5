// The Euler–Savary construction for one point of the moving plane of a drawbar (Figliolini 2023
// Fig. 2 and eqs. (35)-(36), generalised from A to any body point P): given the instantaneous
// invariants of bresse.hpp (instant centre I, inflection pole W, so the inflection circle has
// diameter vector w = W - I), a point P fixed in the body has
//   - its inflection point P' = I + (w . e) e, e = (P - I)/|P - I|: the second intersection of the
//     line IP with the inflection circle (P' = I when IP is the pole tangent, P' = P when P lies on
//     the inflection circle);
//   - its centre of curvature Omega_P on the same line, from the Euler–Savary equation in
//     Figliolini's form (35) with oriented segments along e (positive from I towards P):
//       (IP)^2 = (Omega_P P)(P'P),   so   Omega_P = P - (p^2 / (p - p')) e,
//     p = |P - I|, p' = w . e. For A on a circle this gives Omega_A = O (Figliolini: "its center of
//     curvature Omega_A coincides with the origin O"); for A on a line (linear tractrix) P' = P and
//     Omega_P is at infinity; for B on the rear-axle line (the pole tangent) Omega_B = I.
//
// Units: metres; points in the ground frame of DrawbarInvariants. rho is the signed distance
// (Omega_P P) along e, metres: > 0 when Omega_P lies on the side of P towards I.
//
// Accuracy: closed form on the invariants, so the invariants' error (bresse.hpp: ~1e-15 relative
// times (|I - A|/a)^2) amplified by the conditioning p / |p - p'| (the distance from P to the
// inflection circle along IP). Tested against the AD centre of curvature of P's own path (the
// rigid-body motion P(t) = B + x u + y J u, u = (A - B)/|A - B|) to 1e-11 relative on the linear
// and both circular tractrices (tests/geom/euler_savary_point_test.cpp).
//
// Degenerate cases (IEEE values, nothing throws): P = I gives NaN; P on the inflection circle gives
// an infinite (or NaN) centre and rho; the invariants' own degenerate cases propagate.
#pragma once

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/theory/bresse.hpp"

namespace offtrack::geom {

struct EulerSavaryPoint {
  Vec2 P;           ///< the body point, metres
  Vec2 inflection;  ///< P': on line IP and on the inflection circle, metres
  Vec2 centre;      ///< Omega_P, centre of curvature of P's path, metres
  double rho = 0;   ///< oriented segment Omega_P P along e = (P - I)/|P - I|, metres
};

/// The Euler–Savary construction for body point P at the configuration `r`.
EulerSavaryPoint euler_savary_point(const DrawbarInvariants& r, const Vec2& P);

/// The body point with drawbar coordinates (x along B -> A from B, y to its left), metres, at the
/// configuration `r` (ground frame).
Vec2 drawbar_point(const DrawbarInvariants& r, double x, double y);

}  // namespace offtrack::geom

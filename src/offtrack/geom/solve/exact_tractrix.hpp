// The closed-form tractrix of a straight line or a circle: a single unit whose front point runs
// with constant facing curvature kappa.
//
// With u = h - theta the steer angle (the front point's facing direction relative to the unit
// axis) and tau = sigma (s - s0) the signed distance travelled, the heading equation is
// Alexander–Maddocks 1988 eq. (4.8) with alpha = 0:
//     du/dtau = kappa - sin(u) / L.
// In t = tan(u/2) this is the Riccati equation dt/dtau = (kappa/2)(1 + t^2) - t/L, linearised by
// t = p/r with d(p, r)/dtau = M (p, r),  M = [[-1/(2L), kappa/2], [-kappa/2, 1/(2L)]].
// M is trace-free with M^2 = omega^2 I, omega^2 = (1 - (L kappa)^2) / (4 L^2), so
//     (p, r)(tau) = (cosh(omega tau) I + sinh(omega tau)/omega M) (sin(u0/2), cos(u0/2)).
// omega^2 > 0 is A–M's Case I (shallow turn, |L kappa| < 1, eq. 5.3; kappa = 0 gives the linear
// tractrix, eqs. 6.1-6.2), omega = 0 Case II (|L kappa| = 1, eq. 5.5), omega^2 < 0 Case III (sharp
// turn, eq. 5.7, the periodic motion). One formula covers all three without singularities: the
// pair (p, r) never vanishes, and u is recovered continuously (unwrapped) from its angle.
//
// Accuracy: u to a few ulp of max(|u|, 1) for |omega tau| < 1e6; cases near |L kappa| = 1 are
// handled by the series of cosh/sinh in omega^2 tau^2 and lose nothing.
// Degenerate cases: u0 = pi on a straight (pushing a unit dead straight) is an unstable
// equilibrium and is returned unchanged; the solver never divides by omega.
#pragma once

namespace offtrack::geom {

/// Steer angle u (radians, continuous in tau, u(0) = u0) after signed travel tau (metres) of a
/// unit with wheelbase L (> 0) pulled (tau > 0) or pushed (tau < 0) along a path of constant
/// facing curvature kappa (1/m).
double tractrix_steer(double u0, double kappa, double L, double tau);

}  // namespace offtrack::geom

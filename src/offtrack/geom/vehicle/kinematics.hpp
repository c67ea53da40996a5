// The rolling (no-slip) kinematics of a chain of units driven by its lead point.
//
// With e_j = (cos theta_j, sin theta_j), n_j = (-sin theta_j, cos theta_j) and v_F the velocity of
// unit j's front point per unit lead-path arc length s:
//   rear axle speed       w_j = e_j . v_{F_j}          (+: moving forward along its heading)
//   heading rate    dtheta_j/ds = (n_j . v_{F_j}) / L_j
//   next front point  v_{F_{j+1}} = w_j e_j + lambda_j dtheta_j/ds n_j
// with v_{F_1} = sigma (cos h, sin h) from the lead path (path.hpp). This is Sayers 1986 eq. (13)
// in rate form: the rear-axle curvature is rho_j = (dtheta_j/ds) / w_j.
//
// Steered rear axles (Unit::steer). With "along" = e_j . v_F and "across" = n_j . v_F:
//   command / rear: R_j rolls at phi (relative to e_j), so its velocity v_R = v_F - L theta' n_j
//   has no component across e(theta_j + phi): across cos phi - along sin phi = L theta' cos phi,
//     dtheta_j/ds = (across - along tan phi) / L_j,  n_j . v_R = along tan phi,
//   phi = -k wrap(theta_{j-1} - theta_j) (command, the articulation of the unit's front coupling)
//   or -r wrap(h - theta_1) (rear: the front steer angle), clamped to +-lock when given. At
//   phi = 0 the formulas are the fixed axle's, bit for bit (tan 0 = 0).
//   self: a castor at d behind F_j follows freely (the unit keeps the fixed-axle rate across / L)
//   while its rolling angle atan((across - d across / L) / along) is within +-lock; beyond, it is
//   a rigid axle at phi_L = +-lock and the unit has two axles: with equal cornering stiffness and
//   lateral force proportional to lateral slip velocity, the moment balance about F_j (which
//   carries no moment) gives the least-squares rate
//     dtheta_j/ds = (across (L + d) - along d tan phi_L) / (L^2 + d^2),
//   continuous at the switch (there both axles roll without slip); the fixed axle R_j then slips
//   sideways at n_j . v_R = across - L dtheta_j/ds. The next front point moves at
//   v_{F_{j+1}} = w_j e_j + (n_j . v_R + lambda_j dtheta_j/ds) n_j.
#pragma once

#include <span>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

/// Heading rates dtheta/ds (1/m... radians per metre of lead travel) and rear-axle speeds w (metres
/// per metre of lead travel) of every unit, given the lead state and the unit headings theta
/// (radians). All spans have vehicle.size() elements. Never throws.
void unit_rates(const Vehicle& vehicle, const PathPoint& lead, std::span<const double> theta,
                std::span<double> dtheta, std::span<double> w);

/// Positions of every unit's front point F_j and effective rear axle R_j (metres) for lead point
/// `lead` and headings theta. Exact: the chain is rigid given the headings.
void unit_positions(const Vehicle& vehicle, const Vec2& lead, std::span<const double> theta,
                    std::span<Vec2> front, std::span<Vec2> rear);

}  // namespace offtrack::geom

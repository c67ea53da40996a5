// The rolling (no-slip) kinematics of a chain of units driven by its lead point.
//
// With e_j = (cos theta_j, sin theta_j), n_j = (-sin theta_j, cos theta_j) and v_F the velocity of
// unit j's front point per unit lead-path arc length s:
//   rear axle speed       w_j = e_j . v_{F_j}          (+: moving forward along its heading)
//   heading rate    dtheta_j/ds = (n_j . v_{F_j}) / L_j
//   next front point  v_{F_{j+1}} = w_j e_j + lambda_j dtheta_j/ds n_j
// with v_{F_1} = sigma (cos h, sin h) from the lead path (path.hpp). This is Sayers 1986 eq. (13)
// in rate form: the rear-axle curvature is rho_j = (dtheta_j/ds) / w_j.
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

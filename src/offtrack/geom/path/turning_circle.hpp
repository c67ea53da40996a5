// Turning-circle specifications (SAE J695 terms, as manufacturers and fire services publish them)
// turned into the centreline turning radius CTR of a design turn (design_turn.hpp).
//
// Unit 1 in steady state on a circle of radius CTR about O, fixed rear axle (wheelbase L, track t
// outer tyre face to outer tyre face, body width w, body from x_f = L + front_overhang to x_r =
// x_f - length ahead of the rear axle): the rear axle runs on r = sqrt(CTR^2 - L^2) and every body
// point (x, y) (y to the turn's inside) on sqrt(x^2 + (r - y)^2).
//  - kerb_to_kerb D: the outer front tyre's outer face runs on D / 2 (the outer front wheel of
//    design_turn.hpp): r = sqrt((D/2)^2 - L^2) - t/2.
//  - wall_to_wall D: the body's outermost point runs on D / 2; it is an outer corner, front or
//    rear, whichever lies farther from the axle line: X = max(|x_f|, |x_r|),
//    r = sqrt((D/2)^2 - X^2) - w/2. Unit 1's body only: SAE J695 measures the single vehicle
//    (a trailer's body runs inside the tractor's circle in steady state).
//  - cramp_angle c: the largest angle of the INNER front wheel, with Ackermann steering and the
//    wheel t/2 inboard of the axle centre (the tyre-face track stands for the kingpin track, which
//    vehicle files do not carry): tan c = L / (r - t/2), r = L / tan c + t/2.
// Then CTR = sqrt(r^2 + L^2) (exact, no iteration). The bicycle lock of that circle is
// asin(L / CTR) (design_turn.hpp steer_for_ctr). All lengths metres, angles radians.
#pragma once

#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

/// CTR from a kerb-to-kerb turning circle diameter. Throws std::invalid_argument when the
/// circle is smaller than the unit allows (D/2 <= hypot(L, t/2)) or unit 1's rear axle is steered.
double ctr_for_kerb_to_kerb(const Unit& first, double diameter);

/// CTR from a wall-to-wall turning circle diameter. Throws std::invalid_argument when the circle
/// is smaller than the body allows (D/2 <= hypot(X, w/2)) or unit 1's rear axle is steered.
double ctr_for_wall_to_wall(const Unit& first, double diameter);

/// CTR from the inner front wheel's cramp angle, radians in (0, pi/2). Throws
/// std::invalid_argument outside that range or when unit 1's rear axle is steered.
double ctr_for_cramp_angle(const Unit& first, double cramp);

/// The wall-to-wall diameter of unit 1 turning on `ctr` (the inverse of ctr_for_wall_to_wall).
double wall_to_wall_for_ctr(const Unit& first, double ctr);

}  // namespace offtrack::geom

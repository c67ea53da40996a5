// A vehicle drawn as a turning template shows it: every unit's body outline, and at each physical
// axle the axle line and a tyre footprint at each end (steered wheels turned by the steer angle).
// World coordinates, metres.
#pragma once

#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/render/scene.hpp"

namespace offtrack::compose {

/// Adds `vehicle` in configuration `state` to `layer`: bodies with role "vehicle_outline", wheels
/// and axles with role "vehicle_wheels".
void add_vehicle_outline(render::Layer& layer, const geom::Vehicle& vehicle,
                         const geom::VehicleState& state);

/// The body outlines alone (one closed ring per unit, metres), for overlap tests.
std::vector<render::Ring> vehicle_bodies(const geom::Vehicle& vehicle,
                                         const geom::VehicleState& state);

/// The vehicle standing straight, facing `heading` (radians), its lead point at `lead`: every
/// unit on one axis, each front point at the hitch of the unit ahead.
geom::VehicleState straight_state(const geom::Vehicle& vehicle, const geom::Vec2& lead,
                                  double heading);

}  // namespace offtrack::compose

// The dimensioned plan view of the design vehicle that every AASHTO turning-path exhibit carries
// beside its title block: bodies, axles and wheels of the vehicle standing straight, with its
// overall length and width, each unit's wheelbase, the front and rear overhangs, hitch offsets
// (where not zero) and the track, in the sheet's units. Drawn in paper space (mm) at its own
// scale, fitted to a box of the furniture column; the sketch says it is not to the sheet's scale.
#pragma once

#include "offtrack/base/units.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/render/paper.hpp"
#include "offtrack/render/scene.hpp"
#include "offtrack/render/style.hpp"

namespace offtrack::compose {

/// Adds the sketch of `vehicle` inside `box` (paper mm): line work on `drawing` (roles
/// "vehicle_outline", "vehicle_wheels"), dimensions on `dimensions` (role "radii_dimensions"),
/// the caption on `labels` (role "legend"). Returns the height used, mm (<= box.height).
double add_vehicle_sketch(render::Layer& drawing, render::Layer& dimensions, render::Layer& labels,
                          const geom::Vehicle& vehicle, Units units, const render::PaperRect& box,
                          const render::Style& style);

}  // namespace offtrack::compose

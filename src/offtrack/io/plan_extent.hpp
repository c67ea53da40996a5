// The extent check of a plan read from DXF or GeoJSON, before its local origin is chosen
// (plan.hpp, detail::localise): every vertex and every bulge arc's mid-point must be finite and
// within limits::max_coordinate (1e8 m) of the plan's median vertex, in x and in y.
//
// Why the median: one stray entity (a block inserted at 1e20, a kerb 1e11 m long) would otherwise
// become the plan's lower-left corner, the local origin, and the drawing near the vehicle would be
// rounded to the stray's ulp (ulp(1e20 m) = 16 km): the conflict at the kerb was reported at x = 0.
// The median of the vertices is where most of the drawing is, whatever a few entities do; the
// stray is refused with its handle, layer and coordinate, so the user can delete it.
#pragma once

#include "offtrack/base/error.hpp"
#include "offtrack/io/plan.hpp"

namespace offtrack::io::detail {

/// Throws InputError (at `where`, naming the entity) for the first shape that leaves the box.
/// Points are in plan units (`plan.metres_per_unit` metres), before localise().
void check_plan_extent(const Plan& plan, const Location& where);

}  // namespace offtrack::io::detail

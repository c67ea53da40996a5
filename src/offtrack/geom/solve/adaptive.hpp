// Internal: adaptive integration of the heading equations over one path segment.
#pragma once

#include <vector>

#include "offtrack/geom/solve/piecewise_model.hpp"
#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom::detail {

/// Integrates dtheta/ds (kinematics.hpp) over path segment `segment` from the headings `theta`
/// at its start, appending DensePieces (one per accepted step) to `model`, and returns the
/// headings at its end. `heading_tolerance` is the absolute error target per step (radians); on a
/// reverse segment it is tightened by exp(-length / shortest wheelbase), the growth of errors
/// while pushing.
/// Boost.Odeint's controlled Dormand–Prince 5(4) with dense output; each step's continuous
/// extension is stored exactly (7 Chebyshev nodes for a quartic).
/// `work` counts steps x units over the whole solve; the step that would take it past `max_work`
/// (by default kMaxIntegrationWork, work.hpp) throws WorkLimitError instead.
/// A segment too short to advance s in floating point (s0 + length == s0, e.g. 1e-300 m after an
/// ordinary segment) leaves the headings unchanged: over such a length they cannot change.
std::vector<double> integrate_segment(const Vehicle& vehicle, const Path& path, std::size_t segment,
                                      std::vector<double> theta, double heading_tolerance,
                                      PiecewiseModel& model, double& work,
                                      double max_work = kMaxIntegrationWork);

/// The per-heading tolerance that bounds the position error of every axle by `tolerance` metres:
/// an error dtheta_i moves every point behind unit i by at most (L_i + |lambda_i|) dtheta_i.
double heading_tolerance_for(const Vehicle& vehicle, double tolerance);

}  // namespace offtrack::geom::detail

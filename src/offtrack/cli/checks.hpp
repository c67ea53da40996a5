// Checks every subcommand runs before computing: option values in their physical range (after
// unit conversion, io/limits.hpp) and the work a job needs against the caps (geom/solve/work.hpp).
#pragma once

#include <string_view>

#include "offtrack/base/units.hpp"
#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/io/limits.hpp"

namespace offtrack::cli {

/// Range of --tolerance of the adaptive solver (trace), metres: below 1e-10 m the heading target
/// falls under the rounding of the headings themselves, above 1 m the trace means nothing.
inline constexpr io::limits::Range solver_tolerance{1e-10, 1.0};
/// Range of --tolerance of the envelope (analyze, envelope, render), metres: at least ten units of
/// the envelope's integer grid, at most 1 m.
inline constexpr io::limits::Range envelope_tolerance{1e-5, 1.0};

/// Range of a sampling step (--step), metres.
inline constexpr io::limits::Range sample_step{1e-3, io::limits::max_path_length};

/// `value` (an option in units of `to_m` metres) in metres, if within `range` after the
/// conversion; else InputError naming `option`.
double require_length(double value, double to_m, io::limits::Range range, std::string_view option);

/// `metres` if within `range`, else InputError naming `option` (the tolerances).
double require_tolerance(double metres, io::limits::Range range, std::string_view option);

/// The work of the jobs one command runs (a template's maneuver and its [[run]]s): the caps bound
/// their sum, not each one (four [[run]]s of the largest job each under the caps took 66 s and
/// 872 MB together, issue 25).
struct WorkTally {
  double solve = 0, events = 0, sweep = 0;
};

/// Refuses (InputError, exit 2) a job whose estimated work exceeds a cap of geom/solve/work.hpp,
/// before computing: the adaptive solve at `solver_tolerance_m` and, when `envelope_tolerance_m`
/// > 0, the envelope. The message names the cap, the estimate and what to change; the options are
/// those that set each tolerance ("" when the command has none). With `tally`, the job's work is
/// added to it and the totals are checked.
void check_job(const geom::Vehicle& vehicle, const geom::Path& path, double solver_tolerance_m,
               std::string_view solver_option, double envelope_tolerance_m = 0,
               std::string_view envelope_option = "", WorkTally* tally = nullptr);

}  // namespace offtrack::cli

// Reporting trajectory events (steering lock, jackknife, pushed backwards) from any subcommand:
// as warnings on stderr and as JSON records, the same everywhere.
#pragma once

#include "offtrack/base/units.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/io/json_writer.hpp"

namespace offtrack::cli {

/// One event as a JSON object: kind (geom::kind_name), unit (1-based), s_begin, s_end (in units of
/// `to_m` metres), peak_deg and limit_deg (or peak, m/m, for pushed_backwards), message.
void write_event(io::JsonWriter& w, const geom::Event& e, const geom::Vehicle& v, double to_m);

/// Every event and solver note of `trajectory` on stderr ("offtrack: warning: ..."), with the
/// s range repeated in `units` when they are not metres.
void report_events(const geom::Trajectory& trajectory, Units units);

}  // namespace offtrack::cli

// Event reporting shared by the subcommands. See events.hpp.
#include "offtrack/cli/events.hpp"

#include "offtrack/cli/diagnostics.hpp"
#include "offtrack/geom/core/vec.hpp"

namespace offtrack::cli {

void write_event(io::JsonWriter& w, const geom::Event& e, const geom::Vehicle& v, double to_m) {
  w.begin_object(true);
  w.key("kind");
  w.value(geom::kind_name(e.kind));
  w.key("unit");
  w.value(e.unit + 1);
  w.key("s_begin");
  w.value(e.s_begin / to_m);
  w.key("s_end");
  w.value(e.s_end / to_m);
  if (e.kind == geom::EventKind::pushed_backwards) {
    w.key("peak");  // most negative rear-axle speed per unit lead travel (m/m)
    w.value(e.peak);
  } else {
    w.key("peak_deg");
    w.value(geom::deg(e.peak));
    w.key("limit_deg");
    w.value(geom::deg(e.limit));
  }
  w.key("message");
  w.value(geom::describe(e, v, to_m, to_m == 1.0 ? "m" : "ft"));
  w.end_object();
}

void report_events(const geom::Trajectory& trajectory, Units units) {
  const double to_m = metres_per(units);
  for (const auto& e : trajectory.events) {
    warn(geom::describe(e, trajectory.vehicle(), to_m, unit_symbol(units)));
  }
  for (const auto& n : trajectory.notes) note(n);
}

}  // namespace offtrack::cli

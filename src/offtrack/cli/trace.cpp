// offtrack trace — the pose of every unit along a path, as CSV or JSON.
//
// Samples at s = 0, DS, 2 DS, ... and at the path's end (an interior sample within 1e-9 m of the
// end is dropped in favour of the end). DS (`--step`, default 1) is in the output units and is
// also the integration step of `--method sayers`. Lengths are printed in `--units` (default: the
// path file's), angles in degrees, counter-clockwise positive; headings are continuous (not
// wrapped), articulations are wrapped to (-180, 180].
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/cli/checks.hpp"
#include "offtrack/cli/commands.hpp"
#include "offtrack/cli/events.hpp"
#include "offtrack/cli/maneuver_input.hpp"
#include "offtrack/cli/options.hpp"
#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/io/atomic_file.hpp"
#include "offtrack/io/csv_writer.hpp"
#include "offtrack/io/follow_path.hpp"
#include "offtrack/io/json_writer.hpp"
#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

namespace offtrack::cli::trace_command {

namespace {

struct TraceOptions : ManeuverArgs {
  std::string method = "adaptive", units, format = "csv", output = "-";
  double step = 1.0;
  double tolerance = 1e-8;
};

geom::Method parse_method(const std::string& m) {
  if (m == "exact") return geom::Method::exact;
  if (m == "sayers") return geom::Method::sayers;
  return geom::Method::adaptive;
}

std::vector<std::string> column_names(std::size_t n) {
  std::vector<std::string> c{"s", "lead_x", "lead_y", "lead_heading"};
  for (std::size_t j = 1; j <= n; ++j) {
    c.push_back(fmt::format("axle{}_x", j));
    c.push_back(fmt::format("axle{}_y", j));
    c.push_back(fmt::format("heading{}", j));
  }
  for (std::size_t j = 1; j < n; ++j) c.push_back(fmt::format("articulation{}", j));
  return c;
}

/// One output row: lengths divided by `to_m` (metres per output unit), angles in degrees.
std::vector<double> row(const geom::VehicleState& st, double s_out, double to_m) {
  std::vector<double> r{s_out, st.lead.position.x() / to_m, st.lead.position.y() / to_m,
                        geom::deg(st.lead.heading)};
  for (std::size_t j = 0; j < st.theta.size(); ++j) {
    r.push_back(st.rear[j].x() / to_m);
    r.push_back(st.rear[j].y() / to_m);
    r.push_back(geom::deg(st.theta[j]));
  }
  for (std::size_t j = 0; j + 1 < st.theta.size(); ++j) {
    // wrap_pi gives (-pi, pi]; degrees of it can round to -180 exactly: fold that back to 180.
    double a = geom::deg(st.articulation(j));
    if (a <= -180.0) a += 360.0;
    r.push_back(a);
  }
  return r;
}

int run(const TraceOptions& o) {
  const ManeuverInput in = load_maneuver(o);
  const Units units = choose_units(o.units, in.units);
  const double to_m = metres_per(units);
  const double step_m = require_length(o.step, to_m, sample_step, "--step");
  const double step = o.step;
  const double tolerance = require_tolerance(o.tolerance, solver_tolerance, "--tolerance");

  const double length = in.path.length();
  check_sample_count(length, step_m, units);
  if (parse_method(o.method) != geom::Method::sayers)
    check_job(in.vehicle.vehicle, in.path, tolerance, "--tolerance");

  // Open the output before the work: refusing to overwrite an input should not wait for a solve.
  io::AtomicOutput out(o.output, in.inputs);

  geom::SolveOptions so;
  so.method = parse_method(o.method);
  so.tolerance = tolerance;
  so.step = step_m;
  so.initial_headings = in.unit_headings;
  const geom::Trajectory traj = geom::solve(in.vehicle.vehicle, in.path, so);

  report_events(traj, units);

  const std::vector<std::string> columns = column_names(in.vehicle.vehicle.size());
  std::ostream& os = out.stream();
  auto for_each_sample = [&](auto&& emit) {
    for (std::size_t k = 0;; ++k) {
      const double s_out = static_cast<double>(k) * step;
      const double s_m = s_out * to_m;
      if (!(s_m < length - 1e-9)) break;
      emit(row(traj.at(s_m), s_out, to_m));
    }
    emit(row(traj.at(length), length / to_m, to_m));
  };

  if (o.format == "json") {
    io::JsonWriter w(os);
    w.begin_object();
    w.key("vehicle");
    w.value(in.vehicle_file);
    w.key("path");
    w.value(in.path_name);
    w.key("method");
    w.value(o.method);
    w.key("units");
    w.value(unit_symbol(units));
    w.key("angles");
    w.value("deg");
    w.key("step");
    w.value(step);
    w.key("tolerance");
    w.value(tolerance);
    w.key("length");
    w.value(length / to_m);
    w.key("columns");
    w.array(columns);
    w.key("rows");
    w.begin_array();
    for_each_sample([&](const std::vector<double>& r) { w.array(r); });
    w.end_array();
    w.key("events");
    w.begin_array();
    for (const auto& e : traj.events) write_event(w, e, in.vehicle.vehicle, to_m);
    w.end_array();
    w.key("notes");
    w.array(traj.notes);
    w.end_object();
    w.finish();
  } else {
    io::CsvWriter csv(os);
    csv.header(columns);
    for_each_sample([&](const std::vector<double>& r) { csv.row(r); });
  }
  out.commit();
  return exit_ok;
}

Command add_trace(CLI::App& parent) {
  auto o = std::make_shared<TraceOptions>();
  CLI::App* app = parent.add_subcommand(
      "trace", "Trace every unit of a vehicle along a path; print the poses as CSV or JSON.");
  add_maneuver_options(app, *o);
  app->add_option("--method", o->method,
                  "adaptive (default), exact or sayers (Sayers 1986, eqs. (10)-(23), with the "
                  "heading taken from the rear axle to its front point instead of eq. (6), "
                  "whose step-start curvature is unbounded where a unit is pushed backwards)")
      ->check(CLI::IsMember({"adaptive", "exact", "sayers"}));
  app->add_option("--step", o->step,
                  "sampling step DS in output units (default 1); also the integration step of "
                  "--method sayers");
  app->add_option("--tolerance", o->tolerance,
                  "position error target of --method adaptive, metres (default 1e-8)");
  app->add_option("--units", o->units, "output length unit, m or ft (default: the path file's)")
      ->check(CLI::IsMember({"m", "ft"}));
  app->add_option("--format", o->format, "csv (default) or json")
      ->check(CLI::IsMember({"csv", "json"}));
  app->add_option("-o,--output", o->output, "output file ('-' or absent: standard output)");
  return {app, [o] { return run(*o); }};
}

const Registration registration{10, add_trace};

}  // namespace

}  // namespace offtrack::cli::trace_command

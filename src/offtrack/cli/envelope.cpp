// offtrack envelope — the swept envelope and the tracks of a maneuver as GeoJSON
// (io/geojson_writer.hpp): one FeatureCollection holding
//   - the envelope: one Polygon (or MultiPolygon) feature, properties kind = "envelope", area (in
//     the square of the output unit), tolerance (the envelope's error bound, output unit);
//   - one LineString per track (SweptPath::tracks, in their order), properties kind (lead_point,
//     wheel, body_corner, hitch), name, unit (1-based) and, on the three standard template paths,
//     standard = "front_overhang" | "outer_front_wheel" | "inner_rear_wheel".
//   - with a plan: the tyre paths (kind = "tyre_paths", geom/swept/overrun.hpp), the clearance
//     region (kind = "clearance") and one Polygon per overrun (kind = "overrun": layer, handle,
//     by, depth, area, length, s_from, s_to).
// Coordinates are local x east / y north in `--units` (default: the path file's); with a plan,
// plan coordinates in the plan's units when they are m or ft. The collection's "units" member
// names the unit. `--tolerance` is the envelope's error bound in metres at full
// scale (default 0.005, at least 1e-5). The output is deterministic and written atomically.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "offtrack/base/error.hpp"
#include "offtrack/base/number.hpp"
#include "offtrack/cli/checks.hpp"
#include "offtrack/cli/commands.hpp"
#include "offtrack/cli/diagnostics.hpp"
#include "offtrack/cli/events.hpp"
#include "offtrack/cli/options.hpp"
#include "offtrack/cli/plan_check.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/atomic_file.hpp"
#include "offtrack/io/follow_path.hpp"
#include "offtrack/io/geojson_writer.hpp"
#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

namespace offtrack::cli::envelope_command {

namespace {

struct EnvelopeOptions : SweptArgs {
  PlanArgs plan;
};

/// Path frame -> plan coordinates (plan_check.hpp), metres.
struct ToPlan {
  geom::Vec2 origin;
  double rotation = 0;
  geom::Vec2 operator()(const geom::Vec2& p) const {
    const double c = std::cos(rotation), s = std::sin(rotation);
    return origin + geom::Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  }
  geom::Ring ring(const geom::Ring& r) const {
    geom::Ring out;
    for (const auto& p : r) out.push_back((*this)(p));
    return out;
  }
  std::vector<geom::PolygonWithHoles> polygons(
      const std::vector<geom::PolygonWithHoles>& ps) const {
    std::vector<geom::PolygonWithHoles> out;
    for (const auto& p : ps) {
      geom::PolygonWithHoles q{ring(p.outer), {}};
      for (const auto& h : p.holes) q.holes.push_back(ring(h));
      out.push_back(std::move(q));
    }
    return out;
  }
};

const char* kind_name(geom::TrackKind k) {
  switch (k) {
    case geom::TrackKind::lead_point:
      return "lead_point";
    case geom::TrackKind::wheel:
      return "wheel";
    case geom::TrackKind::body_corner:
      return "body_corner";
    case geom::TrackKind::hitch:
      return "hitch";
  }
  return "unknown";
}

/// The output is GeoJSON: a name ending in a format Offtrack writes otherwise (a drawing, a table)
/// is refused rather than filled with GeoJSON (`render` writes DXF, PDF, SVG and PNG).
void check_output_name(const std::string& output) {
  const std::string ext = std::filesystem::path(output).extension().string();
  std::string lower;
  for (char c : ext) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* other : {".dxf", ".pdf", ".svg", ".png", ".csv"})
    if (lower == other)
      throw InputError(
          {}, "-o", fmt::format("envelope writes GeoJSON, not '{}' ({})", lower, output),
          lower == ".csv" ? std::string("name the output .geojson; `offtrack trace` writes CSV")
                          : fmt::format("name the output .geojson; for {} use `offtrack "
                                        "render TEMPLATE -o FILE{}`",
                                        lower, lower));
}

int run(const EnvelopeOptions& o) {
  check_output_name(o.output);
  const ManeuverInput in = load_maneuver(o);
  const Units units = choose_units(o.units, in.units);
  const double to_m = metres_per(units);
  const double tolerance = require_envelope_tolerance(o.tolerance);
  check_job(in.vehicle.vehicle, in.path, geom::SolveOptions{}.tolerance, "", tolerance,
            "--tolerance");

  io::AtomicOutput out(o.output, in.inputs);

  geom::SolveOptions so;
  so.initial_headings = in.unit_headings;
  const geom::Trajectory traj = geom::solve(in.vehicle.vehicle, in.path, so);
  report_events(traj, units);
  for (const auto& n : traj.notes) note(n);
  for (const auto& n : in.notes) note(n);

  geom::SweptPathOptions sw;
  sw.tolerance = tolerance;
  const geom::SweptPath swept = geom::sweep(traj, sw);

  const int side = geom::turn_side(in.path);
  const geom::Track* front_overhang = &swept.outer_front_corner(side);
  const geom::Track* outer_wheel = &swept.outer_front_wheel(side);
  const geom::Track* inner_wheel = &swept.inner_rear_wheel(side);

  const PlanCheck check =
      check_plan(o.plan, in.plan ? &*in.plan : nullptr, in.origin, traj, swept, units);
  const ToPlan to_plan{in.origin + check.place, check.rotation};
  warn_conflicts(check, "");

  // With a plan, the plan's coordinates and (when GeoJSON can name it: m or ft) its units.
  Units gunits = units;
  if (check.active)
    if (const auto pu = parse_units(check.plan.units)) gunits = *pu;
  const double gm = metres_per(gunits);
  io::GeoJsonWriter g(out.stream(), gunits);
  g.polygons(to_plan.polygons(swept.envelope), {{"kind", std::string("envelope")},
                                                {"area", swept.area / (gm * gm)},
                                                {"tolerance", swept.tolerance / gm}});
  for (const geom::Track& t : swept.tracks) {
    io::GeoJsonProperties p{{"kind", std::string(kind_name(t.kind))},
                            {"name", t.name},
                            {"unit", static_cast<std::int64_t>(t.unit + 1)}};
    if (&t == front_overhang) p.emplace_back("standard", std::string("front_overhang"));
    if (&t == outer_wheel) p.emplace_back("standard", std::string("outer_front_wheel"));
    if (&t == inner_wheel) p.emplace_back("standard", std::string("inner_rear_wheel"));
    std::vector<geom::Vec2> pts;
    for (const auto& q : t.points) pts.push_back(to_plan(q));
    g.line_string(pts, p);
  }
  if (check.clearance > 0)
    g.polygons(to_plan.polygons(check.region), {{"kind", std::string("clearance")},
                                                {"clearance", check.clearance / gm},
                                                {"error", check.arc_tolerance / gm}});
  if (check.active)
    g.polygons(
        to_plan.polygons(check.tyres),
        {{"kind", std::string("tyre_paths")},
         {"tyre_width_default", check.tyre_width_defaulted ? check.tyre_width_default / gm : 0.0}});
  for (const auto& c : check.conflicts)
    g.polygons(to_plan.polygons({c.overrun.part}),
               {{"kind", std::string("overrun")},
                {"layer", c.layer},
                {"handle", c.handle},
                {"by", std::string(c.overrun.wheels ? "wheels" : "body")},
                {"depth", c.overrun.depth / gm},
                {"max_intrusion", c.overrun.depth / gm},
                {"area", c.overrun.area / (gm * gm)},
                {"length", c.overrun.length / gm},
                {"s_from", c.overrun.s_from / to_m},
                {"s_to", c.overrun.s_to / to_m}});
  g.finish();
  out.commit();
  return o.plan.strict && !check.conflicts.empty() ? exit_check_failed : exit_ok;
}

Command add_envelope(CLI::App& parent) {
  auto o = std::make_shared<EnvelopeOptions>();
  CLI::App* app = parent.add_subcommand(
      "envelope",
      "The swept envelope and the wheel, corner, lead-point and hitch tracks as GeoJSON.");
  add_swept_options(app, *o,
                    "coordinate length unit, m or ft (default: the template's or path file's)");
  add_plan_options(app, o->plan);
  return {app, [o] { return run(*o); }};
}

const Registration registration{50, add_envelope};

}  // namespace

}  // namespace offtrack::cli::envelope_command

#include "offtrack/cli/plan_check.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>

#include "offtrack/base/error.hpp"
#include "offtrack/cli/checks.hpp"
#include "offtrack/cli/options.hpp"

namespace offtrack::cli {

void add_plan_options(CLI::App* app, PlanArgs& a, bool strict) {
  app->add_option("--plan", a.plan, "base plan to check against (DXF or GeoJSON)");
  app->add_option("--plan-units", a.plan_units,
                  "the plan's length unit when the file does not say (m, mm, cm, ft, in, us_ft)");
  app->add_option("--obstacles", a.obstacles,
                  "plan layers whose lines and polygons the vehicle must clear (comma-separated)");
  a.clearance_option =
      app->add_option("--clearance", a.clearance,
                      "clearance added round the swept envelope, in the output units (default 0)");
  app->add_option(
      "--place", a.place,
      "x,y,rotation_deg: where the maneuver's origin lies in plan coordinates (plan units)");
  if (strict) app->add_flag("--strict", a.strict, "exit 1 when there is any conflict");
}

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// --place x, y (in a unit of `to_m` metres) in metres, within the range of the template's
/// plan.placement (|x|, |y| <= limits::max_coordinate).
geom::Vec2 checked_place(const geom::Vec2& xy, double to_m) {
  return geom::Vec2(option_offset(xy.x(), "--place", to_m, io::limits::max_coordinate, "x"),
                    option_offset(xy.y(), "--place", to_m, io::limits::max_coordinate, "y"));
}

}  // namespace

compose::PlanRequest plan_request(const PlanArgs& a, const io::TemplatePlan* t, Units units) {
  compose::PlanRequest r;
  const double to_m = metres_per(units);
  const bool clearance_given = a.clearance_option && a.clearance_option->count() > 0;
  if (clearance_given) {
    // The range of the template's [plan] clearance (template_file.cpp): 0, or 1 mm to 100 m.
    r.clearance =
        a.clearance == 0 ? 0.0 : require_length(a.clearance, to_m, {1e-3, 100.0}, "--clearance");
  } else if (t) {
    r.clearance = t->clearance;
  }
  if (!a.place.empty()) {
    const std::vector<std::string> parts = split(a.place);
    double v[3];
    bool ok = parts.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(parts[i].c_str(), &end);
      ok = end && end != parts[i].c_str() && *end == '\0';  // inf, nan: the ranges below
    }
    if (!ok)
      throw InputError({}, "--place", fmt::format("expected x,y,rotation_deg (got {})", a.place),
                       "e.g. --place 612040.5,4810220.0,90");
    r.place = geom::Vec2(v[0], v[1]);  // plan units (output units without a plan), below
    r.rotation = geom::rad(option_degrees(v[2], "--place"));
  } else if (t) {
    r.place = t->place;
    r.rotation = t->rotation;
  }
  if (!a.plan.empty()) {
    r.plan = io::read_plan(
        a.plan, a.plan_units.empty() ? std::nullopt : std::optional<std::string>(a.plan_units),
        Location{a.plan, 0, 0});
    if (!a.place.empty()) r.place = checked_place(r.place, r.plan->metres_per_unit);
    r.obstacles = split(a.obstacles);
    r.show = r.obstacles;  // a plan from the command line: its obstacles are what is shown
    return r;
  }
  if (!a.place.empty()) r.place = checked_place(r.place, t ? t->plan.metres_per_unit : to_m);
  if (!a.plan_units.empty())
    throw InputError({}, "--plan-units", "needs --plan", "give the plan file with --plan");
  if (!t) {
    if (!a.obstacles.empty())
      throw InputError({}, "--obstacles", "needs --plan", "give the plan file with --plan");
    return r;
  }
  r.plan = t->plan;
  r.show = t->show;
  r.pass_through = t->pass_through;
  if (!a.obstacles.empty()) {
    r.obstacles = split(a.obstacles);
  } else {
    r.obstacles = t->obstacles;
    r.obstacles_where = t->where;
    r.obstacles_key = "plan.obstacles";
  }
  return r;
}

PlanCheck check_plan(const PlanArgs& a, const io::TemplatePlan* t, const geom::Vec2& path_origin,
                     const geom::Trajectory& traj, const geom::SweptPath& swept, Units units) {
  return compose::check_plan(plan_request(a, t, units), path_origin, traj, swept);
}

void write_conflicts(io::JsonWriter& w, const PlanCheck& c, Units units) {
  const double to_m = metres_per(units);
  w.key("clearance");
  w.value(c.clearance / to_m);
  if (!c.active) return;
  w.key("clearance_error");
  w.value(c.arc_tolerance / to_m);
  w.key("conflicts");
  w.begin_array();
  for (const PlanConflict& p : c.conflicts) {
    w.begin_object(true);
    w.key("layer");
    w.value(p.layer);
    w.key("handle");
    w.value(p.handle);
    w.key("s_from");
    w.value(p.conflict.s_from / to_m);
    w.key("s_to");
    w.value(p.conflict.s_to / to_m);
    w.key("max_intrusion");
    w.value(p.conflict.max_intrusion / to_m);
    w.key("x");
    w.value(p.plan_xy.x() / to_m);
    w.key("y");
    w.value(p.plan_xy.y() / to_m);
    w.end_object();
  }
  w.end_array();
}

std::string describe_conflicts(const PlanCheck& c, Units units) {
  if (!c.active) return {};
  const double to_m = metres_per(units);
  const std::string u(unit_symbol(units));
  std::string out = c.conflicts.empty()
                        ? fmt::format("\nplan {}: fits (clearance {:.3f} {})\n", c.plan.file,
                                      c.clearance / to_m, u)
                        : fmt::format("\nplan {}: {} conflict{} (clearance {:.3f} {})\n",
                                      c.plan.file, c.conflicts.size(),
                                      c.conflicts.size() == 1 ? "" : "s", c.clearance / to_m, u);
  for (const PlanConflict& p : c.conflicts)
    out += fmt::format(
        "  layer {} entity {}: {:.3f} {} past the line at ({:.3f}, {:.3f}), s {:.3f} "
        "to {:.3f} {}\n",
        p.layer, p.handle, p.conflict.max_intrusion / to_m, u, p.plan_xy.x() / to_m,
        p.plan_xy.y() / to_m, p.conflict.s_from / to_m, p.conflict.s_to / to_m, u);
  return out;
}

}  // namespace offtrack::cli

// Label against label and label against marker (issue 23) on the sheets the design commands and
// `vehicle test --sheet` make, as the gallery draws them (gallery/design-sheets.txt,
// gallery/vehicle-test-sheets.txt): each sheet is built here with the calls and arguments of the
// command (cli/design_roundabout.cpp, cli/design_turnaround.cpp, cli/vehicle_test.cpp), laid out
// in the command's default style (aashto) and run through the measure of label_measure.hpp
// (0 overlaps, labels >= 0.5 mm apart, >= 1.5 mm from markers not their own).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "cli/run.hpp"
#include "label_measure.hpp"
#include "offtrack/compose/design_kerb_sheet.hpp"
#include "offtrack/compose/design_roundabout_sheet.hpp"
#include "offtrack/compose/design_turnaround_sheet.hpp"
#include "offtrack/compose/sheet.hpp"
#include "offtrack/compose/style_file.hpp"
#include "offtrack/compose/vehicle_test_sheet.hpp"
#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/design/kerb_placement.hpp"
#include "offtrack/geom/design/kerb_search.hpp"
#include "offtrack/geom/design/roundabout.hpp"
#include "offtrack/geom/design/turnaround.hpp"
#include "offtrack/geom/design/turnaround_shapes.hpp"
#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/overrun.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/geom/theory/regulatory.hpp"
#include "offtrack/io/source_date.hpp"
#include "offtrack/io/template_file.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "offtrack/render/layout.hpp"
#include "offtrack/render/render.hpp"
#include "offtrack/version.hpp"

using namespace offtrack;
using namespace offtrack::compose::test;

namespace {

constexpr double kFt = 0.3048;  // metres per foot

io::VehicleFile vehicle(const std::string& name) {
  return io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/" + name +
                          ".toml");
}

/// The design commands' default sheet style (--style aashto).
const render::Style& aashto_style() {
  static const render::Style s = compose::read_style(
      compose::find_style("aashto", std::string(OFFTRACK_SOURCE_DIR) + "/styles"));
  return s;
}

/// The layout and its overlaps, reported under `name`.
std::vector<std::string> check_layout(const render::Layout& laid, const std::string& name) {
  CHECK(!laid.labels.empty());
  const std::vector<std::string> found = overlaps(laid);
  for (const std::string& o : found) FAIL_CHECK(name << ": " << o);
  return found;
}

#ifdef OFFTRACK_BINARY
/// The command's own sheet: `offtrack ARGS --sheet out.png --dpi 100` (as the gallery makes it)
/// run in `tmp`, the PNG's bytes.
std::string command_sheet(const offtrack::test::TempDir& tmp, std::vector<std::string> args) {
  args.insert(args.end(), {"--sheet", tmp.path("out.png"), "--dpi", "100"});
  const auto made = offtrack::test::run(tmp, args);
  REQUIRE(made.code == 0);
  return offtrack::test::slurp(tmp.path("out.png"));
}

/// The PNG the design commands write for `fig` (their RenderOptions, 100 dpi).
std::string sheet_png(const render::Figure& fig, Units units) {
  render::RenderOptions ro;
  ro.dpi = 100;
  ro.units = units;
  ro.title = fig.title;
  ro.creator = std::string("offtrack ") + OFFTRACK_VERSION;
  ro.date_epoch = io::source_date_epoch();
  return render::render_to_memory(fig.scene, aashto_style(), fig.page, fig.placement,
                                  render::Format::png, ro);
}
#endif

/// The sheet laid out as render_to_memory lays it out, and every overlap reported.
std::vector<std::string> check_sheet(const render::Figure& fig, const std::string& name) {
  return check_layout(render::lay_out(fig.scene, aashto_style(), fig.page, fig.placement), name);
}

/// A built-in turning head for the vehicle `name` (templates/vehicles) as `design turnaround`
/// draws it (feet; clearance 0, at most 4 reversals and 200000 nodes, the search's defaults):
/// measured, and compared with the command's sheet for `args` (the description and notes as the
/// command words them). Returns the sheet.
render::Figure turnaround_case(const std::string& vehicle_name, const geom::TurnaroundSite& site,
                               const compose::TurningHead& head, const std::string& description,
                               const std::vector<std::string>& notes,
                               const std::vector<std::string>& args, const std::string& name) {
  const io::VehicleFile vf = vehicle(vehicle_name);
  const geom::Vehicle& v = vf.vehicle;
  geom::TurnaroundProblem pb;
  pb.region = site.region;
  pb.start = site.start;
  pb.clearance = 0;
  pb.max_reversals = 4;
  pb.max_expansions = 200000;
  geom::TurnaroundResult r = geom::find_turnaround(v, pb);
  std::vector<std::string> sheet_notes = notes;
  if (!r.found && r.reason == "the search limit was reached") {
    // The command's retry on the coarse lattice, and its note (cli/design_turnaround.cpp).
    geom::TurnaroundProblem coarse = pb;
    coarse.cell = 0.5;
    coarse.heading_step = geom::rad(15);
    coarse.steer_levels = 1;
    r = geom::find_turnaround(v, coarse);
    sheet_notes.push_back(
        "Search: the default lattice ran out of nodes; searched again on the coarse one (0.5 m, "
        "15 degrees, the lock only).");
  }
  REQUIRE(r.found);
  const compose::TurnaroundSheetInput in{v,         site.region, description, r,
                                         Units::ft, sheet_notes, head};
  const render::Figure fig = compose::turnaround_sheet(in);
  CHECK(check_sheet(fig, name).empty());
#ifdef OFFTRACK_BINARY
  offtrack::test::TempDir tmp;
  std::vector<std::string> all = {"design", "turnaround", "--vehicle", vehicle_name};
  all.insert(all.end(), args.begin(), args.end());
  for (const std::string& n : notes) all.insert(all.end(), {"--note", n});
  CHECK(sheet_png(fig, Units::ft) == command_sheet(tmp, all));
#else
  (void)args;
#endif
  return fig;
}

}  // namespace

TEST_CASE("compose.design_labels.roundabout_wb_67") {
  // design roundabout --vehicle wb-67 --icd 150 --circulating-width 20 (feet: the vehicle's
  // units; clearance 1 ft, the command's default in feet).
  const io::VehicleFile vf = vehicle("wb-67");
  const geom::Vehicle& v = vf.vehicle;
  const double c = kFt, width = 20 * kFt, icd = 150 * kFt;
  const std::optional<geom::LeastIcd> least = geom::least_icd(v, width, c);
  compose::RoundaboutSheetInput in{v,  v.source,  geom::design_roundabout(v, icd, c, width),
                                   {}, Units::ft, {}};
  in.transient = geom::circulate_transient(v, in.design, 1);
  REQUIRE(least);
  // The note's text as the command words it (its length is what the layout sees).
  in.notes.push_back(
      fmt::format("Least ICD for this circulatory roadway: {:.3f} ft", least->icd / kFt));
  const render::Figure fig = compose::roundabout_sheet(in);
  CHECK(check_sheet(fig, "roundabout-wb-67").empty());
#ifdef OFFTRACK_BINARY
  // The sheet measured is the command's, byte for byte.
  offtrack::test::TempDir tmp;
  CHECK(sheet_png(fig, Units::ft) ==
        command_sheet(tmp, {"design", "roundabout", "--vehicle", "wb-67", "--icd", "150",
                            "--circulating-width", "20"}));
#endif
}

TEST_CASE("compose.design_labels.turnaround_hammerhead_fire_pumper") {
  // design turnaround --vehicle eugene-pumper --hammerhead 120,26 --road-width 26 --note ...
  const double l = 120 * kFt, w = 26 * kFt, road = 26 * kFt;
  const geom::TurnaroundSite site = geom::hammerhead(vehicle("eugene-pumper").vehicle, l, w, road);
  turnaround_case(
      "eugene-pumper", site,
      {compose::TurningHead::Kind::hammerhead, l, w, 0.0, road, site.road_length},
      "hammerhead 120.0 ft long, 26.0 ft wide, on a 26.0 ft road",
      {"Fire apparatus: the City of Eugene (Oregon) pumper, Exhibit D Apparatus Dimensions (lock "
       "and front overhang derived from its S.A.E. turning radius and bumper swing; "
       "templates/vehicles/README.md).",
       "Head: 120 ft hammerhead, 26 ft wide, on a 26 ft road (IFC 2018 Appendix D, Table D103.4, "
       "dead ends of 501-750 ft), corners drawn sharp."},
      {"--hammerhead", "120,26", "--road-width", "26"}, "turnaround-hammerhead-fire-pumper");
}

TEST_CASE("compose.design_labels.turnaround_y_su_30") {
  // design turnaround --vehicle su-30 --y 80,26,45 (the road 20 ft, the command's default): the
  // legs' dimensions run beside their outer edges, outside the head.
  const double l = 80 * kFt, w = 26 * kFt, a = geom::rad(45), road = 20 * kFt;
  const geom::TurnaroundSite site = geom::y_head(vehicle("su-30").vehicle, l, w, a, road);
  const render::Figure fig = turnaround_case(
      "su-30", site, {compose::TurningHead::Kind::y, l, w, a, road, site.road_length},
      "Y with legs 80.0 ft long, 26.0 ft wide, at 45 degrees, on a 20.0 ft road", {},
      {"--y", "80,26,45"}, "turnaround-y-su-30");
  // Each leg's dimension: 80 ft between points of its outer edge (the far one a corner of the
  // head), drawn on the side away from the head.
  const auto inside = [&](const Vec2& p) {  // even-odd crossing test on the region's ring
    bool in = false;
    const auto& ring = site.region;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
          p.x() < ring[j].x() + (p.y() - ring[j].y()) * (ring[i].x() - ring[j].x()) /
                                    (ring[i].y() - ring[j].y()))
        in = !in;
    return in;
  };
  int legs = 0;
  const auto dims =
      std::find_if(fig.scene.layers.begin(), fig.scene.layers.end(),
                   [](const render::Layer& ly) { return ly.name == "head dimensions"; });
  REQUIRE(dims != fig.scene.layers.end());
  for (const render::Item& it : dims->items) {
    const auto* d = std::get_if<render::Dimension>(&it.shape);
    if (!d || d->label != "80.0 ft") continue;
    ++legs;
    CHECK((d->b - d->a).norm() == Approx(l).epsilon(1e-12));
    double corner = 1e300;
    for (const Vec2& q : site.region) corner = std::min(corner, (q - d->b).norm());
    CHECK(corner < 1e-6);  // the region is a union on the 1 um grid (0.71 um at most)
    const Vec2 u = (d->b - d->a).normalized(), left(-u.y(), u.x());
    const Vec2 mid = 0.5 * (d->a + d->b);
    const double side = d->offset_mm > 0 ? 1 : -1;
    CHECK(inside(mid - side * 0.05 * left));   // the edge's inner side is the head
    CHECK(!inside(mid + side * 0.05 * left));  // the dimension beyond it
  }
  CHECK(legs == 2);
}

// Beyond the gallery, not measured here: the SU-30 in a 96 ft cul-de-sac (its fine lattice runs
// out of nodes and the coarse retry runs: 9 s of CI for a sheet the gallery does not hold).

TEST_CASE("compose.design_labels.vehicle_test_eu_annulus_16_5") {
  // vehicle test eu-semitrailer-16-5 --test eu-annulus (metres). The notes column's texts are
  // the command's (cli/vehicle_test.cpp: the citation and the choices).
  const io::VehicleFile vf = vehicle("eu-semitrailer-16-5");
  const geom::Vehicle& v = vf.vehicle;
  const geom::AnnulusRun run = geom::annulus_run(v);
  compose::VehicleTestSheetInput in;
  in.vehicle = v;
  in.vehicle_source = v.source;
  in.title = "EU 12.50 m / 5.30 m annulus";
  in.citation =
      "Council Directive 96/53/EC, Annex I, point 1.5 (as amended: a vehicle in motion must turn "
      "within a swept circle of outer radius 12.50 m and inner radius 5.30 m); Commission "
      "Regulation (EU) No 1230/2012, Annex I (formerly Directive 97/27/EC, Annex I, point 7.6.1)";
  in.choices =
      "left turn; the outer front corner of unit 1 guided on the 12.50 m circle (as § 32d (1) "
      "StVZO states it), entering from the tangent with every unit aligned, two laps; the annulus "
      "measured on the second lap, the swing-out beyond the tangent line on entering (the approach "
      "and the first half lap); body corners and tyre faces";
  in.checks = {{"outer radius", run.outer.value, 12.5, true},
               {"inner radius", run.inner.value, 5.3, false},
               {"swing-out", run.swing_out.value, std::nullopt, true}};
  in.run = &run;
  in.circles = {12.5, 5.3};
  in.units = Units::m;
  const render::Figure fig = compose::vehicle_test_sheet(in);
  CHECK(check_sheet(fig, "vehicle-test-eu-annulus-16-5").empty());
#ifdef OFFTRACK_BINARY
  offtrack::test::TempDir tmp;
  CHECK(sheet_png(fig, Units::m) ==
        command_sheet(
            tmp, {"vehicle", "test",
                  std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/eu-semitrailer-16-5.toml",
                  "--test", "eu-annulus"}));
#endif
}

#ifdef OFFTRACK_BINARY
TEST_CASE("compose.design_labels.kerb_return_wb_67_three_centred") {
  // design kerb-return --vehicle wb-67 --angle 90 --clearance 1ft --form three-centred (feet,
  // a right turn, 12 ft lanes, the vehicle centred in them; envelope tolerance 5 mm). The sheet
  // is the template's sheet with the kerb dimensioned: the template (and the kerb DXF it draws)
  // comes from the command itself (its --sheet writes the template out.toml beside the sheet),
  // the kerb is designed here with the command's geom calls (cli/design_kerb_return.cpp).
  offtrack::test::TempDir tmp;
  const std::string command_png =
      command_sheet(tmp, {"design", "kerb-return", "--vehicle", "wb-67", "--angle", "90",
                          "--clearance", "1ft", "--form", "three-centred"});
  const std::string tfile = tmp.path("out.toml");  // written beside the sheet

  const io::VehicleFile vf = vehicle("wb-67");
  const geom::Vehicle& v = vf.vehicle;
  const double half = geom::vehicle_half_width(v);
  const double room = 12 * kFt - 2 * half, tolerance = 0.005, clearance = kFt;
  const geom::Unit& first = v.units.front();
  REQUIRE(first.max_steer);
  geom::DesignTurnSpec spec;
  spec.ctr = first.wheelbase / std::sin(*first.max_steer);
  spec.angle = geom::rad(90);
  spec.left = false;
  for (const geom::Unit& u : v.units) spec.approach += u.length;
  const geom::Path path = geom::design_turn_path(geom::resolve_design_turn(v, spec));
  const geom::Trajectory traj = geom::solve(v, path, geom::SolveOptions{});
  geom::SweptPathOptions sw;
  sw.tolerance = tolerance;
  const geom::SweptPath swept = geom::sweep(traj, sw);
  const geom::KerbCorner corner = geom::place_corner(path, -1, room / 2, room / 2, half);
  double back = 1.0, ahead = 1.0;  // the kerb lines reach 1 m past the swept path both ways
  for (const geom::PolygonWithHoles& p : swept.envelope)
    for (const geom::Vec2& q : p.outer) {
      back = std::max(back, (corner.vertex - q).dot(corner.approach) + 1.0);
      ahead = std::max(ahead, (q - corner.vertex).dot(corner.exit()) + 1.0);
    }
  const geom::KerbClearance measure(geom::tyre_paths(traj, swept.samples), corner, back, ahead,
                                    true);
  geom::KerbSearchOptions so;
  so.clearance = clearance;
  const geom::KerbDesign design = geom::design_three_centred(measure, so);
  REQUIRE(design.feasible);

  const io::TemplateFile t = io::read_template(tfile);
  REQUIRE(t.plan);
  const render::Style style = compose::read_style(
      compose::sheet_style_path(t, std::nullopt, std::string(OFFTRACK_SOURCE_DIR) + "/styles"));
  compose::SheetChoices choices;
  choices.fit = true;
  choices.tolerance = tolerance;
  choices.version = OFFTRACK_VERSION;
  compose::PlanRequest r;  // cli::plan_request(PlanArgs{}, template plan): the template's own
  r.clearance = t.plan->clearance;
  r.place = t.plan->place;
  r.rotation = t.plan->rotation;
  r.plan = t.plan->plan;
  r.show = t.plan->show;
  for (const io::TemplateObstacle& e : t.plan->obstacle_specs)
    r.specs.push_back({e.layer, e.side, e.kind, e.mountable, e.where});
  r.pass_through = t.plan->pass_through;
  r.obstacles = t.plan->obstacles;
  r.obstacles_where = t.plan->where;
  r.obstacles_key = "plan.obstacles";
  choices.plan = std::move(r);
  const render::PageSetup page = compose::sheet_page(t, choices);
  compose::Sheet sheet = compose::build_sheet(t, style, choices, page);
  compose::KerbNote note;
  note.clearance = design.clearance;
  note.where = design.where;
  note.required = clearance;
  note.paved_area = design.paved_area;
  note.body = false;
  note.evaluations = design.evaluations;
  compose::add_kerb_dimensions(sheet.scene, corner, design.kerb, note, compose::ToPlan{},
                               Units::ft);
  CHECK(check_layout(render::lay_out(sheet.scene, style, sheet.page, sheet.placement),
                     "kerb-return-wb-67-three-centred")
            .empty());
  // The sheet measured is the command's, byte for byte.
  render::RenderOptions ro = sheet.options;
  ro.creator = std::string("offtrack ") + OFFTRACK_VERSION;
  ro.date_epoch = io::source_date_epoch();
  ro.dpi = 100;
  CHECK(render::render_to_memory(sheet.scene, style, sheet.page, sheet.placement,
                                 render::Format::png, ro) == command_png);
}
#endif

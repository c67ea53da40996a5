// The turnaround sheet (design_turnaround_sheet.hpp).
#include "offtrack/compose/design_turnaround_sheet.hpp"

#include <fmt/format.h>

#include <cmath>

#include "offtrack/compose/design_sheet_kit.hpp"
#include "offtrack/compose/template_sheet.hpp"
#include "offtrack/compose/vehicle_drawing.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/render/scale.hpp"

namespace offtrack::compose {

std::string describe_move(const geom::TurnaroundMove& m, Units units) {
  const std::string dir = m.direction > 0 ? "forward" : "reverse";
  if (m.turn == 0) return fmt::format("{}, straight, {}", dir, format_length(m.length, units));
  return fmt::format("{}, {} at R {}, {}", dir, m.turn > 0 ? "left" : "right",
                     format_length(m.radius, units), format_length(m.length, units));
}

namespace {

using geom::Vec2;
using render::Dimension;

/// The head's dimensions (design_turnaround_sheet.hpp) on `dims`, lengths in `units`.
void add_head_dimensions(render::Layer& dims, const TurningHead& h, Units units) {
  const auto len = [&](double m) { return format_length(m, units); };
  const std::string role = "radii_dimensions";
  using Kind = TurningHead::Kind;
  if (h.kind == Kind::drawn) return;
  if (h.kind == Kind::cul_de_sac) {
    // The diameter through the bulb's centre, at 60 degrees (clear of the road's axis).
    const Vec2 c(0.5 * h.size, 0.0), u(std::cos(geom::rad(60)), std::sin(geom::rad(60)));
    dims.add(Dimension{c - 0.5 * h.size * u, c + 0.5 * h.size * u,
                       fmt::format("{} diameter", len(h.size)), 0.0},
             role);
  } else if (h.kind == Kind::hammerhead) {
    // The bar's length along its far side, outside it; its width along an arm's end, outside.
    const double l = h.size, w = h.width;
    dims.add(Dimension{Vec2(w, -0.5 * l), Vec2(w, 0.5 * l), len(l), -10.0}, role);
    dims.add(Dimension{Vec2(0.0, 0.5 * l), Vec2(w, 0.5 * l), len(w), 8.0}, role);
  } else {
    // Each leg's length (along its centre line from the road's end) beside its outer edge, outside
    // the head, where no swept path runs: measured between the edge's points abreast of the centre
    // line's ends (the far one the leg's outer end corner); the width across the first leg's end.
    for (int side : {+1, -1}) {
      const double a = side * h.angle;
      const Vec2 e(std::cos(a), std::sin(a)), n(-e.y(), e.x());  // n: left of the leg
      const Vec2 out =
          side * 0.5 * h.width * n;  // centre line to the outer edge (away from the other leg)
      dims.add(Dimension{out, h.size * e + out, len(h.size), side * 8.0}, role);
      if (side > 0)
        dims.add(Dimension{h.size * e - 0.5 * h.width * n, h.size * e + 0.5 * h.width * n,
                           len(h.width), -8.0},
                 role);
    }
  }
  // The road's width across its open end, beyond it.
  const double xe = -h.road_length;
  dims.add(Dimension{Vec2(xe, -0.5 * h.road_width), Vec2(xe, 0.5 * h.road_width),
                     fmt::format("road {}", len(h.road_width)), 8.0},
           role);
}

/// The extent of the head itself (design_turnaround_sheet.hpp), metres.
render::Box head_box(const TurningHead& h, const std::vector<Vec2>& outline) {
  render::Box b;
  using Kind = TurningHead::Kind;
  if (h.kind == Kind::drawn) {
    for (const Vec2& q : outline) b.extend(q);
  } else if (h.kind == Kind::cul_de_sac) {
    b.extend(Vec2(0.0, -0.5 * h.size));
    b.extend(Vec2(h.size, 0.5 * h.size));
  } else if (h.kind == Kind::hammerhead) {
    b.extend(Vec2(0.0, -0.5 * h.size));
    b.extend(Vec2(h.width, 0.5 * h.size));
  } else {
    for (int side : {+1, -1}) {
      const Vec2 e(std::cos(side * h.angle), std::sin(side * h.angle)), n(-e.y(), e.x());
      for (double along : {0.0, h.size})
        for (double across : {-0.5, 0.5}) b.extend(along * e + across * h.width * n);
    }
  }
  return b;
}

/// Each move's number and an arrowhead of its driving direction at its middle (lead path).
void add_move_marks(render::Layer& marks, const geom::TurnaroundResult& r) {
  // The moves are the path's segments less the kinks (turnaround.hpp).
  std::vector<std::pair<double, double>> spans;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const geom::Segment& seg = r.path.segment(i);
    if (seg.kind == geom::SegmentKind::arc && seg.length < 10 * geom::kKinkArc) continue;
    spans.emplace_back(r.path.segment_start(i), r.path.segment_start(i + 1));
  }
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const geom::PathPoint p = r.path.at(0.5 * (spans[k].first + spans[k].second));
    const double a = p.heading + (p.direction < 0 ? geom::pi : 0.0);
    const Vec2 e(std::cos(a), std::sin(a)), n(-e.y(), e.x());
    const double size = 0.6;  // metres: ~2.5 mm at 1:240
    const Vec2 tip = p.position + 0.5 * size * e;
    marks.add(
        render::Polyline{{tip - size * e + 0.5 * size * n, tip, tip - size * e - 0.5 * size * n}},
        "angle_marks");
    render::Text t;
    t.anchor = p.position + 1.2 * n;
    t.target = p.position;
    t.text = std::to_string(k + 1);
    t.size_pt = 9.0;
    t.halign = render::HAlign::centre;
    t.valign = render::VAlign::middle;
    t.movable = true;
    marks.add(t, "point_label");
  }
}

}  // namespace

render::Figure turnaround_sheet(const TurnaroundSheetInput& in) {
  const geom::TurnaroundResult& r = in.result;
  render::Scene scene;
  scene.layer("site").add(render::Polyline{in.outline, true}, "plan_lines");
  render::Layer& swept = scene.layer("swept");
  for (const geom::PolygonWithHoles& p : r.swept.envelope) {
    std::vector<render::Ring> rs{p.outer};
    for (const auto& h : p.holes) rs.push_back(h);
    swept.add(render::Polygon{rs}, "envelope_fill");
    swept.add(render::Polygon{rs}, "envelope_outline");
  }
  std::vector<geom::Vec2> lead;
  for (double s : r.swept.samples) lead.push_back(r.path.at(s).position);
  swept.add(render::Polyline{lead}, "lead_path");

  // The vehicle at the start, at each reversal (a cusp of the lead path) and at the end.
  geom::SolveOptions so;
  so.method = in.vehicle.size() == 1 ? geom::Method::exact : geom::Method::adaptive;
  so.tolerance = 1e-8;
  const geom::Trajectory traj = geom::solve(in.vehicle, r.path, so);
  render::Layer& vehicles = scene.layer("vehicles");
  render::Layer& marks = scene.layer("moves");
  std::vector<double> at = {0.0};
  for (std::size_t i = 1; i < r.path.size(); ++i)
    if (r.path.segment(i).direction != r.path.segment(i - 1).direction)
      at.push_back(r.path.segment_start(i));
  at.push_back(r.path.length());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const geom::VehicleState st = traj.at(at[k]);
    add_vehicle_outline(vehicles, in.vehicle, st);
    if (k + 1 < at.size() || at.size() == 1) {
      render::Text t;
      t.anchor = st.lead.position;
      t.text = k == 0 ? std::string("start") : fmt::format("reversal {}", k);
      t.size_pt = 9.0;
      t.movable = true;
      marks.add(t, "legend");
    }
  }

  add_move_marks(marks, r);
  add_head_dimensions(scene.layer("head dimensions"), in.head, in.units);

  std::vector<std::string> lines = {fmt::format("Vehicle: {}", in.vehicle.name),
                                    fmt::format("Turning head: {}", in.site)};
  lines.push_back(
      fmt::format("Maneuver: {} reversal{}, {} moves; least clearance {:.2f} {} to the outline",
                  r.reversals, r.reversals == 1 ? "" : "s", r.moves.size(),
                  r.least_clearance / metres_per(in.units), unit_symbol(in.units)));
  int k = 1;
  for (const geom::TurnaroundMove& m : r.moves)
    lines.push_back(fmt::format("{}. {}", k++, describe_move(m, in.units)));
  lines.push_back(
      "Moves numbered on the lead path at their middles, the arrowheads pointing the way the "
      "vehicle drives.");
  lines.push_back(
      "The steering is turned at the stops (a 5 mm kink of the lead path); arcs at the lock and at "
      "half its curvature, straights; found by a hybrid A* search with every move's swept path "
      "checked against the outline.");
  for (const std::string& n : in.notes) lines.push_back(n);
  if (!in.vehicle.source.empty()) lines.push_back("Vehicle source: " + in.vehicle.source);

  DesignSheetText text;
  text.title = "Turning head: a maneuver that turns the vehicle round";
  text.lines = lines;
  text.legend = {{"envelope_outline", "swept path"},
                 {"lead_path", "lead point (front axle centre)"},
                 {"plan_lines", "turning head outline"},
                 {"vehicle_outline", "vehicle: start, reversals, end"}};
  render::Figure fig = design_sheet(std::move(scene), text, in.units);
  // The head centred on the drawing area: the world's box widened to be symmetric about the
  // head's centre (a built-in head: its own extent, the road left out; a drawn one: the region),
  // placed so, when it still fits at the scale chosen.
  const render::Box head = head_box(in.head, in.outline);
  const render::Box all = render::world_bounds(fig.scene);
  if (!head.empty && !all.empty) {
    const Vec2 c = head.centre();
    const Vec2 half(std::max(c.x() - all.min.x(), all.max.x() - c.x()),
                    std::max(c.y() - all.min.y(), all.max.y() - c.y()));
    render::Box sym;
    sym.extend(c - half);
    sym.extend(c + half);
    const render::PageSetup drawing = drawing_page(fig.page);
    const auto system = in.units == Units::ft ? render::Scale::System::us_engineering
                                              : render::Scale::System::metric;
    const std::optional<render::Scale> scale = render::fit_scale(sym, drawing, system);
    if (scale && scale->mm_per_m() == fig.placement.scale.mm_per_m())
      fig.placement = render::place_centred(sym, *scale, drawing.drawable());
  }
  // The least clearance: a ring at its point on the envelope and a label. The ring is sized on
  // paper, now the scale is known: kLeastRingMm is a point marker's (render::kMarkerMaxRadiusMm),
  // so the other labels keep render::kForeignMarkerGapMm off it (issue 23: move 6's number sat
  // on a 1.25 mm ring and read as its name).
  constexpr double kLeastRingMm = 0.8;  // radius, mm on paper
  render::Layer& least = fig.scene.layer("least clearance");
  least.add(render::Circle{r.where, kLeastRingMm / fig.placement.scale.mm_per_m()}, "turn_centre");
  {
    render::Text t;
    t.anchor = r.where;
    t.target = r.where;
    t.text = fmt::format("least clearance {:.2f} {}", r.least_clearance / metres_per(in.units),
                         unit_symbol(in.units));
    t.size_pt = 9.0;
    t.movable = true;
    least.add(t, "point_label");
  }
  return fig;
}

}  // namespace offtrack::compose

// Every figure as it prints (issue 10): at an 85 mm column, with and without its caption, no text
// below 6 pt and no line below 0.18 mm (laid out with the report style, every glyph and stroke
// checked); legend samples at least one dash period long; the caption option drops the caption
// and keeps the box; markup leaves no literal underscore in any label.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <variant>

#include "offtrack/compose/figures.hpp"
#include "offtrack/compose/style_file.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "offtrack/render/layout.hpp"
#include "offtrack/render/math_text.hpp"

using namespace offtrack::render;
using namespace offtrack::compose;

namespace {

const Style& report() {
  static const Style s =
      read_style(find_style("report", std::string(OFFTRACK_SOURCE_DIR) + "/styles"));
  return s;
}

Figure build(const FigureDef& def, const FigureFormat& format) {
  static std::optional<offtrack::io::VehicleFile> vehicle;
  FigureInputs in;
  in.format = format;
  if (!def.vehicle.empty()) {
    vehicle = offtrack::io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/" +
                                         def.vehicle + ".toml");
    in.vehicle = &vehicle->vehicle;
  }
  return make_figure(def, {}, in);
}

constexpr double kPtMm = 25.4 / 72;

}  // namespace

TEST_CASE("compose.figure_print.no_text_below_6pt_no_line_below_0_18mm_at_85mm") {
  for (const auto& def : figures())
    for (bool caption : {true, false}) {
      INFO(def.name << (caption ? " with caption" : " without caption"));
      const Figure f = build(def, FigureFormat{85, caption});
      CHECK(f.page.width_mm() == Approx(85));
      const Layout laid = lay_out(f.scene, report(), f.page, f.placement);
      double min_pt = 1e9, min_line = 1e9;
      for (const LaidLayer& l : laid.layers)
        for (const LaidItem& it : l.items) {
          if (const auto* g = std::get_if<GlyphRun>(&it.shape)) {
            for (const RunGlyph& q : g->glyphs) min_pt = std::min(min_pt, q.size_mm / kPtMm);
            continue;
          }
          const RoleStyle& r = report().role(it.role);
          const bool stroked = std::holds_alternative<Polyline>(it.shape) ||
                               std::holds_alternative<PaperStroke>(it.shape) ||
                               std::holds_alternative<Circle>(it.shape) ||
                               std::holds_alternative<Arc>(it.shape) ||
                               (std::holds_alternative<Polygon>(it.shape) && !r.fill);
          if (stroked && r.stroke.visible()) min_line = std::min(min_line, r.line_width_mm);
        }
      CHECK(min_pt >= 6.0 - 1e-9);
      CHECK(min_line >= 0.18 - 1e-9);
    }
}

TEST_CASE("compose.figure_print.legend_samples_show_a_dash_period") {
  for (const auto& def : figures()) {
    INFO(def.name);
    const Figure f = build(def, {});
    const Layer* legend = f.scene.find("legend");
    if (!legend) continue;
    for (const Item& it : legend->items) {
      const auto* p = std::get_if<Polyline>(&it.shape);
      if (!p || p->points.size() != 2) continue;
      const auto& dash = report().role(it.role).dash_mm;
      const double period = std::accumulate(dash.begin(), dash.end(), 0.0);
      INFO(it.role);
      CHECK((p->points[1] - p->points[0]).norm() >= period - 1e-9);
    }
  }
}

TEST_CASE("compose.figure_print.caption_none_and_markup") {
  for (const auto& def : figures()) {
    INFO(def.name);
    const Figure with = build(def, FigureFormat{0, true});
    const Figure without = build(def, FigureFormat{0, false});
    CHECK(without.scene.find("caption") == nullptr);
    CHECK(without.page.height_mm() <= with.page.height_mm());
    CHECK(without.page.width_mm() == with.page.width_mm());
    // Every text in marked-up form: its printed (plain) form has no literal underscore outside
    // mathematics, i.e. the source has none.
    for (const Layer& l : with.scene.layers)
      for (const Item& it : l.items)
        if (const auto* t = std::get_if<Text>(&it.shape)) {
          INFO(t->text);
          for (const MarkupChar& c : parse_markup(t->text))
            CHECK_FALSE((c.cls == MathClass::text && c.cp == U'_'));
        }
  }
  CHECK_THROWS_AS(
      make_figure(figures().front(), {}, FigureInputs{nullptr, FigureFormat{100, true}}),
      std::invalid_argument);
}

// The layout stage's placer (render/layout.hpp): a dimension whose builder fixed its label keeps
// it there, a radius label's leader never leaves the drawing area or runs into a label placed
// before it, and a leader through a radius's own centre marker is not blocked by it.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <variant>

#include "offtrack/render/layout.hpp"
#include "offtrack/render/paper.hpp"
#include "offtrack/render/scale.hpp"
#include "offtrack/render/scene.hpp"
#include "offtrack/render/style.hpp"

using namespace offtrack;
using namespace offtrack::render;

namespace {

const LaidLayer* laid_layer(const Layout& l, const std::string& name) {
  for (const LaidLayer& layer : l.layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

PageSetup a4_landscape() {
  return PageSetup{parse_paper("A4"), Orientation::landscape, {}};
}

}  // namespace

TEST_CASE("render.layout.fixed_dimension_label_stays_centred_above_its_line") {
  // A 6 mm dimension with a label wider than it, on paper: movable, the placer would move the
  // label beyond an end; fixed, the label is centred on the line's middle and above it.
  const PageSetup page = a4_landscape();
  for (const bool movable : {true, false}) {
    Scene scene;
    scene.layer("sketch", Space::paper)
        .add(Dimension{Vec2(100, 100), Vec2(106, 100), "123.4", 0.0, movable}, "radii_dimensions");
    const Layout laid = lay_out(scene, default_style(), page, Placement{});
    const LaidLayer* labels = laid_layer(laid, kLabelsLayer);
    REQUIRE(labels != nullptr);
    const GlyphRun* run = nullptr;
    for (const LaidItem& it : labels->items)
      if (const auto* g = std::get_if<GlyphRun>(&it.shape)) run = g;
    REQUIRE(run != nullptr);
    CHECK(run->text == "123.4");
    const double width = run->glyphs.back().x + 0.6 * run->size_mm;  // about the run's advance
    const double centre_x = run->origin.x() + 0.5 * width;
    if (movable) {
      CHECK(std::abs(centre_x - 103) > 3);  // beyond an end: the placer moved it
    } else {
      CHECK(std::abs(run->rotation) < 1e-12);
      CHECK(centre_x == Approx(103).margin(0.6));
      CHECK(run->origin.y() > 100);  // above the line, clear of it
      CHECK(run->origin.y() < 100 + 1.5);
    }
  }
}

TEST_CASE("render.layout.radius_leader_stays_inside_the_drawing_area") {
  // A radius whose long label cannot fit along its leader or beyond its tip without reaching the
  // top of the drawing area: every leader the placer draws stays inside it.
  const PageSetup page = a4_landscape();
  const PaperRect area = page.drawable();
  Scene scene;
  const Vec2 centre(area.x + 0.5 * area.width, area.y + area.height - 60);
  scene.layer("dims", Space::paper)
      .add(RadialDimension{centre, 50, geom::pi / 2 - 0.3,
                           "R 49.8 ft outer front wheel (design), a long label", 0.2},
           "radii_dimensions");
  const Layout laid = lay_out(scene, default_style(), page, Placement{});
  int strokes = 0;
  for (const LaidLayer& layer : laid.layers)
    for (const LaidItem& it : layer.items)
      if (const auto* s = std::get_if<PaperStroke>(&it.shape)) {
        ++strokes;
        for (const Vec2& p : s->points) {
          CHECK(p.x() >= area.x);
          CHECK(p.x() <= area.x + area.width);
          CHECK(p.y() >= area.y);
          CHECK(p.y() <= area.y + area.height);
        }
      }
  CHECK(strokes > 0);
  REQUIRE(laid.labels.size() == 1);
  CHECK(laid.labels[0].fit != LabelFit::overlapping);
}

TEST_CASE("render.layout.radius_label_leaves_through_its_own_centre_marker") {
  // An inner radius (R 40 mm on paper) whose tip side is solid ink: the only free places are on
  // its extension through the centre, where the leader starts at the centre's own marker (a
  // 0.8 mm circle). The marker does not block its own radius's leader: the label is placed clear
  // on a leader, beyond the centre, not over ink with a halo.
  const PageSetup page = a4_landscape();
  const PaperRect area = page.drawable();
  Style style = default_style();
  style.roles.at("envelope_fill").fill = Rgba{0, 0, 0, 255};
  style.roles.at("envelope_fill").stroke = Rgba{0, 0, 0, 0};
  const Vec2 c(area.x + 0.5 * area.width, area.y + 0.5 * area.height);
  Scene scene;
  Layer& dims = scene.layer("dims", Space::paper);
  dims.add(Polygon{{{c + Vec2(4, -60), c + Vec2(90, -60), c + Vec2(90, 60), c + Vec2(4, 60)}},
                   FillRule::nonzero},
           "envelope_fill");
  dims.add(Circle{c, 0.8}, "radii_dimensions");
  RadialDimension r{c, 40, 0.0, "R 40 min. inside", 0.3};
  r.inner = true;
  dims.add(r, "radii_dimensions");
  const Layout laid = lay_out(scene, style, page, Placement{});
  REQUIRE(laid.labels.size() == 1);
  const LabelReport& label = laid.labels[0];
  CHECK(label.fit == LabelFit::leader);
  CHECK(label.covered_px == 0);
  for (const Vec2& p : label.box) CHECK(p.x() < c.x());  // beyond the centre
}

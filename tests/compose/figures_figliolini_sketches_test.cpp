// compose.figures_figliolini_sketches: the sketches of Figliolini 2023 Figs. 1, 2, 5-8 are listed,
// refuse parameters outside their domain, and draw the Euler–Savary points geom computes.
#include <catch2/catch.hpp>
#include <cmath>
#include <variant>

#include "offtrack/compose/figures.hpp"
#include "offtrack/geom/theory/bresse.hpp"
#include "offtrack/geom/theory/euler_savary_point.hpp"

using namespace offtrack;
using namespace offtrack::compose;

TEST_CASE("compose.figures_figliolini_sketches.catalogue_entries_and_bad_parameters") {
  for (const char* n : {"figliolini-1", "figliolini-2", "figliolini-5", "figliolini-6",
                        "figliolini-7", "figliolini-8"}) {
    const FigureDef* def = find_figure(n);
    REQUIRE(def != nullptr);
    CHECK(def->vehicle.empty());
    CHECK(!make_figure(*def, {}).scene.layers.empty());  // content: compose.figure_content
    CHECK_THROWS_AS(make_figure(*def, {{"a", 0}}), std::invalid_argument);
  }
  CHECK_THROWS_AS(make_figure(*find_figure("figliolini-1"), {{"s", 5}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("figliolini-2"), {{"x_P", 3}}), std::invalid_argument);
  for (const char* n : {"figliolini-5", "figliolini-6", "figliolini-7", "figliolini-8"}) {
    CHECK_THROWS_AS(make_figure(*find_figure(n), {{"rA", 1}}), std::invalid_argument);  // rA = a
    CHECK_THROWS_AS(make_figure(*find_figure(n), {{"phi", 0}}), std::invalid_argument);
  }
}

TEST_CASE("compose.figures_figliolini_sketches.fig2_marks_the_points_geom_computes") {
  // The markers of Fig. 2 (small circles on the data layer) include P, P' and Omega_P of
  // euler_savary_point at the default configuration, mapped through the plot's view.
  const render::Figure f = make_figure(*find_figure("figliolini-2"), {});
  const auto r = geom::linear_drawbar(1.0, 0.8);
  const geom::EulerSavaryPoint es = geom::euler_savary_point(r, geom::drawbar_point(r, 0.5, 0.5));
  // Markers are Circle items of radius 0.45 mm; collect their centres (paper mm).
  std::vector<geom::Vec2> marks;
  for (const auto& layer : f.scene.layers)
    for (const auto& item : layer.items)
      if (const auto* c = std::get_if<render::Circle>(&item.shape))
        if (std::abs(c->radius - 0.45) < 1e-9) marks.push_back(c->centre);
  REQUIRE(marks.size() >= 8);
  auto nearest = [&](const geom::Vec2& q) {
    double best = 1e300;
    for (const auto& m : marks) best = std::min(best, (m - q).norm());
    return best;
  };
  // The plot's map is a uniform scale and a translation (equal aspect): find it from the markers
  // of I and W (each ordered pair tried) and require every other point on a marker.
  const geom::Vec2 data[] = {r.instant_center, r.inflection_pole, r.cuspidal_pole, r.A, r.B, es.P,
                             es.inflection,    es.centre};
  bool found = false;
  for (const double flip : {1.0, -1.0})  // paper y up or down
    for (const auto& mi : marks)
      for (const auto& mw : marks) {
        if ((mi - mw).norm() < 1e-6) continue;
        const geom::Vec2 dd = r.inflection_pole - r.instant_center;
        const double k = (mw - mi).norm() / dd.norm();
        auto to_paper = [&](const geom::Vec2& q) {
          const geom::Vec2 d = (q - r.instant_center) * k;
          return geom::Vec2(mi.x() + d.x(), mi.y() + flip * d.y());
        };
        if ((to_paper(r.inflection_pole) - mw).norm() > 1e-6) continue;
        bool all = true;
        for (const auto& q : data) all = all && nearest(to_paper(q)) < 1e-6;
        found = found || all;
      }
  CHECK(found);
}

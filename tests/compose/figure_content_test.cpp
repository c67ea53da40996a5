// compose.figure_content: what the figures that once were only checked not to throw must hold —
// their points labelled with the paper's letters, curves on the page (the view contains them),
// and, for the contour map, its colour bar and contour labels.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "offtrack/compose/figures.hpp"

using namespace offtrack;

namespace {

struct Content {
  std::set<std::string> texts;  ///< every text on a layer other than axes and caption
  int curves = 0;               ///< polylines of 2 or more points on the data layer
  int points_off_page = 0;      ///< their points outside the page (paper mm)
  std::set<std::string> layers;
};

Content content_of(const char* name) {
  const compose::FigureDef* def = compose::find_figure(name);
  REQUIRE(def != nullptr);
  const render::Figure f = compose::make_figure(*def, {});
  Content c;
  const double w = f.page.width_mm(), h = f.page.height_mm();
  for (const render::Layer& layer : f.scene.layers) {
    c.layers.insert(layer.name);
    for (const render::Item& item : layer.items) {
      if (const auto* t = std::get_if<render::Text>(&item.shape)) {
        if (layer.name != "axes" && layer.name != "caption") c.texts.insert(t->text);
      } else if (const auto* p = std::get_if<render::Polyline>(&item.shape)) {
        if (layer.name != "data" || p->points.size() < 2) continue;
        ++c.curves;
        if (layer.space != render::Space::paper) continue;
        for (const geom::Vec2& q : p->points)
          if (q.x() < 0 || q.x() > w || q.y() < 0 || q.y() > h) ++c.points_off_page;
      }
    }
  }
  return c;
}

}  // namespace

TEST_CASE("compose.figure_content.figliolini_sketches_label_their_points") {
  const Content f1 = content_of("figliolini-1");
  for (const char* label : {"$A$", "$B$", "$O ≡ A_0$", "$B_0$", "$T$"}) {
    INFO("figliolini-1: " << label);
    CHECK(f1.texts.count(label) == 1);
  }
  const Content f2 = content_of("figliolini-2");
  for (const char* label : {"$P$", "$P′$", "$Ω_P$"}) {
    INFO("figliolini-2: " << label);
    CHECK(f2.texts.count(label) == 1);
  }
  for (const char* n : {"figliolini-1", "figliolini-2", "figliolini-5", "figliolini-6",
                        "figliolini-7", "figliolini-8"}) {
    INFO(n);
    const Content c = content_of(n);
    CHECK(c.texts.size() >= 4);  // the drawbar's ends and at least two constructed points
    bool a = false, b = false;
    for (const std::string& t : c.texts) {
      a |= t.find("A") != std::string::npos;
      b |= t.find("B") != std::string::npos;
    }
    CHECK(a);
    CHECK(b);
    CHECK(c.curves >= 2);  // the path of A and the tractrix (or circles) at least
    CHECK(c.points_off_page == 0);
  }
}

TEST_CASE("compose.figure_content.bicycle_pitch_map_has_its_bar_and_labels") {
  const Content c = content_of("bicycle-pitch");
  CHECK(c.layers.count("colour_bar") == 1);
  CHECK(c.curves >= 1);  // the iso-lines
  CHECK(c.points_off_page == 0);
  CHECK(!c.texts.empty());  // contour values and the bar's title
}

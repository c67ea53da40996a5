// The plot layer (render/plot.hpp): curves are broken at poles and where a segment leaves the
// view at both ends, so no phantom chord is drawn; straight lines are still drawn whole.
#include <catch2/catch.hpp>

#include <cmath>
#include <variant>
#include <vector>

#include "offtrack/render/plot.hpp"

using namespace offtrack::render;

namespace {

std::vector<std::vector<Vec2>> drawn(const Figure& f) {
  std::vector<std::vector<Vec2>> out;
  const Layer* data = f.scene.find("data");
  REQUIRE(data != nullptr);
  for (const Item& it : data->items)
    if (const auto* p = std::get_if<Polyline>(&it.shape)) out.push_back(p->points);
  return out;
}

}  // namespace

TEST_CASE("render.plot.pole_is_not_spanned") {
  PlotOptions o;
  o.equal_aspect = false;
  Plot plot(o);
  plot.view(0, 1, -10, 10);
  // y = 1/(x - 0.5), sampled so that the pole falls between two samples (x = 0.495, 0.505):
  // the samples on either side are at y = -200 and +200, far outside the view.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 100; ++i) {
    const double x = (i + 0.5) / 101.0;
    pts.emplace_back(x, 1 / (x - 0.5));
  }
  plot.curve(pts, "curve");
  // And a pole whose last sample before it lies inside the view: y = 0.5/(x - 0.5) + 9.5 near
  // x = 0.5- is inside, the next sample far below.
  std::vector<Vec2> q;
  for (int i = 0; i <= 100; ++i) {
    const double x = i / 100.0 + 0.003;
    q.emplace_back(x, 0.02 / (x - 0.5));
  }
  plot.curve(q, "curve");
  const Figure f = plot.finish();
  const double pole_x = plot.to_paper({0.5, 0}).x();
  int pieces = 0;
  for (const auto& line : drawn(f)) {
    ++pieces;
    for (std::size_t i = 1; i < line.size(); ++i) {
      INFO("segment " << line[i - 1].transpose() << " -> " << line[i].transpose());
      CHECK_FALSE((line[i - 1].x() - pole_x) * (line[i].x() - pole_x) < 0);
    }
  }
  CHECK(pieces >= 4);  // each curve in two branches, one either side of its pole
}

TEST_CASE("render.plot.straight_lines_and_circles_are_whole") {
  PlotOptions o;
  Plot plot(o);
  plot.view(-1, 1, -1, 1);
  plot.segment({-50, -50}, {50, 50}, "curve");  // both ends far outside: still the diagonal
  plot.circle({0, 0}, 0.5, "circle");
  // An explicit polyline of long sides (a road edge: down from far above, then along): whole.
  plot.curve({{0.5, 50}, {0.5, -0.5}, {50, -0.5}}, "curve");
  const Figure f = plot.finish();
  const auto lines = drawn(f);
  REQUIRE(lines.size() == 3);
  CHECK(lines[2].size() == 3);
  CHECK(lines[0].size() == 2);
  const PaperRect b = plot.box();
  CHECK((lines[0].back() - lines[0].front()).norm() == Approx(std::hypot(b.height, b.height)));
  CHECK(lines[1].front().isApprox(lines[1].back()));  // the circle closes
}

// compose.figures_wang: the Wang 2016 bicycle figures — their parameters, their domain checks and
// that the contour map carries the pitch the solver computes.
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/compose/figures.hpp"
#include "offtrack/compose/figures_wang.hpp"
#include "offtrack/geom/bicycle/grid.hpp"
#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/vec.hpp"

using namespace offtrack;
using namespace offtrack::compose;

TEST_CASE("compose.figures_wang.catalogue_entries_and_bad_parameters") {
  for (const char* n :
       {"bicycle-pitch", "bicycle-pitch-curves", "bicycle-pitch-difference", "bicycle-sketch"})
    CHECK(find_figure(n) != nullptr);
  const FigureDef* map = find_figure("bicycle-pitch");
  REQUIRE(map != nullptr);
  CHECK_THROWS_AS(make_figure(*map, {{"n", 2.5}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*map, {{"roll_max", 90}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*map, {{"steer_max", 0}}), std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("bicycle-sketch"), {{"roll", 90}}),
                  std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("bicycle-pitch-curves"), {{"n", 7}}),
                  std::invalid_argument);
  const render::Figure small = make_figure(*map, {{"n", 11}});  // the coarsest grid it takes
  CHECK(small.scene.find("colour_bar") != nullptr);
}

TEST_CASE("compose.figures_wang.grid_nodes_are_the_solver_s_pitch") {
  const geom::BicycleParams p;
  const auto g = geom::bicycle::pitch_grid(p, -1.2, 1.2, 9, -0.6, 0.6, 7);
  REQUIRE(g.pitch.size() == 63);
  for (std::size_t j = 0; j < g.roll.size(); ++j)
    for (std::size_t i = 0; i < g.steer.size(); ++i)
      CHECK(g.pitch[j * 9 + i] ==
            Approx(geom::bicycle::solve_pitch(p, g.roll[j], g.steer[i]).pitch).margin(1e-15));
  const render::Figure f = bicycle_pitch_map(g, "test");
  CHECK(f.scene.find("colour_bar") != nullptr);
  CHECK(f.scene.find("data") != nullptr);
}

// geom.translation: the design metrics do not change when the maneuver is moved far from the
// origin (issue 11: a start at x = 1e12 gave another max swept width). With |x| <= 1e8 m
// (io/limits.hpp) and the envelope computed relative to a local integer-metre origin
// (swept.hpp), a translation by 1e6 m changes the results by rounding only.
#include <catch2/catch.hpp>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "vehicles.hpp"

using namespace offtrack;

namespace {

geom::Metrics metrics_from(const geom::Vec2& start) {
  const geom::Path path(
      {start, geom::pi / 2},
      {geom::make_straight(10), geom::make_arc(13, geom::pi / 2, false), geom::make_straight(25)});
  const geom::Trajectory traj = geom::solve(test::sayers_table1(), path);
  const geom::SweptPath swept = geom::sweep(traj);
  return geom::analyze(traj, swept);
}

}  // namespace

TEST_CASE("geom.translation.metrics_invariant_under_1e6_m_and_1e8_m") {
  const geom::Metrics here = metrics_from({0, 0});
  for (const geom::Vec2& far :
       {geom::Vec2(1e6, 1e6), geom::Vec2(-1e6, 3e5), geom::Vec2(1e8, -1e8)}) {
    const geom::Metrics there = metrics_from(far);
    INFO("start " << far.x() << ", " << far.y());
    // The envelope's integer grid is 1 um; rounding of positions at 1e8 m is 1.5e-8 m.
    CHECK(there.max_swept_width == Approx(here.max_swept_width).margin(1e-5));
    CHECK(there.swept_area == Approx(here.swept_area).epsilon(1e-6));
    for (std::size_t j = 0; j < here.max_offtracking.size(); ++j)
      CHECK(there.max_offtracking[j] == Approx(here.max_offtracking[j]).margin(1e-6));
  }
}

// geom.extreme: geometry at the edges of the physical ranges has defined, finite results (issue
// 11).
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "vehicles.hpp"

using namespace offtrack;
using geom::make_arc;
using geom::make_straight;

namespace {

void require_finite_along(const geom::Trajectory& traj, int samples = 64) {
  for (int k = 0; k <= samples; ++k) {
    const geom::VehicleState st = traj.at(traj.length() * k / samples);
    for (double th : st.theta) REQUIRE(std::isfinite(th));
    for (const auto& r : st.rear) REQUIRE((std::isfinite(r.x()) && std::isfinite(r.y())));
  }
}

}  // namespace

TEST_CASE("geom.extreme.wheelbases_from_0_1_m_to_100_m") {
  for (double L : {0.1, 1.0, 100.0}) {
    const geom::Path path({{0, 0}, 0}, {make_straight(2 * L), make_arc(2 * L, geom::pi / 2, true),
                                        make_straight(4 * L)});
    const geom::Trajectory traj = geom::solve(test::single(L), path);
    require_finite_along(traj);
  }
}

TEST_CASE("geom.extreme.radius_equal_to_the_wheelbase") {
  // L kappa = 1 exactly (Alexander–Maddocks Case II): the rear axle spirals to the centre;
  // headings stay finite.
  const double L = 6;
  const geom::Path path({{0, 0}, 0}, {make_straight(1), make_arc(L, 4 * geom::pi, true)});
  const geom::Trajectory traj = geom::solve(test::single(L), path);
  require_finite_along(traj);
  const geom::VehicleState end = traj.at(path.length());
  const geom::Vec2 centre(1, L);
  CHECK((end.rear[0] - centre).norm() < 0.5 * L);  // drawn in towards the centre
}

TEST_CASE("geom.extreme.a_thousand_laps") {
  geom::Vehicle v = test::single(3);
  std::vector<geom::Segment> laps;
  for (int i = 0; i < 100; ++i) laps.push_back(make_arc(5, 10 * 2 * geom::pi, true));
  const geom::Path path({{0, 0}, 0}, laps);
  const geom::Trajectory traj = geom::solve(v, path);
  require_finite_along(traj, 1000);
  // Steady state: the rear axle on the circle of radius sqrt(R^2 - L^2) = 4 m.
  const geom::VehicleState end = traj.at(path.length());
  CHECK((end.rear[0] - geom::Vec2(0, 5)).norm() == Approx(4.0).margin(1e-6));
}

TEST_CASE("geom.extreme.twenty_unit_road_train") {
  geom::Vehicle v;
  v.name = "road train";
  for (int j = 0; j < 20; ++j)
    v.units.push_back(test::simple_unit("unit", j == 0 ? 5.0 : 8.0, -1.0));
  v.units.back().hitch = 0;
  const geom::Path path({{0, 0}, 0},
                        {make_straight(30), make_arc(40, geom::pi / 2, true), make_straight(200)});
  const geom::Trajectory traj = geom::solve(v, path);
  require_finite_along(traj);
  const geom::SweptPath swept = geom::sweep(traj);
  CHECK(std::isfinite(swept.area));
  CHECK(swept.area > 0);
}

TEST_CASE("geom.extreme.reversing_semitrailer_jackknifes_without_nan") {
  // Forward-guided reversing: the lead point backs along a straight; the articulation diverges.
  // The result is a jackknife event (with a limit) and finite headings, never NaN.
  geom::Vehicle v = test::sayers_table1();
  v.units[0].max_articulation = geom::rad(90);
  geom::SolveOptions o;
  o.initial_headings = {0.0, 0.05};  // a small initial articulation
  const geom::Path path({{0, 0}, 0}, {make_straight(60, true)});
  const geom::Trajectory traj = geom::solve(v, path, o);
  require_finite_along(traj);
  bool jackknife = false;
  for (const auto& e : traj.events) jackknife |= e.kind == geom::EventKind::articulation_limit;
  CHECK(jackknife);
}

TEST_CASE("geom.extreme.path_of_100000_segments") {
  std::vector<geom::Segment> segments;
  for (int i = 0; i < 50000; ++i) {
    segments.push_back(make_straight(0.5));
    segments.push_back(make_arc(30, 0.01, i % 2 == 0));
  }
  const geom::Path path({{0, 0}, 0}, segments);
  const geom::Trajectory traj = geom::solve(test::sayers_table1(), path);
  require_finite_along(traj, 200);
}

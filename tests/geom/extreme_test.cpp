// geom.extreme: geometry at the edges of the physical ranges has defined, finite results (issue
// 11) that are also right: where a closed form exists it is the oracle (a straight keeps every
// aligned axle on the line and draws a displaced one back onto it; a long circle settles every
// axle at its steady radius sqrt(R^2 - L^2), Sayers 1986 eq. 1).
#include <catch2/catch.hpp>

#include <algorithm>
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

/// Signed distance (metres, + to the left) of p from the line through `a` with heading `h`.
double offset_from_line(const geom::Vec2& p, const geom::Vec2& a, double h) {
  const geom::Vec2 d = p - a;
  return -std::sin(h) * d.x() + std::cos(h) * d.y();
}

}  // namespace

TEST_CASE("geom.extreme.wheelbases_from_0_1_m_to_100_m") {
  // A straight of 2L, three laps of a circle of radius 2L, then a straight of 40L. Oracles, at
  // every scale: on the first straight the rear axle stays on the line y = 0 and aligned; after
  // three laps it is on its steady circle, radius sqrt(R^2 - L^2) = sqrt(3) L about the centre
  // (0 + 2L, ...); 40 L down the exit straight it is back on the exit line (the tractrix of a
  // line decays as e^(-s/L)). Tolerances relative to L: the solver's tolerance is absolute
  // (1e-9 m), so 1e-7 L at L = 0.1 m is 1e-8 m.
  for (double L : {0.1, 1.0, 100.0}) {
    const double R = 2 * L;
    const geom::Path path({{0, 0}, 0}, {make_straight(2 * L), make_arc(R, 6 * geom::pi, true),
                                        make_straight(40 * L)});
    const geom::Trajectory traj = geom::solve(test::single(L), path);
    require_finite_along(traj);
    for (int k = 0; k <= 16; ++k) {
      const geom::VehicleState st = traj.at(2 * L * k / 16);
      CHECK(std::abs(st.rear[0].y()) <= 1e-7 * L);
      CHECK(std::abs(st.theta[0]) <= 1e-7);
    }
    const double arc_end = 2 * L + R * 6 * geom::pi;
    const geom::Vec2 centre(2 * L, R);
    const geom::VehicleState settled = traj.at(arc_end);
    CHECK((settled.rear[0] - centre).norm() == Approx(std::sqrt(3.0) * L).epsilon(1e-6));
    const geom::PathPoint exit = path.at(arc_end);
    const geom::VehicleState end = traj.at(path.length());
    CHECK(std::abs(offset_from_line(end.rear[0], exit.position, exit.heading)) <= 1e-7 * L);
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
  // 20 units of 5 + 19 x 8 = 157 m: a 90-degree turn, then 1500 m of straight, enough for every
  // unit's tractrix of the exit line to decay (each unit relaxes as e^(-s/L) behind the one ahead).
  const double exit_length = 1500;
  const geom::Path path({{0, 0}, 0}, {make_straight(30), make_arc(40, geom::pi / 2, true),
                                      make_straight(exit_length)});
  const geom::Trajectory traj = geom::solve(v, path);
  require_finite_along(traj);
  const geom::PathPoint exit = path.at(path.length() - exit_length);
  const geom::VehicleState end = traj.at(path.length());
  for (std::size_t j = 0; j < v.size(); ++j) {
    INFO("unit " << j + 1);
    CHECK(std::abs(offset_from_line(end.rear[j], exit.position, exit.heading)) <= 1e-6);
    CHECK(std::abs(end.theta[j] - exit.heading) <= 1e-6);
  }
  // The swept band covers at least the last 1500 m - 157 m of straight at the body's width.
  const geom::SweptPath swept = geom::sweep(traj);
  CHECK(std::isfinite(swept.area));
  CHECK(swept.area >= (exit_length - 157) * v.units[0].width);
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
  // The path zigzags in heading between 0 and 0.01 rad every 0.8 m, so over 40 km it runs along
  // the line from its start to its end within millimetres (its own lateral wander is
  // +-0.3 m x 0.005 rad). Every axle of the semitrailer follows that line: past the first 200 m
  // (the start is aligned with heading 0, not with the mean line), each rear axle stays within
  // 5 mm of it and each unit's heading within 0.006 rad of the line's.
  const geom::Path path({{0, 0}, 0}, segments);
  const geom::Vehicle v = test::sayers_table1();
  const geom::Trajectory traj = geom::solve(v, path);
  require_finite_along(traj, 200);
  const geom::Vec2 start(0, 0), finish = path.at(path.length()).position;
  const double h = std::atan2(finish.y() - start.y(), finish.x() - start.x());
  CHECK(h == Approx(0.005).margin(2e-4));
  double worst_offset = 0, worst_heading = 0;
  for (int k = 0; k <= 400; ++k) {
    const double s = 200 + (path.length() - 200) * k / 400;
    const geom::VehicleState st = traj.at(s);
    for (std::size_t j = 0; j < v.size(); ++j) {
      worst_offset = std::max(worst_offset, std::abs(offset_from_line(st.rear[j], start, h)));
      worst_heading = std::max(worst_heading, std::abs(st.theta[j] - h));
    }
  }
  INFO("worst offset " << worst_offset << " m, worst heading " << worst_heading << " rad");
  CHECK(worst_offset <= 0.005);
  CHECK(worst_heading <= 0.006);
}

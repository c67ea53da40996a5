// geom.design_turn: the AASHTO design turn — the CTR / outer-front-wheel closed forms, their
// agreement with the integrated motion, and the exit that runs until the vehicle has settled.
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/turn_radii.hpp"
#include "test_units.hpp"

using namespace offtrack::geom;
using offtrack::test::ft;

namespace {

Unit make_unit(double wheelbase, double track, double width, double front_overhang, double length,
               double hitch = 0.0) {
  Unit u;
  u.wheelbase = wheelbase * ft;
  u.track = track * ft;
  u.width = width * ft;
  u.front_overhang = front_overhang * ft;
  u.length = length * ft;
  u.hitch = hitch * ft;
  return u;
}

// AASHTO P (2004 blocks) and WB-67 (2011 tractor width), feet.
Vehicle car() {
  return Vehicle{"P", "test", {make_unit(11.0, 6.0, 7.0, 3.0, 19.0)}};
}
Vehicle wb67() {
  return Vehicle{"WB-67",
                 "test",
                 {make_unit(19.5, 8.5, 8.5, 4.0, 27.92), make_unit(45.5, 8.5, 8.5, 3.0, 53.0)}};
}

}  // namespace

TEST_CASE("geom.design_turn.ctr_and_outer_wheel_radius_are_inverse") {
  const Unit u = car().units[0];
  // P on CTR 21.0 ft: sqrt((sqrt(21^2 - 11^2) + 3)^2 + 11^2) = 23.6079 ft.
  const double rw = outer_wheel_radius_for_ctr(u, 21.0 * ft);
  CHECK(rw / ft == Approx(std::hypot(std::sqrt(21.0 * 21.0 - 121.0) + 3.0, 11.0)).epsilon(1e-14));
  CHECK(ctr_for_outer_wheel_radius(u, rw) == Approx(21.0 * ft).epsilon(1e-14));
  CHECK(steer_for_ctr(u, 21.0 * ft) == Approx(std::asin(11.0 / 21.0)).epsilon(1e-15));
  CHECK_THROWS_AS(outer_wheel_radius_for_ctr(u, 10.0 * ft), std::invalid_argument);
  CHECK(steady_radius(u, 10.0 * ft, 0, 0) == 0.0);
}

TEST_CASE("geom.design_turn.steady_radii_match_the_integrated_motion") {
  // Three laps on CTR 21 ft: unit 1 settles (relaxation length ~ L / cos(delta) = 13 ft, the arc
  // 396 ft), so the integrated outer front wheel and corner must sit on the closed forms to the
  // solver's tolerance (1e-8 m) after the approach transient has decayed (e^-30).
  const Vehicle v = car();
  DesignTurnSpec spec;
  spec.ctr = 21.0 * ft;
  spec.angle = 6 * pi;
  spec.approach = 19.0 * ft;
  spec.exit = 0.0;
  const DesignTurn d = resolve_design_turn(v, spec);
  CHECK(d.built_on_ctr);
  CHECK(d.exit_rule == ExitRule::stated);
  const Path path = design_turn_path(d);
  const Trajectory traj = solve(v, path);
  const VehicleState st = traj.at(path.length());
  const Vec2 centre(-d.ctr, spec.approach);
  const Unit& u = v.units[0];
  const Vec2 right = -left_normal(st.theta[0]), ahead = unit(st.theta[0]);
  const Vec2 wheel = st.front[0] + 0.5 * u.track * right;
  const Vec2 corner = st.front[0] + u.front_overhang * ahead + 0.5 * u.width * right;
  CHECK((wheel - centre).norm() == Approx(d.outer_wheel_radius).margin(1e-7));
  CHECK(
      (corner - centre).norm() ==
      Approx(steady_radius(u, d.ctr, u.wheelbase + u.front_overhang, 0.5 * u.width)).margin(1e-7));
  CHECK(st.steer() == Approx(steer_for_ctr(u, d.ctr)).margin(1e-7));
}

TEST_CASE("geom.design_turn.exit_runs_until_settled") {
  // The exit ends where the last unit comes within 1 degree of the exit heading. Oracle: an
  // independent RK4 integration of the same chain (pure Python, step 0.02 ft, headings checked
  // every step) gave P 38.2 ft and WB-67 227.6 ft (its resolution: 0.02 ft of travel).
  struct Case {
    Vehicle v;
    double ctr_ft, exit_ft;
  };
  for (const Case& c : {Case{car(), 21.0, 38.2}, Case{wb67(), 41.0, 227.6}}) {
    INFO(c.v.name);
    DesignTurnSpec spec;
    spec.ctr = c.ctr_ft * ft;
    spec.angle = pi;
    spec.approach = 80 * ft;
    const DesignTurn d = resolve_design_turn(c.v, spec);
    CHECK(d.exit_rule == ExitRule::settled);
    CHECK(d.exit / ft == Approx(c.exit_ft).margin(0.06));
    const Path path = design_turn_path(d);
    const Trajectory traj = solve(c.v, path);
    const double exit_heading = pi / 2 + pi;
    auto worst = [&](double s) {
      double w = 0;
      for (double th : traj.at(s).theta)
        w = std::max(w, std::abs(std::remainder(th - exit_heading, 2 * pi)));
      return w;
    };
    CHECK(worst(path.length()) <= rad(kExitSettleDeg) + 1e-9);
    CHECK(worst(path.length() - 1e-3) > rad(kExitSettleDeg));
  }
}

TEST_CASE("geom.design_turn.grown_exit_is_the_50_chain_exit") {
  // The exit search solves 6 and, if need be, 50 chains of exit (design_turn.cpp) instead of 50
  // at once. Oracle: the one-shot search written out here (solve 50 chains, scan back from the end
  // at 0.05 m, bisect to 1 um); the two must agree to the bit, for short and long chains, left
  // and right, a 90 and a 180 degree turn, and a car-trailer chain with a hitch offset.
  Vehicle car_trailer = car();
  car_trailer.name = "P-T";
  car_trailer.units[0].hitch = -4.0 * ft;
  car_trailer.units.push_back(make_unit(12.0, 6.0, 7.5, 2.0, 16.0));
  struct Case {
    Vehicle v;
    double ctr_ft, angle;
    bool left;
  };
  for (const Case& c : {Case{car(), 21.0, pi, true}, Case{wb67(), 41.0, pi, true},
                        Case{wb67(), 45.0, pi / 2, false}, Case{car_trailer, 24.0, pi, true}}) {
    INFO(c.v.name << " " << c.angle);
    DesignTurnSpec spec;
    spec.ctr = c.ctr_ft * ft;
    spec.angle = c.angle;
    spec.left = c.left;
    spec.approach = 80 * ft;
    const DesignTurn d = resolve_design_turn(c.v, spec);
    double chain = 0;
    for (const Unit& u : c.v.units) chain += u.wheelbase + std::abs(u.hitch);
    DesignTurn full = d;
    full.exit = 50 * chain;
    const Path path = design_turn_path(full);
    const Trajectory traj = solve(c.v, path);
    const double heading = pi / 2 + (c.left ? 1 : -1) * c.angle;
    auto unsettled = [&](double s) {
      for (double th : traj.at(s).theta)
        if (std::abs(std::remainder(th - heading, 2 * pi)) > rad(kExitSettleDeg)) return true;
      return false;
    };
    const double s0 = path.segment_start(2);
    double hi = path.length();
    REQUIRE_FALSE(unsettled(hi));
    while (hi - 0.05 > s0 && !unsettled(hi - 0.05)) hi -= 0.05;
    double lo = std::max(s0, hi - 0.05);
    double want = 0;
    if (unsettled(lo)) {
      while (hi - lo > 1e-6) {
        const double mid = 0.5 * (lo + hi);
        (unsettled(mid) ? lo : hi) = mid;
      }
      want = hi - s0;
    }
    CHECK(want > 0);
    CHECK(d.exit == want);
  }
}

// compose.figures_sayers: the Sayers 1986 figures draw what the solver computes — held against
// Sayers' own numerical method, the steady-state Pythagoras of eqs. (1)-(3), the rolling
// condition, and the values the paper prints.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "offtrack/compose/figures.hpp"
#include "offtrack/compose/figures_sayers.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/steady.hpp"
#include "offtrack/io/vehicle_file.hpp"

using namespace offtrack;
using namespace offtrack::compose;

namespace {

constexpr double ft = 0.3048;

const geom::Vehicle& table1() {
  static const io::VehicleFile v =
      io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/sayers-table1.toml");
  return v.vehicle;
}

}  // namespace

TEST_CASE("compose.figures_sayers.catalogue_entries_and_bad_parameters") {
  FigureInputs in;
  in.vehicle = &table1();
  for (const char* n :
       {"sayers-2", "sayers-3", "sayers-4", "sayers-11", "sayers-13", "sayers-13-offtracking"}) {
    const FigureDef* def = find_figure(n);
    REQUIRE(def != nullptr);
    CHECK(def->vehicle == "sayers-table1");
    CHECK_THROWS_AS(make_figure(*def, {}, {}), std::invalid_argument);  // no vehicle
  }
  // Eq. (3) has no solution at 41 ft for this vehicle: Fig. 4 refuses it and says why.
  CHECK_THROWS_WITH(make_figure(*find_figure("sayers-4"), {{"R", 41}}, in),
                    Catch::Contains("eq. (3)"));
  CHECK_THROWS_AS(make_figure(*find_figure("sayers-13"), {{"turn", 10}}, in),
                  std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("sayers-13-offtracking"), {{"R", 10}}, in),
                  std::invalid_argument);
  CHECK_THROWS_AS(make_figure(*find_figure("sayers-3"), {{"laps", 1.5}}, in),
                  std::invalid_argument);
}

TEST_CASE("compose.figures_sayers.fig11_traces_agree_with_sayers_method_and_the_paper") {
  const geom::Vehicle& v = table1();
  const double R = 41 * ft, approach = 60 * ft, exit = 40 * ft;
  // Sayers' own method (eqs. 10-23, heading from the chord: sayers.hpp) at his 1-ft step and at
  // a tenth of it: second order in the step away from axle reversals (none in these turns), so
  // its distance from the adaptive solution (tolerance 1e-8 m) shrinks ~100x (first order: 10x).
  auto worst_at = [&](double step) {
    geom::SolveOptions so;
    so.method = geom::Method::sayers;
    so.step = step;
    double worst = 0;
    for (double turn_deg : {90.0, 180.0, 270.0, 360.0}) {
      const double turn = geom::rad(turn_deg);
      const SayersTurnTraces t = sayers_turn_traces(v, approach, R, turn, exit, 300);
      REQUIRE(t.s.size() == 301);
      const geom::Trajectory ts = geom::solve(v, sayers_turn_path(approach, R, turn, exit), so);
      for (std::size_t i = 0; i < t.s.size(); ++i) {
        const geom::VehicleState st = ts.at(t.s[i]);
        worst = std::max(
            worst, (geom::unit_point(st, 1, 0, -0.5 * v.units[1].track) - t.rear_wheels[i]).norm());
        worst = std::max(worst, (geom::body_corners(v, st, 0)[0] - t.front_corner[i]).norm());
        // The 4-ft path is 4 ft from the input path.
        CHECK((t.left_path[i] - t.lead[i]).norm() == Approx(4 * ft).epsilon(1e-12));
      }
      // The exit straights leave in four directions: the right arc about (R, 0) ends at
      // (R - R cos turn, R sin turn), heading pi/2 - turn.
      const geom::Vec2 end(R - R * std::cos(turn) + exit * std::sin(turn),
                           R * std::sin(turn) + exit * std::cos(turn));
      CHECK((t.lead.back() - end).norm() < 1e-9);
    }
    return worst;
  };
  const double at_1ft = worst_at(ft), at_tenth = worst_at(0.1 * ft);
  INFO("worst |adaptive - Sayers' method|: " << at_1ft << " m at 1 ft, " << at_tenth
                                             << " m at 0.1 ft");
  CHECK(at_tenth < 1e-3);
  CHECK(at_1ft / at_tenth > 30);
  CHECK(at_1ft / at_tenth < 200);
  // Printed in the paper: "Equation 3 (the SAE formula) has no solution for this vehicle" at
  // 41 ft, and the caption's "45 ft to the outside front wheel", the nominal 41 + 4 ft (half the
  // 8-ft width). The left front wheel centre sits 4 ft out along the front axle, perpendicular to
  // the tractor's axis and so turned from the radius by the steer angle: its radius is a little
  // less, measured 44.65 ft on the solved state at the end of the 360-degree arc.
  CHECK_FALSE(geom::steady_state(v, R).feasible);
  const geom::Trajectory t360 = geom::solve(v, sayers_turn_path(approach, R, 2 * geom::pi, 0));
  const geom::VehicleState end = t360.at(t360.length());
  const geom::Vec2 wheel = geom::unit_point(end, 0, v.units[0].wheelbase, 4 * ft);
  INFO("outside front wheel radius " << (wheel - geom::Vec2(R, 0)).norm() / ft << " ft");
  CHECK((wheel - geom::Vec2(R, 0)).norm() / ft == Approx(45).margin(0.5));
}

TEST_CASE("compose.figures_sayers.fig13_marks_the_interval_where_the_trailer_axle_runs_backwards") {
  const geom::Vehicle& v = table1();
  const double R = 41 * ft, approach = 60 * ft, turn = geom::rad(1080);
  const SayersOfftracking o = sayers_offtracking(v, approach, R, turn, 600);
  REQUIRE(o.pushed.size() == 1);
  const geom::Event& e = o.pushed[0];
  CHECK(e.unit == 1);
  // "Shortly after 360 degrees ... the trailer is actually being pushed backwards".
  const double begin_deg = geom::deg(e.s_begin / R);
  INFO("pushed from " << begin_deg << " to " << geom::deg(e.s_end / R) << " degrees");
  CHECK(begin_deg > 360);
  CHECK(begin_deg < 480);
  // Independent oracle: the forward speed of the semitrailer's rear axle (central differences of
  // the solved positions along its heading) is negative inside the interval, positive outside.
  const geom::Trajectory t = geom::solve(v, sayers_turn_path(approach, R, turn, 0));
  auto forward_speed = [&](double d) {
    const double h = 1e-4, s = approach + d;
    const geom::VehicleState a = t.at(s - h), b = t.at(s + h), c = t.at(s);
    const geom::Vec2 dir(std::cos(c.theta[1]), std::sin(c.theta[1]));
    return (b.rear[1] - a.rear[1]).dot(dir) / (2 * h);
  };
  const double margin = 0.02;  // metres of front-axle travel
  CHECK(forward_speed(e.s_begin - margin) > 0);
  CHECK(forward_speed(e.s_begin + margin) < 0);
  CHECK(forward_speed(0.5 * (e.s_begin + e.s_end)) < 0);
  CHECK(forward_speed(e.s_end - margin) < 0);
  CHECK(forward_speed(e.s_end + margin) > 0);
  // The plotted offtracking is the solver's: radius minus the axle's distance from the centre.
  for (std::size_t i = 0; i < o.distance.size(); i += 50) {
    const geom::VehicleState st = t.at(approach + o.distance[i]);
    CHECK(o.offtracking[i] == Approx(R - (st.rear[1] - geom::Vec2(R, 0)).norm()).margin(1e-12));
  }
}

TEST_CASE("compose.figures_sayers.figs3_4_configurations_are_the_steady_radii_of_eqs1_3") {
  const geom::Vehicle& full = table1();
  const geom::Vehicle tractor{"tractor", "", {full.units[0]}};
  const double R3 = 41 * ft;
  const geom::VehicleState s3 = sayers_steady_configuration(tractor, R3, 6);
  const geom::SteadyState e3 = geom::steady_state(tractor, R3);
  CHECK(s3.front[0].norm() == Approx(R3).margin(1e-9));
  CHECK(s3.rear[0].norm() == Approx(e3.axle_radii[0]).margin(1e-6));
  const double R4 = 60 * ft;
  const geom::VehicleState s4 = sayers_steady_configuration(full, R4, 12);
  const geom::SteadyState e4 = geom::steady_state(full, R4);
  REQUIRE(e4.feasible);
  CHECK(s4.rear[0].norm() == Approx(e4.axle_radii[0]).margin(1e-6));
  CHECK(s4.front[1].norm() == Approx(e4.hitch_radii[0]).margin(1e-6));
  CHECK(s4.rear[1].norm() == Approx(e4.axle_radii[1]).margin(1e-6));
  // The right angles the figures mark: each body is tangent to its rear axle's circle.
  for (std::size_t j = 0; j < 2; ++j) {
    const geom::Vec2 body = s4.front[j] - s4.rear[j];
    CHECK(std::abs(body.normalized().dot(s4.rear[j].normalized())) < 1e-6);
  }
}

TEST_CASE("compose.figures_sayers.fig13_plan_pushed_stretches_of_axle_centre_and_wheels") {
  const geom::Vehicle& v = table1();
  const double R = 41 * ft, approach = 60 * ft, turn = geom::rad(1080);
  const SayersFig13Traces f = sayers_fig13_traces(v, approach, R, turn, 720);
  REQUIRE(f.distance.size() == 721);
  // The axle centre's stretch is the solver's pushed_backwards event (a different detector).
  const SayersOfftracking o = sayers_offtracking(v, approach, R, turn, 60);
  REQUIRE(o.pushed.size() == 1);
  REQUIRE(f.axle_pushed.size() == 1);
  CHECK(f.axle_pushed[0].begin == Approx(o.pushed[0].s_begin).margin(1e-5));
  CHECK(f.axle_pushed[0].end == Approx(o.pushed[0].s_end).margin(1e-5));
  REQUIRE(f.inner_pushed.size() == 1);
  REQUIRE(f.outer_pushed.size() == 1);
  auto turned = [&](double d) { return geom::deg(d / R); };
  INFO("axle " << turned(f.axle_pushed[0].begin) << "-" << turned(f.axle_pushed[0].end)
               << ", inner " << turned(f.inner_pushed[0].begin) << "-"
               << turned(f.inner_pushed[0].end) << ", outer " << turned(f.outer_pushed[0].begin)
               << "-" << turned(f.outer_pushed[0].end) << " degrees");
  // "Shortly after 360 degrees" (the inner wheels), and the inner wheels reverse first.
  CHECK(turned(f.inner_pushed[0].begin) > 360);
  CHECK(turned(f.inner_pushed[0].begin) < turned(f.axle_pushed[0].begin));
  CHECK(turned(f.axle_pushed[0].begin) < turned(f.outer_pushed[0].begin));
  // Independent oracle for the wheels: the forward speed of the point (0, y) of the semitrailer
  // is v - y w, v its axle's forward speed and w = d theta / ds (rigid body), from differences of
  // the solved axle and heading (not of the wheel points).
  const geom::Trajectory t = geom::solve(v, sayers_turn_path(approach, R, turn, 0));
  const double half = 0.5 * v.units[1].track;
  auto speed = [&](double d, double y) {
    const double h = 1e-4, s = approach + d;
    const geom::VehicleState a = t.at(s - h), b = t.at(s + h), c = t.at(s);
    const geom::Vec2 dir(std::cos(c.theta[1]), std::sin(c.theta[1]));
    const double vel = (b.rear[1] - a.rear[1]).dot(dir) / (2 * h);
    const double w = (b.theta[1] - a.theta[1]) / (2 * h);
    return vel - y * w;
  };
  const double margin = 0.01;  // metres of front-axle travel
  for (const auto& [st, y] :
       {std::pair{f.inner_pushed[0], -half}, std::pair{f.outer_pushed[0], half},
        std::pair{f.axle_pushed[0], 0.0}}) {
    CHECK(speed(st.begin - margin, y) > 0);
    CHECK(speed(st.begin + margin, y) < 0);
    CHECK(speed(0.5 * (st.begin + st.end), y) < 0);
    CHECK(speed(st.end - margin, y) < 0);
    CHECK(speed(st.end + margin, y) > 0);
  }
  // The traces: the front axle on its circle, the wheels a half track either side of the axle.
  for (std::size_t i = 0; i < f.distance.size(); i += 60) {
    CHECK((f.lead[i] - geom::Vec2(R, 0)).norm() == Approx(R).margin(1e-9));
    CHECK((f.inner[i] - f.axle[i]).norm() == Approx(half).margin(1e-12));
    CHECK((f.outer[i] - f.axle[i]).norm() == Approx(half).margin(1e-12));
  }
}

// geom.work: segments that vanish against the arc length, the work estimates against the actual
// counts, and the caps stopping a runaway (issue 11).
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/adaptive.hpp"
#include "offtrack/geom/solve/piecewise_model.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/swept/clearance.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "vehicles.hpp"

using namespace offtrack;
using geom::make_arc;
using geom::make_spiral;
using geom::make_straight;

namespace {

geom::Path turn_path() {
  return geom::Path({{0, 0}, geom::pi / 2},
                    {make_straight(6), make_arc(12.5, geom::pi / 2, false), make_straight(20)});
}

/// The actual integration work (steps x units) of the adaptive solver.
double actual_integration_work(const geom::Vehicle& v, const geom::Path& path, double tolerance) {
  geom::detail::PiecewiseModel model(path, v.size());
  std::vector<double> theta(v.size(), path.start().heading);
  const double tol = geom::detail::heading_tolerance_for(v, tolerance);
  double work = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
    theta = geom::detail::integrate_segment(v, path, i, std::move(theta), tol, model, work);
  return work;
}

}  // namespace

TEST_CASE("geom.work.vanishing_segment_keeps_the_headings") {
  // 1e-300 m after 20 m: s0 + length == s0 in floating point. Was a SIGSEGV (calc_state on a
  // stepper that never stepped, adaptive.cpp:61).
  const geom::Vehicle v = test::sayers_table1();
  const geom::Path plain({{0, 0}, 0}, {make_straight(20), make_arc(12.5, 1.0, true)});
  // An arc of radius 2e-308 and 90 degrees turns the lead point on the spot: a real corner, so
  // only finiteness is checked for it.
  {
    const geom::Path corner(
        {{0, 0}, 0}, {make_straight(20), make_arc(2e-308, geom::pi / 2, true), make_straight(20)});
    const geom::VehicleState e = geom::solve(v, corner).at(corner.length());
    for (double th : e.theta) CHECK(std::isfinite(th));
  }
  for (const geom::Segment& tiny : {make_straight(1e-300), make_arc(41, 1e-300, true),
                                    make_spiral(1e-300, INFINITY, 41, true)}) {
    const geom::Path path({{0, 0}, 0}, {make_straight(20), tiny, make_arc(12.5, 1.0, true)});
    const geom::Trajectory a = geom::solve(v, plain), b = geom::solve(v, path);
    const geom::VehicleState ea = a.at(plain.length()), eb = b.at(path.length());
    for (std::size_t j = 0; j < v.size(); ++j) {
      REQUIRE(std::isfinite(eb.theta[j]));
      CHECK(eb.theta[j] == Approx(ea.theta[j]).margin(1e-9));
    }
  }
}

TEST_CASE("geom.work.integration_estimate_is_within_a_factor_3_above_the_count") {
  struct Case {
    const char* what;
    geom::Vehicle vehicle;
    geom::Path path;
    double tolerance;
  };
  const std::vector<Case> cases{
      {"semitrailer turn", test::sayers_table1(), turn_path(), 1e-8},
      {"semitrailer turn, loose", test::sayers_table1(), turn_path(), 1e-4},
      {"doubles turn", test::sayers_table2(), turn_path(), 1e-8},
      {"short unit, long straight", test::single(0.1),
       geom::Path({{0, 0}, 0}, {make_straight(100)}), 1e-8},
      {"reverse", test::single(6),
       geom::Path({{0, 0}, 0}, {make_straight(10), make_arc(20, 0.5, true, true)}), 1e-8},
      {"spiral", test::sayers_table1(),
       geom::Path({{0, 0}, 0}, {make_spiral(30, INFINITY, 15, true), make_arc(15, 1, true)}), 1e-8},
  };
  for (const Case& c : cases) {
    const double actual = actual_integration_work(c.vehicle, c.path, c.tolerance);
    const double estimate = geom::estimate_integration_work(c.vehicle, c.path, c.tolerance);
    INFO(c.what << ": actual " << actual << ", estimate " << estimate);
    CHECK(estimate >= actual);
    CHECK(estimate <= 3 * actual + 50);  // + a constant: a segment costs a few steps at least
  }
}

TEST_CASE("geom.work.sweep_estimate_is_within_a_factor_3_of_the_count") {
  const geom::Vehicle v = test::sayers_table1();
  for (double tol : {0.005, 0.0005, 0.05}) {
    const geom::Path path = turn_path();
    const geom::Trajectory traj = geom::solve(v, path);
    const double actual =
        static_cast<double>(geom::detail::sample_points(traj, tol).size() * v.size());
    const double estimate = geom::estimate_sweep_work(v, path, tol);
    INFO("tolerance " << tol << ": actual " << actual << ", estimate " << estimate);
    CHECK(estimate >= actual / 3);
    CHECK(estimate <= 3 * actual);
  }
}

TEST_CASE("geom.work.integration_cap_stops_a_runaway") {
  // Reversing a 0.1 m wheelbase round ten turns at the tightest tolerance: over the cap by the
  // estimate; the solver itself stops at its cap (here lowered, to keep the test fast) with
  // WorkLimitError instead of running on.
  const geom::Vehicle v = test::single(0.1);
  const geom::Path path({{0, 0}, 0}, {make_arc(5, 20 * geom::pi, true, true)});
  geom::SolveOptions o;
  o.tolerance = 1e-10;
  CHECK(geom::estimate_integration_work(v, path, o.tolerance) > geom::kMaxIntegrationWork);
  o.max_work = 2000;
  try {
    (void)geom::solve(v, path, o);
    FAIL("no WorkLimitError");
  } catch (const geom::WorkLimitError& e) {
    CHECK_THAT(e.what(), Catch::Contains("more than 2000 integration steps x units (the cap)"));
  }
}

TEST_CASE("geom.work.event_scan_cap") {
  const geom::Vehicle v = test::single(0.1);
  const geom::Path path({{0, 0}, 0}, {make_straight(1e5)});
  CHECK(geom::estimate_event_work(v, path) > geom::kMaxEventWork);
  geom::SolveOptions o;
  CHECK_THROWS_AS(geom::solve(v, path, o), geom::WorkLimitError);
}

TEST_CASE("geom.work.check_work_names_the_cap_and_the_estimate") {
  CHECK_NOTHROW(geom::check_work(10, 100, "samples", "shorten the path"));
  CHECK_THROWS_WITH(geom::check_work(1e7, 1e6, "samples", "shorten the path"),
                    "the job needs about 1e+07 samples, over the cap of 1e+06 (shorten the path)");
}

TEST_CASE("geom.work.obstacle_estimate_counts_the_flattened_vertices") {
  // Issue 25: the plan check's obstacle work is the vertex count of flatten(); the estimate must
  // match it (the count of chords per arc is the same formula, so equal up to the rounding of
  // ceil at an exact integer), for straight pieces, small and large bulges, both signs, closed
  // circles of radii from 1 m to 4e7 m and an open polyline.
  std::vector<geom::Obstacle> cases;
  for (double r : {1.0, 50.0, 1e4, 4e7}) {
    geom::Obstacle circle;
    circle.points = {{r, 0}, {-r, 0}};
    circle.bulges = {1.0, 1.0};
    circle.closed = true;
    cases.push_back(circle);
  }
  geom::Obstacle poly;
  poly.points = {{0, 0}, {10, 0}, {10, 10}, {0, 30}, {-5, 2}};
  poly.bulges = {0.0, 0.3, -2.5, 1e-3, 0.0};
  cases.push_back(poly);
  for (const geom::Obstacle& o : cases) {
    const double actual = static_cast<double>(geom::flatten(o, 0.001).size());
    const double estimate = geom::estimate_obstacle_work({o}, 0.001);
    INFO("vertices " << actual << ", estimate " << estimate);
    CHECK(estimate >= actual);
    CHECK(estimate <= actual + 2.0 * static_cast<double>(o.points.size()));
  }
  // The circle of radius 4e7 m: ~pi sqrt(r / 2 mm) = 4.4e5 chords (the closed form of the count).
  const double big = geom::estimate_obstacle_work({cases[3]}, 0.001);
  CHECK(big == Approx(geom::pi * std::sqrt(4e7 / 0.002)).epsilon(1e-3));
}

// Steady-state radii: Sayers 1986 eqs. (1)-(3), and the transient solution settling onto them.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/steady.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

TEST_CASE("geom.steady.repeated_pythagoras_with_hitch_offsets") {
  const Vehicle v = sayers_table1();
  const double R = 60 * ft;
  const SteadyState st = steady_state(v, R);
  REQUIRE(st.feasible);
  const double L1 = 17.5 * ft, l1 = 2.1 * ft, L2 = 40 * ft;
  CHECK(st.axle_radii[0] == Approx(std::sqrt(R * R - L1 * L1)).epsilon(1e-15));             // (1)
  CHECK(st.hitch_radii[0] == Approx(std::sqrt(R * R - L1 * L1 + l1 * l1)).epsilon(1e-15));  // (2)
  CHECK(st.axle_radii[1] ==
        Approx(std::sqrt(R * R - L1 * L1 + l1 * l1 - L2 * L2)).epsilon(1e-15));  // (3)
  CHECK(st.offtracking == Approx(R - st.axle_radii[1]).epsilon(1e-15));
}

TEST_CASE("geom.steady.the_paper_s_16_5_37_ft_tractor_semitrailer_has_zero_radius_at_40_5_ft") {
  // Sayers 1986: "Equation 3 will give a zero radius for the rearmost axle when R_in = 40.5 ft;
  // for any shorter radius the trailer is forced backward". sqrt(16.5^2 + 37^2) = 40.512 ft.
  Vehicle v{"60-ft",
            "Sayers 1986 text",
            {simple_unit("tractor", 16.5 * ft), simple_unit("trailer", 37 * ft)}};
  const double critical = std::sqrt(16.5 * 16.5 + 37.0 * 37.0) * ft;
  CHECK(critical / ft == Approx(40.5).margin(0.05));
  const SteadyState at = steady_state(v, critical * (1 + 1e-12));
  REQUIRE(at.feasible);
  CHECK(at.axle_radii[1] < 1e-4);
  const SteadyState below = steady_state(v, 40.4 * ft);
  CHECK_FALSE(below.feasible);
  REQUIRE(below.failing_unit);
  CHECK(*below.failing_unit == 1);
  CHECK_THAT(below.reason, Catch::Contains("unit 2") && Catch::Contains("trailer"));
  CHECK_THROWS_WITH(steady_state(v, -1), Catch::Contains("positive"));
}

TEST_CASE("geom.steady.many_laps_settle_exactly_at_the_steady_radii") {
  for (const Vehicle& v : {sayers_table1(), sayers_table2()}) {
    const double R = 70 * ft;
    const SteadyState st = steady_state(v, R);
    REQUIRE(st.feasible);
    // Lead point on a circle about the origin, 12 laps.
    const Path p({{R, 0}, pi / 2}, {make_arc(R, 12 * 2 * pi, true)});
    SolveOptions o;
    o.tolerance = 1e-10;
    const Trajectory t = solve(v, p, o);
    const VehicleState end = t.at(t.length());
    INFO(v.name);
    for (std::size_t j = 0; j < v.size(); ++j) {
      CHECK(end.rear[j].norm() == Approx(st.axle_radii[j]).margin(1e-8));
      if (j + 1 < v.size())
        CHECK(end.front[j + 1].norm() == Approx(st.hitch_radii[j]).margin(1e-8));
    }
  }
}

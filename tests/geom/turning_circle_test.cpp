// Turning-circle specifications (geom/path/turning_circle.hpp) against a simulated steady turn:
// the radii and the inner wheel's angle are measured on the integrated chain, then solved back.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/path/turning_circle.hpp"
#include "offtrack/geom/solve/solve.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

/// A single-unit truck of the AASHTO metric SU's outline: WB 6.1, width 2.4, length 9.2, front
/// overhang 1.2 m; track = width.
Unit su_like() {
  Unit u;
  u.name = "truck";
  u.wheelbase = 6.1;
  u.width = 2.4;
  u.track = 2.4;
  u.front_overhang = 1.2;
  u.length = 9.2;
  return u;
}

}  // namespace

TEST_CASE("geom.turning_circle.solves_back_the_ctr_of_a_simulated_turn") {
  for (const double ctr : {9.0, 12.0, 20.0}) {
    for (double overhang : {1.2, -0.5}) {  // -0.5: the rear corner is the outermost point
      Unit u = su_like();
      u.front_overhang = overhang;
      if (overhang < 0) u.length = 12.0;
      const Vehicle v{"su", "test", {u}};
      const Path p({{ctr, 0}, pi / 2}, {make_arc(ctr, 8 * 2 * pi, true)});
      SolveOptions o;
      o.tolerance = 1e-10;
      const Trajectory t = solve(v, p, o);
      const VehicleState st = t.at(t.length());  // settled, about the origin, turning left
      const double ht = 0.5 * u.track;
      const double wheel = unit_point(st, 0, u.wheelbase, -ht).norm();
      double wall = 0;
      for (const Vec2& c : body_corners(v, st, 0)) wall = std::max(wall, c.norm());
      const Vec2 inner = unit_point(st, 0, u.wheelbase, ht);
      // No slip: the inner front wheel rolls along the circle through it, perpendicular to O -> P.
      const double cramp = wrap_pi(std::atan2(inner.y(), inner.x()) + pi / 2 - st.theta[0]);
      INFO("ctr " << ctr << ", front overhang " << overhang);
      CHECK(ctr_for_kerb_to_kerb(u, 2 * wheel) == Approx(ctr).margin(1e-7));
      CHECK(ctr_for_wall_to_wall(u, 2 * wall) == Approx(ctr).margin(1e-7));
      CHECK(wall_to_wall_for_ctr(u, ctr) == Approx(2 * wall).margin(1e-7));
      CHECK(ctr_for_cramp_angle(u, cramp) == Approx(ctr).margin(1e-7));
    }
  }
}

TEST_CASE("geom.turning_circle.circles_smaller_than_the_vehicle_allows_are_refused") {
  const Unit u = su_like();
  CHECK_THROWS_WITH(ctr_for_kerb_to_kerb(u, 12.0), Catch::Contains("smaller than the vehicle"));
  CHECK_THROWS_WITH(ctr_for_wall_to_wall(u, 14.0), Catch::Contains("smaller than the vehicle"));
  CHECK_THROWS_WITH(ctr_for_cramp_angle(u, 0.0), Catch::Contains("(0, 90)"));
  Unit steered = u;
  steered.steer.mode = SteerMode::rear;
  steered.steer.gain = 0.2;
  CHECK_THROWS_WITH(ctr_for_kerb_to_kerb(steered, 30.0), Catch::Contains("steered"));
}

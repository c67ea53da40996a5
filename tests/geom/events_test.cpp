// Events: steering lock, articulation limit (jackknife), a unit pushed backwards.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {
std::vector<Event> of_kind(const Trajectory& t, EventKind k) {
  std::vector<Event> out;
  for (const Event& e : t.events)
    if (e.kind == k) out.push_back(e);
  return out;
}
}  // namespace

TEST_CASE("geom.events.steering_lock_exceeded_is_reported_not_refused") {
  Vehicle car = single(3.0);
  car.units[0].max_steer = rad(30);
  // Steady steer on radius R is asin(L/R) = 30 deg at R = 6 m: a 5 m radius needs ~37 deg.
  const Path p({{0, 0}, 0}, {make_straight(5), make_arc(5, pi, true), make_straight(10)});
  const Trajectory t = solve(car, p);
  const auto lock = of_kind(t, EventKind::steering_lock);
  REQUIRE(lock.size() == 1);
  CHECK(lock[0].s_begin > 5.0);
  CHECK(lock[0].s_end < p.length());
  CHECK(deg(lock[0].peak) > 30);
  CHECK(deg(lock[0].peak) < deg(std::asin(3.0 / 5.0)) + 1e-6);
  // The boundary is where |steer| crosses the lock, to the stated resolution.
  CHECK(std::abs(t.at(lock[0].s_begin).steer()) == Approx(rad(30)).margin(1e-6));
  CHECK_THAT(describe(lock[0], car), Catch::Contains("steering lock"));
}

TEST_CASE("geom.events.sayers_fig_13_the_trailer_is_pushed_backwards_after_about_360_degrees") {
  // Table 1 tractor-semitrailer on a 41-ft radius turn continued for 1080 degrees.
  Vehicle v = sayers_table1();
  v.units[0].max_articulation = rad(90);
  const double R = 41 * ft;
  const Path p({{0, 0}, pi / 2}, {make_straight(60 * ft), make_arc(R, 6 * pi, false)});
  const Trajectory t = solve(v, p);
  const auto pushed = of_kind(t, EventKind::pushed_backwards);
  REQUIRE_FALSE(pushed.empty());
  CHECK(pushed[0].unit == 1);
  const double turned_deg = deg((pushed[0].s_begin - 60 * ft) / R);
  // "Shortly after 360 degrees, the rear wheels of the trailer have tracked so far inboard that
  // the trailer is actually being pushed backwards".
  CHECK(turned_deg > 300);
  CHECK(turned_deg < 480);
  const auto jack = of_kind(t, EventKind::articulation_limit);
  REQUIRE_FALSE(jack.empty());
  CHECK(jack[0].unit == 0);
  // The articulation goes clear to 180 degrees, as Sayers notes.
  double most = 0;
  for (double s = 0; s < t.length(); s += 0.1)
    most = std::max(most, std::abs(t.at(s).articulation(0)));
  CHECK(deg(most) > 179);
}

TEST_CASE("geom.events.a_gentle_turn_has_none") {
  Vehicle v = sayers_table1();
  v.units[0].max_steer = rad(45);
  v.units[0].max_articulation = rad(90);
  const Path p({{0, 0}, 0}, {make_straight(10), make_arc(30, pi / 2, true), make_straight(20)});
  CHECK(solve(v, p).events.empty());
}

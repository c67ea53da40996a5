// Steered rear axles (geom/vehicle/kinematics.hpp, geom/theory/steady.hpp): the steady circles of
// each mode in closed form against many laps of the integrated chain, the transient against an
// independent fixed-step integration, and a steered axle at zero gain against today's results.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/geom/theory/steady.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

AxleSteer command_steer(double k) {
  AxleSteer s;
  s.mode = SteerMode::command;
  s.gain = k;
  return s;
}

AxleSteer rear_steer(double r) {
  AxleSteer s;
  s.mode = SteerMode::rear;
  s.gain = r;
  return s;
}

AxleSteer castor(double at, double lock_deg) {
  AxleSteer s;
  s.mode = SteerMode::self;
  s.at = at;
  s.lock = rad(lock_deg);
  return s;
}

Vehicle with_steer(Vehicle v, std::size_t j, AxleSteer s) {
  v.units[j].steer = s;
  return v;
}

/// Many laps on a circle of radius R about the origin: the settled state.
VehicleState settled(const Vehicle& v, double R, double laps = 12) {
  const Path p({{R, 0}, pi / 2}, {make_arc(R, laps * 2 * pi, true)});
  SolveOptions o;
  o.tolerance = 1e-10;
  const Trajectory t = solve(v, p, o);
  return t.at(t.length());
}

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The oracle's own rolling constraint in world vectors (not the along/across form of
/// kinematics.cpp): unit j's rear axle R = F - L e rolls along u = e(theta + phi), so
/// cross(u, v_F - L theta' n) = 0, theta' = cross(u, v_F) / (L cross(u, n)). Command and rear
/// modes only (phi from the state); returns the heading rates.
std::vector<double> oracle_rates(const Vehicle& v, const PathPoint& lead,
                                 const std::vector<double>& th) {
  std::vector<double> rate(v.size());
  Vec2 vf = lead.direction * unit(lead.heading);
  double ahead = lead.heading;
  for (std::size_t j = 0; j < v.size(); ++j) {
    const Unit& un = v.units[j];
    double phi = 0;
    if (un.steer.mode == SteerMode::rear || un.steer.mode == SteerMode::command)
      phi = -un.steer.gain * wrap_pi(ahead - th[j]);
    const Vec2 n = left_normal(th[j]), u = unit(th[j] + phi);
    rate[j] = cross(u, vf) / (un.wheelbase * cross(u, n));
    const Vec2 vr = vf - un.wheelbase * rate[j] * n;
    vf = vr + un.hitch * rate[j] * n;
    ahead = th[j];
  }
  return rate;
}

}  // namespace

TEST_CASE("geom.steered_axle.zero_gain_reproduces_the_fixed_axle_bit_for_bit") {
  const Path p({{0, 0}, 0}, {make_straight(10), make_arc(15, pi / 2, true), make_straight(20)});
  SolveOptions o;
  const Vehicle fixed = sayers_table2();
  for (const Vehicle& steered :
       {with_steer(fixed, 1, command_steer(0.0)), with_steer(fixed, 0, rear_steer(0.0)),
        with_steer(fixed, 3, castor(7.5 * ft, 80.0))}) {
    const Trajectory a = solve(fixed, p, o), b = solve(steered, p, o);
    for (int i = 0; i <= 400; ++i) {
      const double s = a.length() * i / 400;
      const VehicleState sa = a.at(s), sb = b.at(s);
      for (std::size_t j = 0; j < fixed.size(); ++j) {
        REQUIRE(sa.theta[j] == sb.theta[j]);
        REQUIRE(sa.rear[j].x() == sb.rear[j].x());
        REQUIRE(sa.rear[j].y() == sb.rear[j].y());
      }
    }
    const SweptPath wa = sweep(a), wb = sweep(b);
    CHECK(wa.area == wb.area);
    CHECK(wa.samples == wb.samples);
  }
}

TEST_CASE("geom.steered_axle.rear_steer_at_ratio_one_has_no_offtracking") {
  // (S1) with r = 1: R sin(2 psi) = L cos(psi), sin psi = L / (2 R); the rear axle runs on the
  // front axle's circle.
  const double L = 6.0, R = 12.0;
  AxleSteer locked = rear_steer(1.0);
  locked.lock = rad(45);  // r = 1 needs a lock: unlocked, a 90-degree steer would be singular
  const Vehicle v = with_steer(single(L), 0, locked);
  const SteadyState st = steady_state(v, R);
  REQUIRE(st.feasible);
  CHECK(st.axle_radii[0] == Approx(R).epsilon(1e-14));
  CHECK(-st.axle_steer[0] == Approx(std::asin(L / (2 * R))).epsilon(1e-13));
  const VehicleState end = settled(v, R);
  CHECK(end.rear[0].norm() == Approx(R).margin(1e-8));
  CHECK_THROWS_WITH(validate(with_steer(single(L), 0, rear_steer(1.0))),
                    Catch::Contains("singular"));
}

TEST_CASE("geom.steered_axle.each_mode_settles_at_its_steady_circle") {
  const double R = 70 * ft;
  struct Case {
    const char* what;
    Vehicle v;
  };
  const Vehicle t1 = sayers_table1();
  AxleSteer k_locked = command_steer(0.8);
  k_locked.lock = rad(20);
  const std::vector<Case> cases = {
      {"rear r = 0.3", with_steer(single(6.0), 0, rear_steer(0.3))},
      {"rear r = -0.2", with_steer(single(6.0), 0, rear_steer(-0.2))},
      {"command k = 0.4", with_steer(t1, 1, command_steer(0.4))},
      {"command k = 0.8, lock 20", with_steer(t1, 1, k_locked)},
      {"command k = 0.3 on doubles",
       with_steer(with_steer(sayers_table2(), 1, command_steer(0.3)), 3, command_steer(0.3))},
      // A castor 1.5 m behind the semitrailer's axle wants about -5.1 deg at this radius: a
      // 1-degree lock holds it rigid, a 30-degree one lets it follow freely.
      {"self, locked at 1 deg", with_steer(t1, 1, castor(40 * ft + 1.5, 1.0))},
      {"self, free at 30 deg", with_steer(t1, 1, castor(40 * ft + 1.5, 30.0))},
      {"self, ahead of the axle, locked", with_steer(t1, 1, castor(40 * ft - 3.0, 2.0))},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const SteadyState st = steady_state(c.v, R);
    REQUIRE(st.feasible);
    const VehicleState end = settled(c.v, R);
    for (std::size_t j = 0; j < c.v.size(); ++j) {
      CHECK(end.rear[j].norm() == Approx(st.axle_radii[j]).margin(1e-7));
      if (j + 1 < c.v.size())
        CHECK(end.front[j + 1].norm() == Approx(st.hitch_radii[j]).margin(1e-7));
    }
  }
  // The castor really locks (and cuts the semitrailer's offtracking against the fixed axle).
  const SteadyState fixed = steady_state(t1, R);
  const SteadyState locked = steady_state(with_steer(t1, 1, castor(40 * ft + 1.5, 1.0)), R);
  CHECK(std::abs(locked.axle_steer[1]) == Approx(rad(1.0)).epsilon(1e-15));
  CHECK(locked.axle_radii[1] != Approx(fixed.axle_radii[1]).margin(1e-3));
  const SteadyState cmd = steady_state(with_steer(t1, 1, command_steer(0.4)), R);
  CHECK(cmd.axle_radii[1] > fixed.axle_radii[1] + 0.5);  // command steering cuts offtracking
}

TEST_CASE("geom.steered_axle.transient_matches_an_independent_fixed_step_integration") {
  // Tractor-semitrailer, command-steered trailer, and a rear-steered single unit, entering a
  // 90-degree arc straight: the solver against classical RK4 on oracle_rates (h = 1 mm).
  const double R = 15.0;
  for (const Vehicle& v : {with_steer(sayers_table1(), 1, command_steer(0.45)),
                           with_steer(single(6.0), 0, rear_steer(0.35))}) {
    INFO(v.name);
    const Path p({{0, 0}, 0}, {make_arc(R, pi / 2, true)});
    SolveOptions o;
    o.tolerance = 1e-10;
    const Trajectory t = solve(v, p, o);
    const std::size_t n = v.size();
    std::vector<double> th(n, 0.0);
    const int steps = 30000;
    const double h = p.length() / steps;
    auto f = [&](double s, const std::vector<double>& x) { return oracle_rates(v, p.at(s), x); };
    for (int i = 0; i < steps; ++i) {
      const double s = h * i;
      std::vector<double> k1 = f(s, th), x(n);
      for (std::size_t j = 0; j < n; ++j) x[j] = th[j] + 0.5 * h * k1[j];
      std::vector<double> k2 = f(s + 0.5 * h, x);
      for (std::size_t j = 0; j < n; ++j) x[j] = th[j] + 0.5 * h * k2[j];
      std::vector<double> k3 = f(s + 0.5 * h, x);
      for (std::size_t j = 0; j < n; ++j) x[j] = th[j] + h * k3[j];
      std::vector<double> k4 = f(s + h, x);
      for (std::size_t j = 0; j < n; ++j) th[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
      if ((i + 1) % 5000 == 0) {
        const VehicleState st = t.at(h * (i + 1));
        for (std::size_t j = 0; j < n; ++j) CHECK(st.theta[j] == Approx(th[j]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("geom.steered_axle.bad_axles_are_refused_with_the_reason") {
  const Vehicle t1 = sayers_table1();
  CHECK_THROWS_WITH(validate(with_steer(t1, 0, command_steer(0.2))),
                    Catch::Contains("first unit has none"));
  CHECK_THROWS_WITH(validate(with_steer(t1, 1, rear_steer(0.2))),
                    Catch::Contains("first unit only"));
  CHECK_THROWS_WITH(validate(with_steer(t1, 1, command_steer(0.6))), Catch::Contains("singular"));
  AxleSteer no_lock = castor(13.0, 10);
  no_lock.lock.reset();
  CHECK_THROWS_WITH(validate(with_steer(t1, 1, no_lock)), Catch::Contains("needs its lock"));
  CHECK_THROWS_WITH(validate(with_steer(t1, 0, castor(0.0, 10))),
                    Catch::Contains("steered front axle"));
  CHECK_NOTHROW(validate(with_steer(t1, 1, command_steer(0.49))));
}

TEST_CASE("geom.steered_axle.sayers_and_exact_fall_back_to_adaptive_and_say_so") {
  const Path p({{0, 0}, 0}, {make_arc(15, pi / 2, true)});
  SolveOptions o;
  o.method = Method::sayers;
  o.step = 0.1;
  const Trajectory t = solve(with_steer(sayers_table1(), 1, command_steer(0.3)), p, o);
  REQUIRE(t.notes.size() == 1);
  CHECK_THAT(t.notes[0], Catch::Contains("steered axle"));
  o.method = Method::exact;
  const Trajectory e = solve(with_steer(single(6.0), 0, rear_steer(0.3)), p, o);
  REQUIRE(e.notes.size() == 1);
  CHECK_THAT(e.notes[0], Catch::Contains("steered"));
}

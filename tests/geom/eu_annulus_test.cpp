// The EU 12.50 m / 5.30 m annulus (geom/theory/eu_annulus.hpp): the single unit's closed form,
// and a tractor-semitrailer against many simulated laps at the radius the test chose.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/eu_annulus.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

Unit rigid(double L, double front, double length, double width) {
  return rigid_unit(L, front, length, width, width);
}

/// Distance from p to the segment ab.
double to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

}  // namespace

TEST_CASE("geom.eu_annulus.single_unit_closed_form") {
  struct Case {
    Unit u;
    bool pass;
  };
  // X = L + front overhang (the front corner is the body's reach), body spanning the rear axle.
  for (const Case& c :
       {Case{rigid(6.1, 1.2, 9.2, 2.4), true}, Case{rigid(6.0, 2.7, 12.0, 2.55), true},
        Case{rigid(8.0, 3.0, 13.5, 2.55), false}}) {
    const Vehicle v{"rigid", "test", {c.u}};
    const AnnulusResult r = eu_annulus(v);
    const double X = c.u.body_front_x(), w = c.u.width;
    const double rear = std::sqrt(12.5 * 12.5 - X * X) - w / 2;
    INFO("L = " << c.u.wheelbase);
    CHECK(r.outer_radius == Approx(12.5).margin(1e-9));
    CHECK(r.inner_radius == Approx(rear - w / 2).margin(1e-9));
    CHECK(r.lead_radius == Approx(std::hypot(rear, c.u.wheelbase)).margin(1e-9));
    CHECK(r.steer == Approx(std::asin(c.u.wheelbase / r.lead_radius)).margin(1e-12));
    CHECK(r.pass == c.pass);
    if (!c.pass) CHECK_THAT(r.reason, Catch::Contains("inner circle"));
  }
}

TEST_CASE("geom.eu_annulus.the_steering_lock_can_keep_the_vehicle_too_wide") {
  Unit u = rigid(6.1, 1.2, 9.2, 2.4);
  u.max_steer = rad(25);  // R >= 6.1 / sin 25 deg = 14.43 m: wider than the annulus allows
  const AnnulusResult r = eu_annulus(Vehicle{"rigid", "test", {u}});
  CHECK_FALSE(r.pass);
  CHECK(r.lead_radius == Approx(6.1 / std::sin(rad(25))).epsilon(1e-12));
  CHECK(r.outer_radius > 12.5);
  CHECK_THAT(r.reason, Catch::Contains("steering lock"));
}

TEST_CASE("geom.eu_annulus.semitrailer_radii_match_many_simulated_laps") {
  // Sayers' 60-ft US semitrailer (40-ft trailer wheelbase) has no steady circle inside 12.50 m.
  const AnnulusResult us = eu_annulus(sayers_table1());
  CHECK_FALSE(us.pass);
  CHECK_THAT(us.reason, Catch::Contains("12.50 m"));
  // A test semitrailer of EU proportions (not a library vehicle): tractor L1 = 3.6 m with the
  // fifth wheel 0.5 m ahead of its axle, trailer wheelbase 7.7 m, 13.6 m body from 1.6 m ahead of
  // the kingpin, 2.55 m wide; and Sayers' doubles.
  Unit tractor = rigid(3.6, 1.4, 6.0, 2.55);
  tractor.hitch = 0.5;
  Unit trailer = rigid(7.7, 1.6, 13.6, 2.55);
  const Vehicle eu{"EU-like semitrailer", "test", {tractor, trailer}};
  for (const Vehicle& v : {eu, sayers_table2()}) {
    const AnnulusResult r = eu_annulus(v);
    const double R = r.lead_radius;
    const Path p({{R, 0}, pi / 2}, {make_arc(R, 12 * 2 * pi, true)});
    SolveOptions o;
    o.tolerance = 1e-10;
    const Trajectory t = solve(v, p, o);
    // The last lap: outermost body corner and the nearest body edge to the centre (the origin).
    double outer = 0, inner = 1e9;
    const double lap = 2 * pi * R;
    for (int i = 0; i <= 720; ++i) {
      const VehicleState st = t.at(t.length() - lap * i / 720.0);
      for (std::size_t j = 0; j < v.size(); ++j) {
        const auto c = body_corners(v, st, j);
        for (int k = 0; k < 4; ++k) {
          outer = std::max(outer, c[k].norm());
          inner = std::min(inner, to_segment(Vec2(0, 0), c[k], c[(k + 1) % 4]));
        }
        // Tyre faces of the effective axles (the default axles).
        for (double a : physical_axles(v.units[j], j == 0)) {
          const double x = v.units[j].wheelbase - a, ht = v.units[j].track / 2;
          outer =
              std::max({outer, unit_point(st, j, x, ht).norm(), unit_point(st, j, x, -ht).norm()});
          inner = std::min(
              inner, to_segment(Vec2(0, 0), unit_point(st, j, x, ht), unit_point(st, j, x, -ht)));
        }
      }
    }
    INFO(v.name);
    CHECK(outer == Approx(r.outer_radius).margin(1e-6));
    CHECK(inner == Approx(r.inner_radius).margin(1e-6));
    CHECK(r.outer_radius == Approx(12.5).margin(1e-9));
  }
}

// geom.bicycle_quartic: the knife-edge pitch quartic in closed form (Ferrari) as the oracle for
// the Newton solver (Wang 2016 section 3), and the equal-crown case r_r = r_f.
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/bicycle/quartic.hpp"
#include "offtrack/geom/core/vec.hpp"

// The cases live in the namespace under test (no file-scope using-directive: in a unity build it
// would reach the next file).
namespace offtrack::geom::bicycle {

namespace {

BicycleParams crowns(double r) {
  BicycleParams p;
  p.r_r = r;
  p.r_f = r;
  return p;
}

// Coefficients of prod (T - r_i) times k.
std::array<double, 5> from_roots(double k, double a, double b, double c, double d) {
  const double e1 = a + b + c + d, e2 = a * b + a * c + a * d + b * c + b * d + c * d,
               e3 = a * b * c + a * b * d + a * c * d + b * c * d, e4 = a * b * c * d;
  return {k * e4, -k * e3, k * e2, -k * e1, k};
}

}  // namespace

TEST_CASE("geom.bicycle_quartic.ferrari_recovers_known_roots") {
  const auto r = quartic_real_roots(from_roots(2.5, -3.0, -0.25, 0.5, 4.0));
  REQUIRE(r.size() == 4);
  CHECK(r[0] == Approx(-3.0).margin(1e-13));
  CHECK(r[1] == Approx(-0.25).margin(1e-13));
  CHECK(r[2] == Approx(0.5).margin(1e-13));
  CHECK(r[3] == Approx(4.0).margin(1e-13));
  // Two real, two complex: (T^2 + 1)(T - 1)(T + 2).
  const auto s = quartic_real_roots({-2, 1, -1, 1, 1});  // T^4 + T^3 - T^2 + T - 2
  REQUIRE(s.size() == 2);
  CHECK(s[0] == Approx(-2).margin(1e-13));
  CHECK(s[1] == Approx(1).margin(1e-13));
  // Biquadratic (q = 0): T^4 - 5 T^2 + 4.
  const auto t = quartic_real_roots({4, 0, -5, 0, 1});
  REQUIRE(t.size() == 4);
  CHECK(t[0] == Approx(-2).margin(1e-14));
  CHECK(t[3] == Approx(2).margin(1e-14));
}

TEST_CASE("geom.bicycle_quartic.newton_agrees_with_the_knife_edge_quartic_to_1e_12_rad") {
  for (const double r : {0.0, 0.01, 0.02}) {  // knife edge and two equal-crown tyres
    const BicycleParams p = crowns(r);
    double worst = 0;
    for (double roll = -80; roll <= 80; roll += 5)
      for (double steer = -180; steer <= 180; steer += 10) {
        const double q = knife_edge_pitch(p, rad(roll), rad(steer));
        worst = std::max(worst, std::abs(solve_pitch(p, rad(roll), rad(steer)).pitch - q));
      }
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("geom.bicycle_quartic.equal_crowns_pitch_like_knife_edges_with_the_same_offset_d") {
  // The crown terms cancel in H_r - H_f: with the same d (same R_f + r_f and c) the pitch of
  // equal-crown tori is the knife-edge pitch.
  BicycleParams torus = crowns(0.02), knife = crowns(0);
  knife.c = torus.c - 0.02 * std::tan(torus.lambda);  // keeps d = (R_f + r_f) sin - c cos
  REQUIRE(knife.d() == Approx(torus.d()).margin(1e-16));
  for (double roll = -60; roll <= 60; roll += 15)
    for (double steer = -90; steer <= 90; steer += 15)
      CHECK(solve_pitch(torus, rad(roll), rad(steer)).pitch ==
            Approx(solve_pitch(knife, rad(roll), rad(steer)).pitch).margin(1e-15));
}

TEST_CASE("geom.bicycle_quartic.unequal_crowns_are_refused") {
  CHECK_THROWS_AS(knife_edge_pitch(BicycleParams{}, 0.1, 0.2), std::invalid_argument);
}

}  // namespace offtrack::geom::bicycle

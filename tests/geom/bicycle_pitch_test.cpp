// geom.bicycle_pitch: the rear-body pitch solver (Newton in a bracket, Wang 2016 section 3)
// against (a) a 50-digit bisection root of the same eqs. (2)-(3) (Boost.Multiprecision), (b) the
// upright closed form (both contacts below the wheel centres), (c) the chain's own contacts
// (both tyres touch the road), (d) the symmetry pitch(-roll, -steer) = pitch(roll, steer).
#include <boost/math/tools/roots.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "offtrack/geom/bicycle/chain.hpp"
#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/vec.hpp"

// The cases live in the namespace under test (no file-scope using-directive: in a unity build it
// would reach the next file).
namespace offtrack::geom::bicycle {

namespace {

using mp = boost::multiprecision::cpp_bin_float_50;

double pitch_50_digits(const BicycleParams& p, double roll, double steer) {
  auto f = [&](const mp& x1) { return pitch_residual<mp>(p, x1, mp(roll), mp(steer)); };
  const auto r = boost::math::tools::bisect(f, mp(-pitch_limit), mp(pitch_limit),
                                            boost::math::tools::eps_tolerance<mp>(160));
  return static_cast<double>((r.first + r.second) / 2);
}

BicycleParams crowns(double r_r, double r_f) {
  BicycleParams p;
  p.r_r = r_r;
  p.r_f = r_f;
  return p;
}

}  // namespace

TEST_CASE("geom.bicycle_pitch.newton_agrees_with_a_50_digit_root_to_1e_14_rad") {
  for (const BicycleParams& p : {BicycleParams{}, crowns(0.04, 0.01), crowns(0, 0.03)}) {
    double worst = 0;
    for (double roll = -80; roll <= 80; roll += 10)
      for (double steer = -180; steer <= 180; steer += 15) {
        const PitchSolution s = solve_pitch(p, rad(roll), rad(steer));
        worst = std::max(worst, std::abs(s.pitch - pitch_50_digits(p, rad(roll), rad(steer))));
      }
    CHECK(worst <= 1e-14);
  }
}

TEST_CASE("geom.bicycle_pitch.upright_pitch_is_the_planar_closed_form") {
  for (const BicycleParams& p : {BicycleParams{}, crowns(0.04, 0.01), crowns(0.01, 0.01)}) {
    const PitchSolution s = solve_pitch(p, 0, 0);
    CHECK(s.pitch == Approx(upright_pitch(p)).margin(1e-15));
    // Planar geometry by hand: the front-minus-rear centre vector (w, R_f - R_r) of the body,
    // pitched by x1, must rise by (R_f + r_f) - (R_r + r_r).
    const double rise = -p.w * std::sin(s.pitch) + (p.R_f - p.R_r) * std::cos(s.pitch);
    CHECK(rise == Approx(p.R_f + p.r_f - p.R_r - p.r_r).margin(1e-15));
    // Both contacts straight below the centres: crown angle 0, spin pi/2 - x1 (the meridian
    // points down).
    CHECK(s.rear_phi == Approx(0).margin(1e-15));
    CHECK(s.front_phi == Approx(0).margin(1e-15));
    CHECK(s.rear_spin == Approx(0.5 * std::numbers::pi - s.pitch).margin(1e-15));
  }
  CHECK(upright_pitch(crowns(0.01, 0.01)) == Approx(0).margin(1e-16));
  // Table 1: the thinner front crown lowers the front (positive pitch), about 0.281 degrees.
  CHECK(deg(upright_pitch(BicycleParams{})) == Approx(0.2808).epsilon(1e-3));
}

TEST_CASE("geom.bicycle_pitch.both_tyres_touch_the_road_at_the_solution") {
  const BicycleParams p;
  for (double roll = -60; roll <= 60; roll += 20)
    for (double steer = -90; steer <= 90; steer += 30) {
      const Coords<double> x = configuration(p, rad(roll), rad(steer), 0.4, 1.0, 2.0, 0.0, 0.0);
      const Contact<double> rc = rear_contact(p, x), fc = front_contact(p, x);
      CHECK(rc.point[2] == Approx(0).margin(2e-16));
      CHECK(fc.point[2] == Approx(0).margin(2e-16));
      // The solver's contact angles are the chain's (x9 = x3 = 0 here).
      const PitchSolution s = solve_pitch(p, rad(roll), rad(steer));
      CHECK(s.rear_spin == Approx(rc.spin).margin(1e-15));
      CHECK(s.rear_phi == Approx(rc.phi).margin(1e-15));
      CHECK(s.front_spin == Approx(fc.spin).margin(1e-15));
      CHECK(s.front_phi == Approx(fc.phi).margin(1e-15));
    }
}

TEST_CASE("geom.bicycle_pitch.symmetric_in_roll_and_steer_together") {
  const BicycleParams p;
  for (double roll = -70; roll <= 70; roll += 7)
    for (double steer = -170; steer <= 170; steer += 17) {
      const PitchSolution a = solve_pitch(p, rad(roll), rad(steer));
      const PitchSolution b = solve_pitch(p, rad(-roll), rad(-steer));
      CHECK(a.pitch == Approx(b.pitch).margin(1e-15));
      CHECK(a.height == Approx(b.height).margin(1e-15));
      CHECK(a.rear_phi == Approx(-b.rear_phi).margin(1e-15));
      CHECK(a.front_phi == Approx(-b.front_phi).margin(1e-15));
    }
}

TEST_CASE("geom.bicycle_pitch.warm_start_gives_the_same_root") {
  const BicycleParams p;
  const PitchSolution cold = solve_pitch(p, rad(30), rad(40));
  const PitchSolution warm = solve_pitch(p, rad(30), rad(40), cold.pitch + 0.01);
  CHECK(warm.pitch == Approx(cold.pitch).margin(1e-15));
  CHECK(warm.iterations <= 7);  // Newton steps plus the final correction
}

TEST_CASE("geom.bicycle_pitch.no_contact_solution_outside_the_physical_range") {
  const BicycleParams p;
  CHECK_THROWS_AS(solve_pitch(p, rad(90), 0), NoContactSolution);
  CHECK_THROWS_AS(solve_pitch(p, rad(-95), 0), NoContactSolution);
  CHECK_THROWS_AS(solve_pitch(p, NAN, 0), NoContactSolution);
  CHECK_THROWS_AS(solve_pitch(p, 0, INFINITY), NoContactSolution);
  CHECK_THROWS_AS(solve_pitch(p, 0, rad(181)), NoContactSolution);
  CHECK_THROWS_WITH(solve_pitch(p, rad(90), 0), Catch::Contains("roll"));
}

TEST_CASE("geom.bicycle_pitch.bad_parameters_are_rejected_by_name") {
  BicycleParams p;
  p.R_r = 0;
  CHECK_THROWS_WITH(solve_pitch(p, 0, 0), Catch::Contains("R_r"));
  p = BicycleParams{};
  p.r_f = 0.35;
  CHECK_THROWS_WITH(solve_pitch(p, 0, 0), Catch::Contains("r_f"));
  p = BicycleParams{};
  p.lambda = rad(90);
  CHECK_THROWS_WITH(solve_pitch(p, 0, 0), Catch::Contains("lambda"));
  p = BicycleParams{};
  p.c = NAN;
  CHECK_THROWS_WITH(solve_pitch(p, 0, 0), Catch::Contains("c ="));
  p = BicycleParams{};
  p.r_r = -0.01;
  CHECK_THROWS_WITH(solve_pitch(p, 0, 0), Catch::Contains("r_r"));
}

}  // namespace offtrack::geom::bicycle

// Closed-form tractrices (Figliolini 2023, Alexander–Maddocks 1988) against the solvers.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/oracles.hpp"
#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/exact_tractrix.hpp"
#include "offtrack/geom/solve/solve.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

// Independent check of tractrix_steer's unwrapping: classical RK4 in long double on
// du/dtau = kappa - sin(u)/L with 4000 steps per unit of |tau| (error ~1e-15 for these cases).
double integrate_steer(double u0, double kappa, double L, double tau) {
  const long n = std::max(4000L, static_cast<long>(std::abs(tau) * 4000));
  const long double h = static_cast<long double>(tau) / n;
  auto f = [&](long double u) { return kappa - std::sin(u) / L; };
  long double u = u0;
  for (long i = 0; i < n; ++i) {
    const long double k1 = f(u), k2 = f(u + h / 2 * k1), k3 = f(u + h / 2 * k2), k4 = f(u + h * k3);
    u += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return static_cast<double>(u);
}

Trajectory run(const Vehicle& v, const Path& p, Method m, std::vector<double> init,
               double tol = 1e-10) {
  SolveOptions o;
  o.method = m;
  o.tolerance = tol;
  o.initial_headings = std::move(init);
  return solve(v, p, o);
}

}  // namespace

TEST_CASE("geom.tractrix.linear_tractrix_matches_figliolini_1_and_a_m_6_5_6_7") {
  const double a = 2.85;  // Figliolini's drawbar length
  // A runs up +Y from the origin; B starts at (a, 0): the unit's heading (B -> A) is 180 deg.
  const Path path({{0, 0}, pi / 2}, {make_straight(12.0)});
  for (Method m : {Method::exact, Method::adaptive}) {
    const Trajectory t = run(single(a), path, m, {pi}, 1e-10);
    for (double s = 0.0; s <= 12.0; s += 0.25) {
      const Vec2 B = t.at(s).rear[0];
      const Vec2 ref = am_linear_tractrix(a, s);
      INFO("method " << int(m) << " s = " << s);
      const double tol = m == Method::exact ? 1e-13 : 1e-10;
      CHECK((B - ref).norm() < tol);
      if (B.x() > 1e-3) CHECK(std::abs(B.y() - figliolini_linear_y(a, B.x())) < 10 * tol);
    }
  }
}

TEST_CASE("geom.tractrix.circular_tractrices_match_figliolini_12_13") {
  const double a = 2.85;
  for (double ratio : {1.02, 1.1, 5.0 / 2.85, 3.0, 10.0}) {
    const double rA = ratio * a;
    // A starts at (rA, 0) heading north on a left circle; inner: B at (rA - a, 0) so the unit
    // points east (0); outer: B at (rA + a, 0), unit pointing west (pi).
    const Path path({{rA, 0}, pi / 2}, {make_arc(rA, 4 * pi, true)});
    for (bool inner : {true, false}) {
      for (Method m : {Method::exact, Method::adaptive}) {
        const Trajectory t = run(single(a), path, m, {inner ? 0.0 : pi}, 1e-10);
        double worst = 0;
        for (double phi = 0.05; phi <= 4 * pi; phi += 0.05) {
          const Vec2 B = t.at(phi * rA).rear[0];
          worst = std::max(worst, (B - figliolini_circular_B(a, rA, phi, inner)).norm());
        }
        INFO("rA/a = " << ratio << (inner ? " inner" : " outer") << " method " << int(m));
        // The oracle loses digits near rA = a (it divides by e^(k phi) - 1 with k -> 0).
        CHECK(worst < (m == Method::exact ? 1e-13 + 1e-14 / (ratio - 1) : 1e-10));
      }
    }
  }
}

TEST_CASE("geom.tractrix.circular_steering_cases_i_iii_of_alexander_maddocks") {
  const double L = 2.0;
  const double u0s[] = {0.3, 1.0, -1.2, 2.5, 3.0};
  const double taus[] = {0.5, 3.0, 20.0, -2.0, -0.7};
  for (double u0 : u0s) {
    for (double tau : taus) {
      INFO("u0 = " << u0 << " tau = " << tau);
      for (double kappa : {0.0, 0.2, -0.3, 0.45}) {  // Case I
        const double u = tractrix_steer(u0, kappa, L, tau);
        CHECK(std::abs(am_case1_residual(u0, u, kappa, L, tau)) < 1e-12);
        CHECK(u == Approx(integrate_steer(u0, kappa, L, tau)).margin(1e-11));
      }
      {  // Case II: L kappa = 1
        const double u = tractrix_steer(u0, 1.0 / L, L, tau);
        CHECK(std::abs(am_case2_residual(u0, u, L, tau)) < 1e-12);
        CHECK(u == Approx(integrate_steer(u0, 1.0 / L, L, tau)).margin(1e-11));
      }
      for (double kappa : {0.8, -0.7, 2.0, 0.5000001}) {  // Case III, incl. just past critical
        const double u = tractrix_steer(u0, kappa, L, tau);
        CHECK(std::abs(am_case3_residual(u0, u, kappa, L, tau)) < 1e-11);
        CHECK(u == Approx(integrate_steer(u0, kappa, L, tau)).margin(1e-10));
      }
    }
  }
}

TEST_CASE("geom.tractrix.exact_and_adaptive_agree_to_1e_9_m_forward_and_reverse") {
  const Vehicle car = single(2.9);
  const Path path({{0, 0}, 0.3}, {make_straight(6), make_arc(7, 1.6, true), make_straight(5),
                                  make_arc(9, 0.6, false, true), make_straight(2.5, true),
                                  make_arc(30, 0.4, false)});
  const Trajectory e = run(car, path, Method::exact, {});
  const Trajectory a = run(car, path, Method::adaptive, {}, 1e-9);
  CHECK(e.notes.empty());
  double worst = 0;
  for (double s = 0; s <= path.length(); s += 0.1)
    worst = std::max(worst, (e.at(s).rear[0] - a.at(s).rear[0]).norm());
  CHECK(worst < 1e-9);
}

TEST_CASE("geom.tractrix.exact_falls_back_on_spirals_and_multi_unit_vehicles_and_says_so") {
  const Path path({{0, 0}, 0}, {make_straight(3), make_spiral(10, INFINITY, 12, true)});
  const Trajectory t = run(single(3), path, Method::exact, {});
  REQUIRE(t.notes.size() == 1);
  CHECK_THAT(t.notes[0], Catch::Contains("segment 2") && Catch::Contains("spiral"));
  const Trajectory t2 = run(sayers_table1(), path, Method::exact, {});
  REQUIRE(t2.notes.size() == 1);
  CHECK_THAT(t2.notes[0], Catch::Contains("single unit"));
}

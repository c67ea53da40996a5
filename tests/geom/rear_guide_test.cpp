// Rear-guided paths (geom/path/rear_guide.hpp): the single-unit circle closed form and the forward
// re-simulation oracle (solve() on the solved lead path puts the last rear axle back on the guide).
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/path/rear_guide.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "vehicles.hpp"

using namespace offtrack;
using geom::Path;
using geom::Pose;

namespace {

/// Largest distance between the solved last rear axle and the guide at every sample.
double resimulation_error(const geom::Vehicle& v, const Path& guide, const geom::RearGuided& r,
                          double* at_half = nullptr) {
  geom::SolveOptions so;
  so.tolerance = 1e-11;
  so.initial_headings = r.initial_headings;
  so.detect_events = false;
  const geom::Trajectory traj = geom::solve(v, r.lead, so);
  double worst = 0;
  for (std::size_t k = 0; k < r.guide_u.size(); ++k) {
    const geom::Vec2 want = guide.at(r.guide_u[k]).position;
    const geom::Vec2 got = traj.at(r.lead_s[k]).rear.back();
    worst = std::max(worst, (want - got).norm());
    if (at_half && k == r.guide_u.size() / 2) *at_half = worst;
  }
  return worst;
}

}  // namespace

TEST_CASE("geom.rear_guide.single_unit_circle", "[geom]") {
  // Rear axle on radius r => front axle (the lead point) on sqrt(r^2 + L^2), steer atan(L / r).
  const double L = 6.0, r = 10.0;
  const auto v = test::single(L);
  const Path guide(Pose{{r, 0.0}, geom::pi / 2}, {geom::make_arc(r, geom::pi, true)});
  const geom::RearGuided g = geom::solve_rear_guided(v, guide, 0.05);
  const double want = std::sqrt(r * r + L * L);
  double worst = 0;
  for (double s = 0; s <= g.lead.length(); s += 0.1)
    worst = std::max(worst, std::abs(g.lead.at(s).position.norm() - want));
  CHECK(worst < 1e-9);
  for (double d : g.steer) CHECK(d == Approx(std::atan(L / r)).margin(1e-9));
}

TEST_CASE("geom.rear_guide.forward_resimulation_semitrailer", "[geom]") {
  // Forward driving is the stable direction: the re-simulated rear axle stays on the guide.
  const auto v = test::sayers_table1();  // off-axle hitch lambda1 = 2.1 ft
  const Path guide(Pose{{0.0, 0.0}, 0.0},
                   {geom::make_straight(5.0), geom::make_spiral(8.0, INFINITY, 20.0, true),
                    geom::make_arc(20.0, 1.0, true), geom::make_spiral(8.0, 20.0, INFINITY, true),
                    geom::make_straight(10.0)});
  const geom::RearGuided g = geom::solve_rear_guided(v, guide, 0.05);
  const double e = resimulation_error(v, guide, g);
  INFO("re-simulation error " << e << " m");
  CHECK(e < 1e-6);
}

TEST_CASE("geom.rear_guide.forward_resimulation_on_axle", "[geom]") {
  // On-axle hitch (flat): WB-67-like tractor (L1 5.94 m, hitch 0) and semitrailer (L2 13.87 m).
  geom::Vehicle v{
      "wb", "test", {test::simple_unit("tractor", 5.94, 0.0), test::simple_unit("trailer", 13.87)}};
  const Path guide(Pose{{0.0, 0.0}, 0.0},
                   {geom::make_straight(5.0), geom::make_spiral(10.0, INFINITY, 25.0, false),
                    geom::make_spiral(10.0, 25.0, INFINITY, false), geom::make_straight(10.0)});
  const geom::RearGuided g = geom::solve_rear_guided(v, guide, 0.05);
  CHECK(resimulation_error(v, guide, g) < 1e-6);
}

TEST_CASE("geom.rear_guide.reverse_error_growth", "[geom]") {
  // Backing a semitrailer along a curve: the re-simulation runs in the unstable direction, so a
  // fit error e0 grows roughly like exp(s / L2); the test documents the growth and its bound.
  geom::Vehicle v{
      "wb", "test", {test::simple_unit("tractor", 5.94, 0.0), test::simple_unit("trailer", 13.87)}};
  const Path guide(
      Pose{{0.0, 0.0}, geom::pi},
      {geom::make_straight(3.0, true), geom::make_spiral(12.0, INFINITY, 18.0, false, true),
       geom::make_spiral(12.0, 18.0, INFINITY, false, true), geom::make_straight(5.0, true)});
  const geom::RearGuided g = geom::solve_rear_guided(v, guide, 0.05);
  double half = 0;
  const double worst = resimulation_error(v, guide, g, &half);
  INFO("re-simulation error half way " << half << " m, at the end " << worst << " m");
  CHECK(worst < 1e-6);  // 32 m of backing: growth exp(32 / 13.87) ~ 10 keeps it small
  CHECK(half <= worst);
}

TEST_CASE("geom.rear_guide.curvature_step_on_axle_is_refused", "[geom]") {
  // A line-arc guide makes an on-axle tractor jump sideways: refused, naming the place.
  geom::Vehicle v{
      "wb", "test", {test::simple_unit("tractor", 5.94, 0.0), test::simple_unit("trailer", 13.87)}};
  const Path guide(Pose{{0.0, 0.0}, 0.0},
                   {geom::make_straight(5.0), geom::make_arc(20.0, 1.0, true)});
  CHECK_THROWS_AS(geom::solve_rear_guided(v, guide), geom::RearGuideError);
}

TEST_CASE("geom.rear_guide.too_tight_is_refused", "[geom]") {
  // With a hitch far behind the tractor's axle (pintle, lambda = -4 m) a tight rear circle
  // needs the tractor to move sideways: the steering would pass 90 degrees, refused.
  geom::Vehicle v{"truck-trailer",
                  "test",
                  {test::simple_unit("truck", 4.0, -4.0), test::simple_unit("trailer", 3.0)}};
  const Path guide(Pose{{0.0, 0.0}, 0.0},
                   {geom::make_straight(1.0), geom::make_spiral(2.0, INFINITY, 1.5, true),
                    geom::make_arc(1.5, 3.0, true)});
  CHECK_THROWS_AS(geom::solve_rear_guided(v, guide), geom::RearGuideError);
}

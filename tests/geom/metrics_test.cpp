// Design metrics against closed forms: steady circular motion (Sayers 1986 eqs. (1)-(3) with
// on-axle hitches), Alexander–Maddocks 1988 (6.5)-(6.9) for a vehicle of semi-width W turning a
// 90-degree corner, and the entry/steady radii of the outer front wheel on a long circle.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geom/oracles.hpp"
#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

const Track& find_track(const SweptPath& sw, TrackKind kind, std::size_t unit, int side, bool front,
                        int axle = -1) {
  for (const Track& t : sw.tracks)
    if (t.kind == kind && t.unit == unit && t.side == side &&
        (kind != TrackKind::body_corner || t.front == front) &&
        (kind != TrackKind::wheel || t.axle == axle))
      return t;
  FAIL("no such track");
  throw std::logic_error("unreachable");
}

/// Distance from q to the envelope's boundary (every ring), computed independently of metrics.cpp.
double boundary_distance(const SweptPath& sw, const Vec2& q) {
  double best = std::numeric_limits<double>::infinity();
  auto ring = [&](const Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Vec2 a = r[k], b = r[(k + 1) % r.size()];
      const double t = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - q).norm());
    }
  };
  for (const auto& p : sw.envelope) {
    ring(p.outer);
    for (const auto& h : p.holes) ring(h);
  }
  return best;
}

Trajectory solve_with(const Vehicle& v, const Path& p, std::vector<double> init = {}) {
  SolveOptions o;
  o.tolerance = 1e-10;
  o.initial_headings = std::move(init);
  return solve(v, p, o);
}

}  // namespace

TEST_CASE("geom.metrics.turn_side_is_the_sign_of_the_first_curved_segment") {
  CHECK(turn_side(Path({{0, 0}, 0}, {make_straight(5)})) == +1);
  CHECK(turn_side(Path({{0, 0}, 0}, {make_straight(5), make_arc(20, 1, false)})) == -1);
  CHECK(turn_side(Path({{0, 0}, 0}, {make_arc(20, 1, true), make_arc(20, 1, false)})) == +1);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(turn_side(Path({{0, 0}, 0}, {make_spiral(10, inf, 30, false), make_arc(30, 1, true)})) ==
        -1);
  CHECK(turn_side(Path({{0, 0}, 0}, {make_arc(20, 1, false, true)})) == -1);  // reverse, right
}

TEST_CASE("geom.metrics.straight_run_width_is_the_body_width_no_offtracking_no_arc") {
  const Vehicle v = sayers_table1();  // both bodies 2.5 m wide
  const Trajectory t = solve_with(v, Path({{0, 0}, 0.3}, {make_straight(40)}));
  const SweptPath sw = sweep(t);
  const Metrics m = analyze(t, sw);
  CHECK(m.max_swept_width == Approx(2.5).margin(2 * sw.tolerance));
  CHECK(m.max_offtracking[0] < 1e-9);
  CHECK(m.max_offtracking[1] < 1e-9);
  CHECK(m.max_articulation[0] < 1e-9);
  CHECK(m.max_steer < 1e-9);
  CHECK_FALSE(m.arc);
  CHECK(m.swept_area == sw.area);
  // One rectangle from the trailer's rear (1 m behind its axle) to the tractor's front (1 m ahead
  // of the steered axle), plus the 40 m travelled.
  const Unit &u1 = v.units[0], &u2 = v.units[1];
  const double overall = 1.0 + u1.wheelbase - u1.hitch + u2.wheelbase + 1.0;
  CHECK(m.swept_area == Approx((overall + 40) * 2.5).epsilon(1e-6));
  // Samples: 0, 0.05, ..., 39.95 and the end.
  REQUIRE(m.s.size() == 801);
  CHECK(m.s.back() == 40.0);
  CHECK(m.swept_width.size() == m.s.size());
  CHECK(m.offtracking[1].size() == m.s.size());
  CHECK(m.articulation[0].size() == m.s.size());
  CHECK(m.steer.size() == m.s.size());
  CHECK_THROWS_AS(analyze(t, sw, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(analyze(t, sw, std::nan("")), std::invalid_argument);
}

TEST_CASE("geom.metrics.steady_circular_motion_inside_radius_sqrt_r_2_sum_l_2_half_track") {
  // Two units, on-axle hitch (lambda = 0), bodies as wide as the tracks (2.5 m) and spanning
  // their rear axles, so the envelope's inner boundary is traced by the inner side of the last
  // unit at its rear axle. Lead point: 20 m straight approach, then 4 laps of R = 15 m (left).
  const double L1 = 5, L2 = 10, R = 15, t = 2.5;
  const Vehicle v{"test", "test", {simple_unit("tractor", L1, 0.0), simple_unit("trailer", L2)}};
  const Path p({{R, -20}, pi / 2}, {make_straight(20), make_arc(R, 4 * 2 * pi, true)});
  const Trajectory traj = solve_with(v, p);
  const SweptPath sw = sweep(traj);
  const Metrics m = analyze(traj, sw);
  const double R1 = std::sqrt(R * R - L1 * L1), R2 = std::sqrt(R * R - L1 * L1 - L2 * L2);
  REQUIRE(m.arc);
  const ArcMetrics& a = *m.arc;
  CHECK(a.segment == 1);
  CHECK(a.turn_side == +1);
  CHECK(a.centre.norm() < 1e-12);
  CHECK(a.ctr == Approx(R).epsilon(1e-15));

  // The inner rear wheel settles at R2 - t/2 (solver error ~1e-10; the transient has decayed by
  // exp(-4 laps x 2 pi R cos(asin(L2/R1)) / L2) < 1e-9).
  const Track& inner = sw.inner_rear_wheel(+1);
  CHECK(inner.unit == 1);
  CHECK(inner.side == +1);
  CHECK(inner.points.back().norm() == Approx(R2 - t / 2).margin(1e-8));
  // The envelope's chords cut the inner circle by at most the tolerance.
  INFO("min inside radius error " << a.min_inside_radius - (R2 - t / 2));
  CHECK(std::abs(a.min_inside_radius - (R2 - t / 2)) <= sw.tolerance);
  // Bodies as wide as the tracks: the swept area comes as close as the wheel.
  CHECK(std::abs(a.swept_inner_radius - (R2 - t / 2)) <= sw.tolerance);
  // Steady radii of unit 1 (closed form, turn_radii.hpp): wheel at (L1, t/2), corner at
  // (L1 + front overhang, width/2) from the rear axle, which runs on R1.
  CHECK(a.outer_front_wheel_steady == Approx(std::hypot(R1 + t / 2, L1)).epsilon(1e-14));
  const Unit& u1 = v.units[0];
  CHECK(a.outer_front_overhang_steady ==
        Approx(std::hypot(R1 + u1.width / 2, L1 + u1.front_overhang)).epsilon(1e-14));
  CHECK(a.swept_path_width == Approx(a.outer_front_overhang_radius -
                                     std::min(a.min_inside_radius, a.swept_inner_radius)));

  // Offtracking, articulation and steer approach their steady values from below.
  CHECK(m.max_offtracking[0] == Approx(R - R1).margin(2e-6));
  CHECK(m.max_offtracking[1] == Approx(R - R2).margin(2e-6));
  CHECK(m.offtracking[1].front() < 1e-9);  // aligned on the approach
  CHECK(m.max_articulation[0] == Approx(std::atan(L2 / R2)).margin(1e-8));
  CHECK(m.max_steer == Approx(std::atan(L1 / R1)).margin(1e-8));
  CHECK(m.steer.back() == Approx(std::atan(L1 / R1)).margin(1e-8));  // + = left

  // Outer front wheel (right side, y = -t/2 at the steered axle): at the arc entry, the vehicle
  // still aligned, it is at R + t/2 — the largest radius on the arc; in steady state it runs at
  // sqrt((R1 + t/2)^2 + L1^2) < R + t/2.
  const Track& ofw = sw.outer_front_wheel(+1);
  CHECK(ofw.unit == 0);
  CHECK(ofw.side == -1);
  CHECK(ofw.points.back().norm() ==
        Approx(std::sqrt((R1 + t / 2) * (R1 + t / 2) + L1 * L1)).margin(1e-8));
  INFO("outer front wheel radius error " << a.outer_front_wheel_radius - (R + t / 2));
  CHECK(std::abs(a.outer_front_wheel_radius - (R + t / 2)) <= sw.tolerance);

  // Outer front corner (1 m ahead of the axle, 1.25 m out): here its steady radius
  // sqrt((R1 + w/2)^2 + (L1 + 1)^2) exceeds its entry radius sqrt((R + w/2)^2 + 1).
  const double steady_corner = std::hypot(R1 + t / 2, L1 + 1.0);
  CHECK(sw.outer_front_corner(+1).points.back().norm() == Approx(steady_corner).margin(1e-8));
  CHECK(a.outer_front_overhang_radius >= steady_corner - sw.tolerance);
  CHECK(a.outer_front_overhang_radius <= steady_corner + sw.tolerance);

  // After 4 laps the envelope is an annulus from R2 - t/2 out to the tractor's outer front
  // corner's steady radius: that is the swept width across the lead point at the end.
  INFO("final swept width error " << m.swept_width.back() - (steady_corner - (R2 - t / 2)));
  CHECK(std::abs(m.swept_width.back() - (steady_corner - (R2 - t / 2))) <= 2 * sw.tolerance);
  CHECK(m.max_swept_width >= m.swept_width.back());
  // The swept area holds that annulus (less the chords' sagittas along its two circles).
  const double ri = R2 - t / 2;
  CHECK(m.swept_area >= pi * (steady_corner * steady_corner - ri * ri) -
                            2 * pi * (steady_corner + ri) * sw.tolerance);
}

TEST_CASE("geom.metrics.alexander_maddocks_6_8_6_9_the_corner_at_semi_width_w") {
  // A–M §6: the steering point comes in along the positive x axis to the origin (the vehicle
  // pointing -x, its fixed axle at (L, 0)) and turns right, up the y axis. A body whose rear is at
  // the axle and whose half width (= half track) is W: its rear-right corner and right rear wheel
  // (the inner side) follow (6.8)-(6.9) with +W, the left ones with -W.
  const double L = 4.0, W = 1.2;
  Unit u;
  u.name = "wagon";
  u.wheelbase = L;
  u.width = 2 * W;
  u.track = 2 * W;
  u.front_overhang = 0.5;
  u.length = L + 0.5;  // rear of the body at the fixed axle
  const Vehicle v{"A-M wagon", "test", {u}};
  const double S = 30.0;
  const Trajectory traj = solve_with(v, Path({{0, 0}, pi / 2}, {make_straight(S)}), {pi});
  const SweptPath sw = sweep(traj);

  const Track& inner_corner = find_track(sw, TrackKind::body_corner, 0, -1, false);
  const Track& outer_corner = find_track(sw, TrackKind::body_corner, 0, +1, false);
  const Track& inner_wheel = find_track(sw, TrackKind::wheel, 0, -1, false, 1);
  const Track& outer_wheel = find_track(sw, TrackKind::wheel, 0, +1, false, 1);
  double worst = 0, worst_boundary = 0;
  for (const Track* tr : {&inner_corner, &inner_wheel, &outer_corner, &outer_wheel}) {
    const double w = tr->side < 0 ? W : -W;
    REQUIRE(tr->points.size() == tr->s.size());
    REQUIRE(tr->points.size() > 10);
    for (std::size_t k = 0; k < tr->s.size(); ++k)
      worst = std::max(worst, (tr->points[k] - am_corner_with_width(L, w, tr->s[k])).norm());
  }
  // Once it stops moving outwards (dx/ds = 0 in (6.8): sinh(s/L) = W/L — "the inner back wheel
  // reverses direction slightly"; before that the rear edge sweeps over its path) the inner rear
  // corner traces the inner boundary of the swept area: the envelope passes within its tolerance
  // of (6.8)-(6.9).
  for (double s = L * std::asinh(W / L) + 0.05; s <= S; s += 0.25)
    worst_boundary = std::max(worst_boundary, boundary_distance(sw, am_corner_with_width(L, W, s)));
  INFO("track error " << worst << " m, boundary error " << worst_boundary << " m");
  CHECK(worst < 1e-8);
  CHECK(worst_boundary <= sw.tolerance);

  // Offtracking of the axle from the y axis: (6.5), x0 = L sech(s/L); largest at s = 0.
  const Metrics m = analyze(traj, sw, 0.1);
  double worst_off = 0;
  for (std::size_t k = 0; k < m.s.size(); ++k)
    worst_off = std::max(worst_off, std::abs(m.offtracking[0][k] - L / std::cosh(m.s[k] / L)));
  INFO("offtracking error " << worst_off);
  CHECK(worst_off < 1e-8);
  CHECK(m.max_offtracking[0] == Approx(L).margin(1e-9));
  CHECK(m.max_steer == Approx(pi / 2).margin(1e-9));  // starts at right angles
  CHECK_FALSE(m.arc);
}

TEST_CASE("geom.metrics.right_turn_and_reverse_the_centre_is_on_the_side_kappa_names") {
  const Vehicle v = single(6.0);
  // Forward right turn from the origin heading north: centre at (R, 0).
  {
    const Path p({{0, 0}, pi / 2}, {make_straight(10), make_arc(20, pi / 2, false)});
    const Trajectory t = solve_with(v, p);
    const Metrics m = analyze(t, sweep(t));
    REQUIRE(m.arc);
    CHECK(m.arc->turn_side == -1);
    CHECK((m.arc->centre - Vec2(20, 10)).norm() < 1e-12);
    CHECK(m.arc->ctr == Approx(20));
    // Outer wheel on the left, at R + t/2 when the arc begins (the vehicle aligned).
    CHECK(m.arc->outer_front_wheel_radius == Approx(20 + 1.25).margin(0.005));
    CHECK(m.arc->min_inside_radius > 0);
  }
  // Backing round a left arc: the centre stays on the vehicle's left.
  {
    const Path p({{0, 0}, pi / 2}, {make_arc(20, pi / 4, true, true)});
    const Trajectory t = solve_with(v, p);
    const Metrics m = analyze(t, sweep(t));
    REQUIRE(m.arc);
    CHECK(m.arc->turn_side == +1);
    CHECK((m.arc->centre - Vec2(-20, 0)).norm() < 1e-12);
  }
}

TEST_CASE("geom.metrics.a_tight_circle_whose_swept_area_covers_the_centre") {
  // Single unit, L = 6, R = sqrt(37): the axle runs at R1 = 1 m, so the 2.5 m body covers the
  // centre. The minimum inside radius is 0 and the width is measured from the centre outwards
  // (to the front outer corner's steady radius hypot(R1 + 1.25, L + 1)), not across the turn.
  const double L = 6, R = std::sqrt(37.0), R1 = 1.0;
  // Started in its steady state (steered by atan(L / R1)), so nothing of a transient sticks out.
  const Path p({{R, 0}, pi / 2}, {make_arc(R, 1.25 * 2 * pi, true)});
  const Trajectory t = solve_with(single(L), p, {pi / 2 - std::atan(L / R1)});
  const SweptPath sw = sweep(t);
  const Metrics m = analyze(t, sw);
  REQUIRE(m.arc);
  CHECK(m.arc->swept_inner_radius == 0.0);
  // The inner wheel (1.25 m inboard of the axle on R1 = 1 m) runs 0.25 m beyond the centre.
  CHECK(m.arc->min_inside_radius == Approx(0.25).margin(sw.tolerance));
  const double outer = std::hypot(R1 + 1.25, L + 1.0);
  INFO("width error " << m.swept_width.back() - outer);
  CHECK(std::abs(m.swept_width.back() - outer) <= 2 * sw.tolerance);
  CHECK(m.max_swept_width <= outer + 2 * sw.tolerance);
}

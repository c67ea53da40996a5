// Alexander–Maddocks 1988 §6 (6.5)-(6.12) and §7 (corner.hpp) against the simulator.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/oracles.hpp"
#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/corner.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

Trajectory run(const Vehicle& v, const Path& p, std::vector<double> init, Method m,
               double tol = 1e-11) {
  SolveOptions o;
  o.method = m;
  o.tolerance = tol;
  o.initial_headings = std::move(init);
  return solve(v, p, o);
}

// The simple turn of §6, simulated: the steering point goes up +y from the origin, the unit
// starting at right angles (heading pi, rear axle at (L, 0)); the inner (right) rear wheel.
struct SimpleTurn {
  double L, W;
  Trajectory t;
  SimpleTurn(double L_, double W_, double length, Method m = Method::adaptive)
      : L(L_),
        W(W_),
        t(run(single(L_), Path({{0, 0}, pi / 2}, {make_straight(length)}), {pi}, m)) {}
  Vec2 wheel(double s) const {
    const VehicleState st = t.at(s);
    const double th = st.theta[0];
    return st.rear[0] + W * Vec2(std::sin(th), -std::cos(th));
  }
};

// The equal-lane root of (6.12): w = L [sech^-1(w/L) - sqrt(1 - (w/L)^2)], by bisection.
double equal_root_612(double L) {
  double a = 1e-9 * L, b = L;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (figliolini_linear_y(L, m) > m ? a : b) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("geom.corner.simple_turn_6_5_6_9_against_the_solver") {
  for (double W : {0.0, 0.4, 1.3}) {
    for (Method m : {Method::exact, Method::adaptive}) {
      const SimpleTurn st(4.0, W, 30.0, m);
      double worst = 0, worst_oracle = 0;
      for (double s = 0; s <= 30.0; s += 0.05) {
        const Vec2 ref = simple_turn_point(4.0, W, s);
        worst = std::max(worst, (st.wheel(s) - ref).norm());
        worst_oracle = std::max(worst_oracle, (am_corner_with_width(4.0, W, s) - ref).norm());
      }
      INFO("W = " << W << " method " << int(m) << ": worst " << worst);
      CHECK(worst < (m == Method::exact ? 1e-13 : 1e-9));
      CHECK(worst_oracle < 1e-14);
    }
  }
  // (6.7) is the parametric curve with s eliminated.
  for (double s = 0.01; s < 20; s *= 1.3) {
    const Vec2 r = simple_turn_point(2.5, 0.0, s);
    CHECK(std::abs(simple_turn_y(2.5, r.x()) - r.y()) < 1e-13 * (1 + r.y()));
  }
  CHECK(std::isnan(simple_turn_y(2.5, 2.6)));
}

TEST_CASE("geom.corner.simple_turn_6_11_inverts_6_8") {
  const double L = 3.0;
  for (double W : {0.2, 1.0, 2.5}) {
    for (double x = W + 0.05; x < std::hypot(L, W); x += 0.07) {
      const auto s = simple_turn_s_at_x(L, W, x);
      for (double si : s) CHECK(std::abs(simple_turn_point(L, W, si).x() - x) < 1e-12);
      // The two roots straddle the cusp sinh(s/L) = W/L.
      CHECK(s[0] <= L * std::asinh(W / L) + 1e-12);
      CHECK(s[1] >= L * std::asinh(W / L) - 1e-12);
    }
    CHECK(std::isnan(simple_turn_s_at_x(L, W, W)[0]));
    CHECK(std::isnan(simple_turn_s_at_x(L, W, std::hypot(L, W) + 0.01)[1]));
  }
}

TEST_CASE("geom.corner.feasibility_6_12_against_a_brute_force_search_with_the_simulator") {
  // For a grid of lane widths (X turned to, Y turned from), simulate the simple turn and check
  // whether the inner rear wheel stays in the L-shaped road; compare with (6.12) and its W > 0
  // extension. Cells within the sampling resolution of the boundary are compared through the
  // boundary itself, located on the simulated path by bisection.
  const double L = 5.0, length = 60.0, h = 0.01;
  for (double W : {0.0, 0.8}) {
    const SimpleTurn st(L, W, length);
    std::vector<Vec2> track;
    for (double s = 0; s <= length; s += h) track.push_back(st.wheel(s));
    int agree = 0, near = 0;
    double worst_boundary = 0;
    for (double X = 0.1; X < 1.3 * L; X += 0.173) {
      // Simulated boundary: sup of y over the wheel's path where x > X (y before the turn: W).
      double ymax = W;
      for (std::size_t i = 0; i < track.size(); ++i) {
        if (track[i].x() > X) ymax = std::max(ymax, track[i].y());
        if (i + 1 < track.size() && track[i].x() > X && track[i + 1].x() <= X) {
          double a = i * h, b = (i + 1) * h;  // refine the exit crossing on the trajectory
          for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (a + b);
            (st.wheel(mid).x() > X ? a : b) = mid;
          }
          ymax = std::max(ymax, st.wheel(a).y());
        }
      }
      const bool never_exits = track.back().x() > X;  // X <= W: the wheel tends to x = W
      const double formula = simple_turn_min_from_width(L, W, X);
      if (never_exits) {
        CHECK(formula == INFINITY);
        continue;
      }
      worst_boundary = std::max(worst_boundary, std::abs(ymax - formula));
      for (double Y = 0.0; Y < 3 * L; Y += 0.129) {
        bool inside = true;
        for (const Vec2& p : track)
          if (p.x() > X && p.y() > Y) inside = false;
        if (W > Y) inside = false;  // the approach straight
        if (std::abs(Y - formula) < 2 * h) {
          ++near;
          continue;
        }
        CHECK(inside == simple_turn_feasible(L, W, X, Y));
        ++agree;
      }
    }
    INFO("W = " << W << ": " << agree << " cells agree, " << near << " near the boundary; worst "
                << "boundary difference " << worst_boundary << " m");
    CHECK(agree > 700);
    CHECK(worst_boundary < 1e-9);
  }
  CHECK_THROWS_AS(simple_turn_min_from_width(0.0, 0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(simple_turn_min_from_width(1.0, -0.1, 1.0), std::invalid_argument);
  CHECK(simple_turn_min_from_width(1.0, 0.0, 1.5) == 0.0);
  CHECK(simple_turn_min_from_width(1.0, 0.3, 0.3) == INFINITY);
}

TEST_CASE("geom.corner.distinguished_position_both_ends_on_the_rays_three_normals_concurrent") {
  for (double gamma_deg : {30.0, 60.0, 89.0, 90.0, 120.0, 170.0}) {
    const double gamma = rad(gamma_deg);
    for (double rear : {0.3, 2.0, 5.0, 9.7}) {
      const CornerBody body{rear, 10.0 - rear, 0.0};
      const DistinguishedTrajectory tr(gamma, body);
      const DistinguishedPosition& P = tr.distinguished();
      INFO("gamma " << gamma_deg << " rear " << rear);
      const CornerPose& c = P.pose;
      const Vec2 u2 = unit(gamma);
      CHECK(std::abs(c.rear_end.y()) < 1e-14);                            // E_a on ray 1
      CHECK((c.front_end - P.q * u2).norm() < 1e-13);                     // E_b on ray 2
      CHECK(std::abs((c.front_end - c.rear_end).norm() - 10.0) < 1e-13);  // length D
      // C on the normal to ray 1 at E_a, the normal to ray 2 at E_b, the normal to the body at A.
      CHECK(std::abs(P.centre.x() - c.rear_end.x()) < 1e-13);
      CHECK(std::abs((P.centre - c.front_end).dot(u2)) < 1e-12);
      CHECK(std::abs((P.centre - c.axle).dot(unit(c.heading))) < 1e-12);
      // Independent root: bisection on p of f(p) = q (q - p cos gamma) / D - rear, with
      // q = p cos gamma + sqrt(D^2 - p^2 sin^2 gamma) (the branch with the body above ray 1).
      auto f = [&](double p) {
        const double r =
            std::sqrt(std::max(0.0, 100.0 - p * p * std::sin(gamma) * std::sin(gamma)));
        const double q = p * std::cos(gamma) + r;
        return q * r / 10.0 - rear;
      };
      // f is monotone on [p_lo, p_hi]: from the peak (where it may exceed D for gamma < 90) down.
      double a = 0.0, b = 10.0 / std::sin(gamma);
      if (gamma < pi / 2) a = 10.0 * std::sin(0.5 * (pi / 2 - gamma)) / std::sin(gamma);
      for (int k = 0; k < 200; ++k) {
        const double m = 0.5 * (a + b);
        (f(m) > 0 ? a : b) = m;
      }
      CHECK(std::abs(a - P.p) < 1e-11);
    }
  }
  CHECK_THROWS_AS(DistinguishedTrajectory(rad(60), {0.0, 5.0, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(DistinguishedTrajectory(pi, {1.0, 5.0, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(DistinguishedTrajectory(1.0, {-1.0, 5.0, 0.0}), std::invalid_argument);
  CHECK_NOTHROW(DistinguishedTrajectory(rad(90), {0.0, 5.0, 1.0}));
}

TEST_CASE("geom.corner.distinguished_trajectory_each_phase_is_the_solver_s_tractrix") {
  const double gamma = rad(100);
  const CornerBody body{3.0, 9.0, 2.5};
  const DistinguishedTrajectory tr(gamma, body);
  const CornerPose c0 = tr.distinguished().pose;
  // Phase 2: the front end pulled out along ray 2, unit of wheelbase `front` from heading theta*.
  const Trajectory t2 = run(single(body.front), Path({c0.front_end, gamma}, {make_straight(40)}),
                            {c0.heading}, Method::adaptive);
  // Phase 1 in reverse time: the rear end pulled out along ray 1 (heading 0), the unit E_a <- A
  // with wheelbase `rear` pointing the other way.
  const Trajectory t1 = run(single(body.rear), Path({c0.rear_end, 0.0}, {make_straight(20)}),
                            {c0.heading + pi}, Method::adaptive);
  double worst = 0;
  for (double t = 0; t <= 40; t += 0.1)
    worst = std::max(worst, (tr.at(t).axle - t2.at(t).rear[0]).norm());
  for (double t = 0; t <= 20; t += 0.1)
    worst = std::max(worst, (tr.at(-t).axle - t1.at(t).rear[0]).norm());
  INFO("worst axle difference " << worst);
  CHECK(worst < 1e-9);
  // Continuity at the switch and the asymptotes.
  CHECK((tr.at(-1e-12).inner_wheel - tr.at(1e-12).inner_wheel).norm() < 1e-10);
  CHECK(std::abs(tr.at(tr.t_min()).heading - pi) < 1e-15);
  CHECK(std::abs(tr.at(tr.t_max()).heading - gamma) < 1e-15);
}

TEST_CASE("geom.corner.axle_at_the_rear_end_of_a_90_degree_corner_reproduces_6_8_6_12") {
  // With the axle at the rear end the distinguished trajectory is the simple turn of §6 with the
  // outer side on the rays: the envelope is (6.8)-(6.9) with L = D, W = B, and the lanes obey
  // (6.12) (W = 0) or its extension.
  for (double B : {0.0, 1.2}) {
    const double D = 6.0;
    const DistinguishedTrajectory tr(pi / 2, {0.0, D, B});
    double worst = 0;
    for (double s = 0; s <= 50; s += 0.25) {
      const Vec2 P = tr.at(s).inner_wheel;
      const Vec2 ref = simple_turn_point(D, B, s);
      worst = std::max(worst, (P - ref).norm());
    }
    CHECK(worst < 1e-13);
    for (double w1 = B + 0.05; w1 < 2 * D; w1 += 0.37) {
      const double w2 = min_exit_width(tr, w1);
      // w2 is the narrowest road turned to: the boundary Y(X = w2) = w1 of (6.12).
      if (w2 > B + 1e-9) CHECK(std::abs(simple_turn_min_from_width(D, B, w2) - w1) < 1e-9);
    }
    const CornerLanes lanes = narrowest_equal_lanes(pi / 2, {0.0, D, B});
    REQUIRE(lanes.supported);
    if (B == 0) CHECK(std::abs(lanes.width - equal_root_612(D)) < 1e-11);
    CHECK(std::abs(simple_turn_min_from_width(D, B, lanes.width) - lanes.width) < 1e-9);
  }
}

TEST_CASE("geom.corner.axle_at_mid_length_narrowest_lanes_d_cos_gamma_2_2") {
  // Symmetric body: the limiting configuration is the distinguished position itself (both ends on
  // the rays, where A–M say the rolling and sliding envelopes touch).
  for (double gamma_deg : {45.0, 60.0, 90.0, 135.0, 160.0}) {
    const double g = rad(gamma_deg), D = 8.0;
    const CornerLanes lanes = narrowest_equal_lanes(g, {D / 2, D / 2, 0.0});
    INFO("gamma " << gamma_deg);
    REQUIRE(lanes.supported);
    CHECK(std::abs(lanes.width - 0.5 * D * std::cos(g / 2)) < 1e-11);
    CHECK(std::abs(lanes.limiting.t) < 1e-9);
  }
  // A–M: "the narrowest lanes can be traversed with the axle at mid-length".
  const double mid = narrowest_equal_lanes(pi / 2, {4.0, 4.0, 0.0}).width;
  for (double rear : {0.0, 1.0, 2.5, 3.5, 4.5, 6.0, 8.0})
    CHECK(narrowest_equal_lanes(pi / 2, {rear, 8.0 - rear, 0.0}).width >= mid - 1e-12);
}

TEST_CASE("geom.corner.envelope_bounds_the_whole_body_and_the_body_stays_in_the_wedge") {
  // Brute force over the rectangle (edges sampled every 1/40 of their length) and the trajectory:
  // the widest min(d1, d2) of any body point is the inner wheel's, and no point leaves the wedge.
  struct Case {
    double gamma_deg;
    CornerBody body;
  };
  for (const Case& k :
       {Case{90, {2.0, 10.0, 2.5}}, Case{90, {3.5, 7.0, 0.0}}, Case{120, {1.0, 12.0, 2.6}},
        Case{150, {4.0, 4.0, 2.0}}, Case{60, {3.0, 5.0, 0.0}}, Case{60, {3.0, 9.0, 0.5}}}) {
    const double g = rad(k.gamma_deg);
    const DistinguishedTrajectory tr(g, k.body);
    const CornerLanes lanes = narrowest_equal_lanes(g, k.body);
    INFO("gamma " << k.gamma_deg << " rear " << k.body.rear << " front " << k.body.front
                  << " width " << k.body.width);
    REQUIRE(lanes.supported);
    double widest = -1, outside = 0;
    for (double t = tr.t_min() / 4; t <= tr.t_max() / 4; t += 0.01) {
      const CornerPose c = tr.at(t);
      for (int e = 0; e < 4; ++e) {
        const Vec2 a = c.corners[e], b = c.corners[(e + 1) % 4];
        for (int i = 0; i <= 40; ++i) {
          const Vec2 P = a + (b - a) * (i / 40.0);
          widest = std::max(widest, std::min(tr.d1(P), tr.d2(P)));
          outside = std::max({outside, -tr.d1(P), -tr.d2(P)});
        }
      }
    }
    // The maximum is a kink (the envelope crossing the line d1 = d2), so coarse samples miss it
    // by ~ slope x spacing: resample t finely around the limiting pose, where the inner wheel (a
    // body point) attains it.
    double fine = -1;
    for (double t = lanes.limiting.t - 0.02; t <= lanes.limiting.t + 0.02; t += 1e-5) {
      const Vec2 P = tr.at(t).inner_wheel;
      fine = std::max(fine, std::min(tr.d1(P), tr.d2(P)));
    }
    INFO("w* " << lanes.width << " brute force " << widest << " (fine " << fine << ") outside "
               << outside);
    CHECK(outside < 1e-12);
    CHECK(widest <= lanes.width + 1e-12);
    CHECK(fine <= lanes.width + 1e-12);
    CHECK(fine >= lanes.width - 2e-5);
  }
}

TEST_CASE("geom.corner.proposition_5_no_circular_arc_strategy_needs_narrower_lanes") {
  // Other strategies, simulated: the outer front corner steered along ray 1, a circular arc of
  // radius R tangent to both rays, and ray 2; the whole maneuver is then translated inwards along
  // the bisector just enough for every body point to stay in the wedge. The equal lane width it
  // needs (widest min(d1, d2) over the body) is at least the distinguished trajectory's.
  const double g = pi / 2;
  for (const CornerBody& body :
       {CornerBody{2.0, 9.0, 0.0}, CornerBody{3.0, 8.0, 2.5}, CornerBody{5.0, 5.0, 1.0}}) {
    const double w_star = narrowest_equal_lanes(g, body).width;
    const double D = body.length();
    for (double R : {0.3 * D, 0.6 * D, D, 1.5 * D, 2.5 * D}) {
      // Lead = outer front corner, coming in along y = 0 heading pi from far out; unit of
      // wheelbase `front` (front end -> axle).
      const double run_in = 4 * D;
      const Path path({{R + run_in, 0.0}, pi},
                      {make_straight(run_in), make_arc(R, pi / 2, false), make_straight(4 * D)});
      const Trajectory t = run(single(body.front), path, {}, Method::exact);
      double widest = -1e300, low = 1e300;
      for (double s = 0; s <= path.length(); s += 0.01) {
        const VehicleState st = t.at(s);
        const Vec2 e = unit(st.theta[0]), n_in(e.y(), -e.x());
        const Vec2 A = st.rear[0];
        for (int i = 0; i <= 20; ++i) {
          const Vec2 outer = A + (-body.rear + D * i / 20.0) * e;
          for (const Vec2& P : {outer, Vec2(outer + body.width * n_in)}) {
            widest = std::max(widest, std::min(P.y(), P.x()));
            low = std::min({low, P.x(), P.y()});
          }
        }
      }
      const double shift = std::max(0.0, -low);  // inward translation along the bisector
      INFO("body " << body.rear << "/" << body.front << "/" << body.width << " R " << R
                   << ": needs " << widest + shift << ", distinguished " << w_star);
      CHECK(widest + shift >= w_star - 1e-6);
    }
  }
}

TEST_CASE("geom.corner.reversing_and_min_exit_width") {
  // Equal lanes: backing round (the reversed body) needs the same width, by time reversal and
  // reflection in the bisector. Unequal lanes (A–M): with the axle in the rear half, backing lets
  // a wide entry lane buy a narrower exit lane than driving forwards does.
  for (double gdeg : {60.0, 90.0, 135.0}) {
    const double g = rad(gdeg);
    const CornerBody bus{2.0, 9.0, 2.5}, reversed{9.0, 2.0, 2.5};
    const double w = narrowest_equal_lanes(g, bus).width;
    CHECK(narrowest_equal_lanes(g, reversed).width == Approx(w).epsilon(1e-11));
    const DistinguishedTrajectory fw(g, bus), bk(g, reversed);
    CHECK(min_exit_width(bk, 1.5 * w) < min_exit_width(fw, 1.5 * w));
  }
  const DistinguishedTrajectory tr(rad(110), {2.0, 8.0, 1.0});
  const CornerLanes lanes = narrowest_equal_lanes(rad(110), {2.0, 8.0, 1.0});
  CHECK(std::abs(min_exit_width(tr, lanes.width) - lanes.width) < 1e-9);
  CHECK(min_exit_width(tr, 0.5) == INFINITY);
  // Wider entry, narrower exit (monotone feasibility curve).
  CHECK(min_exit_width(tr, lanes.width + 1) < lanes.width);
}

TEST_CASE("geom.corner.sharp_corner_with_a_wide_body_is_flagged_when_the_prescription_fails") {
  // gamma < 90 with width and the axle near an end: an inner corner crosses the outer boundary.
  const CornerLanes bad = narrowest_equal_lanes(rad(30), {0.5, 11.0, 2.5});
  CHECK_FALSE(bad.supported);
  CHECK(std::isnan(bad.width));
  CHECK_THAT(bad.reason, Catch::Contains("do not give the optimal strategy"));
}

// The regulatory tests on the transient (geom/theory/guided_turn.hpp, regulatory.hpp). Oracle:
// the circular (and linear) tractrix in closed form for one rigid unit — the guided point G on
// the circle, Q = G - x_G e its tractrix, tan(beta / 2) of beta = phi - theta a Möbius function
// of the arc length — against the lead path solved and driven with the solver; the steady
// annulus (eu_annulus.hpp, steady.hpp) for the semitrailer; SAE J695 circles in closed form.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "geom/vehicles.hpp"
#include "offtrack/geom/theory/eu_annulus.hpp"
#include "offtrack/geom/theory/regulatory.hpp"

using namespace offtrack::geom;
using offtrack::test::rigid_unit;

namespace {

/// Unit 1's heading theta(u) when G runs `a0` straight, then round a circle of radius rho (left),
/// then (after `arc` metres) straight: the tractrix with rod x_G in closed form.
///   arc:  beta' = 1/rho - sin(beta)/x_G; t = tan(beta/2): (t - t+) / (t - t-) = A0 exp(D u),
///         t+- = (c +- D) / k, k = 1/rho, c = 1/x_G, D = sqrt(c^2 - k^2);
///   exit: beta' = -sin(beta)/x_G: tan(beta/2) = tan(beta_1/2) exp(-u/x_G).
struct ClosedTractrix {
  double a0, rho, arc, xg;
  double beta_on_arc(double u) const {
    const double k = 1 / rho, c = 1 / xg, D = std::sqrt(c * c - k * k);
    const double tp = (c + D) / k, tm = (c - D) / k;
    const double A = tp / tm * std::exp(D * u);
    return 2 * std::atan((tp - A * tm) / (1 - A));
  }
  /// G, its direction phi and theta at G's arc length u.
  void at(double u, Vec2& g, double& phi, double& theta) const {
    const Vec2 o(a0, rho);
    if (u <= a0) {
      g = {u, 0};
      phi = theta = 0;
      return;
    }
    const double ua = std::min(u - a0, arc);
    phi = ua / rho;
    g = o + rho * Vec2(std::sin(phi), -std::cos(phi));
    double beta = beta_on_arc(ua);
    if (u - a0 > arc) {
      const double ue = u - a0 - arc;
      beta = 2 * std::atan(std::tan(beta / 2) * std::exp(-ue / xg));
      g += ue * Vec2(std::cos(phi), std::sin(phi));
    }
    theta = phi - beta;
  }
};

/// Largest f over [a, b] by 20000 samples and golden refinement (the oracle's own search).
double oracle_max(double a, double b, const std::function<double(double)>& f) {
  const int m = 20000;
  int kb = 0;
  double best = -1e300;
  for (int k = 0; k <= m; ++k) {
    const double v = f(a + (b - a) * k / m);
    if (v > best) best = v, kb = k;
  }
  double lo = a + (b - a) * std::max(0, kb - 1) / m, hi = a + (b - a) * std::min(m, kb + 1) / m;
  for (int it = 0; it < 100; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (f(m1) < f(m2) ? lo : hi) = f(m1) < f(m2) ? m1 : m2;
  }
  return std::max(best, f(0.5 * (lo + hi)));
}

/// World position of the unit-frame point (x, y) (from the rear axle) with G = (xg, yg) at g.
Vec2 body_point(Vec2 g, double theta, double xg, double yg, double x, double y) {
  const Vec2 e(std::cos(theta), std::sin(theta)), n(-e.y(), e.x());
  return g + (x - xg) * e + (y - yg) * n;
}

}  // namespace

TEST_CASE("geom.regulatory.guided_corner_follows_its_circle") {
  const Vehicle v{"rigid", "test", {rigid_unit(6.1, 1.2, 9.1, 2.44, 2.44)}};
  const Vec2 corner(v.units[0].body_front_x(), -1.22);
  GuideCourse c;
  c.approach = 2;
  c.radius = 12.5;
  c.angle = 2 * pi;
  const GuidedTurn t = guided_turn(v, corner, c);
  CHECK(t.guide_error < 1e-6);
  // The lead path's steering at the samples against the closed form (the heading theta).
  const ClosedTractrix ct{2, 12.5, 2 * pi * 12.5, corner.x()};
  double worst = 0;
  for (std::size_t k = 0; k < t.u.size(); ++k) {
    Vec2 g;
    double phi, theta;
    ct.at(t.u[k], g, phi, theta);
    worst = std::max(worst, std::abs(t.theta[k] - theta));
  }
  CHECK(worst < 1e-10);
  // Bad input: a point behind the rear axle, a steered unit-1 axle.
  CHECK_THROWS_AS(guided_turn(v, Vec2(-1, 0), c), std::invalid_argument);
  Vehicle rs = v;
  rs.units[0].steer.mode = SteerMode::rear;
  rs.units[0].steer.gain = 0.2;
  CHECK_THROWS_AS(guided_turn(rs, corner, c), std::invalid_argument);
}

TEST_CASE("geom.regulatory.annulus_single_unit_against_the_closed_tractrix") {
  // A 9.1 m rigid truck (test data): wheelbase 6.1 m, front overhang 1.2 m, 2.44 m wide.
  const Unit u = rigid_unit(6.1, 1.2, 9.1, 2.44, 2.44);
  const Vehicle v{"rigid", "test", {u}};
  const AnnulusRun r = annulus_run(v);
  const double xg = u.body_front_x(), yg = -0.5 * u.width, rho = 12.5, a0 = 2.0;
  const ClosedTractrix ct{a0, rho, 4 * pi * rho, xg};
  auto corners = [&](double uu, auto&& f) {
    Vec2 g;
    double phi, theta;
    ct.at(uu, g, phi, theta);
    for (double x : {u.body_front_x(), u.body_rear_x()})
      for (double y : {-0.5 * u.width, 0.5 * u.width}) f(body_point(g, theta, xg, yg, x, y));
  };
  // Swing-out beyond y = 0 (the right side when straight), approach and first half lap.
  const double swing = oracle_max(0, a0 + pi * rho, [&](double uu) {
    double m = -1e300;
    corners(uu, [&](Vec2 p) { m = std::max(m, -p.y()); });
    return m;
  });
  INFO("swing-out " << r.swing_out.value << " oracle " << swing);
  CHECK(swing > 0.02);  // the 1.8 m rear overhang swings out (3.5 cm)
  CHECK(r.swing_out.value == Approx(swing).margin(1e-6));
  CHECK(r.swing_out.unit == 0);
  // The second lap: outer = the guided corner on 12.5 m; inner = the body's inner side.
  const Vec2 o(a0, rho);
  const double outer = oracle_max(a0 + 2 * pi * rho, a0 + 4 * pi * rho, [&](double uu) {
    double m = 0;
    corners(uu, [&](Vec2 p) { m = std::max(m, (p - o).norm()); });
    return m;
  });
  CHECK(r.outer.value == Approx(outer).margin(1e-6));
  CHECK(r.outer.value == Approx(12.5).margin(1e-6));
  const double inner = -oracle_max(a0 + 2 * pi * rho, a0 + 4 * pi * rho, [&](double uu) {
    Vec2 g;
    double phi, theta;
    ct.at(uu, g, phi, theta);
    // the inner side's nearest point to O: O in the unit frame, clamped to the rectangle
    const Vec2 rear = body_point(g, theta, xg, yg, 0, 0);
    const Vec2 e(std::cos(theta), std::sin(theta)), n(-e.y(), e.x());
    const Vec2 q(((o - rear).dot(e)), (o - rear).dot(n));
    const Vec2 near(std::clamp(q.x(), u.body_rear_x(), u.body_front_x()),
                    std::clamp(q.y(), -0.5 * u.width, 0.5 * u.width));
    return -(q - near).norm();
  });
  CHECK(r.inner.value == Approx(inner).margin(1e-6));
  // After a whole circle the unit is within 1 mm of the steady state (eu_annulus.hpp's closed
  // form: inner = sqrt(12.5^2 - X^2) - w).
  const double X = std::max(std::abs(u.body_front_x()), std::abs(u.body_rear_x()));
  CHECK(r.inner.value == Approx(std::sqrt(12.5 * 12.5 - X * X) - u.width).margin(1e-3));
}

TEST_CASE("geom.regulatory.annulus_semitrailer_settles_to_the_steady_annulus") {
  // The 16.5 m semitrailer of the library (templates/vehicles/eu-semitrailer-16-5.toml).
  Unit tractor = rigid_unit(3.6, 1.4, 5.8, 2.55, 2.55);
  tractor.hitch = 0.5;
  const Unit trailer = rigid_unit(7.7, 1.59, 13.59, 2.55, 2.55);
  const Vehicle v{"EU 16.5 m", "test", {tractor, trailer}};
  const AnnulusRun r = annulus_run(v);
  const AnnulusResult steady = eu_annulus(v);
  CHECK(r.turn.guide_error < 1e-6);
  CHECK(r.outer.value == Approx(12.5).margin(1e-6));
  // the trailer comes in from outside: the second lap's inner radius is at least the steady one,
  // and within 5 cm of it after one lap
  CHECK(r.inner.value >= steady.inner_radius - 1e-9);
  CHECK(r.inner.value - steady.inner_radius < 0.05);
  CHECK(r.inner.unit == 1);
  // the swing-out is the tractor's rear or the trailer's and below the 0.8 m of § 32d (2) StVZO
  CHECK(r.swing_out.value > 0);
  CHECK(r.swing_out.value < 0.8);
}

TEST_CASE("geom.regulatory.annulus_semitrailer_against_an_independent_integration") {
  // The oracle: unit 1 by the closed tractrix, the semitrailer's heading integrated by hand
  // (classical Runge-Kutta, 1 mm of the corner's travel): its front point is the fifth wheel
  // K = R1 + lambda e1, dtheta2/du = (n2 . dK/du) / L2, dK/du = t_G + theta1' ((lambda - x_G) n1
  // + y_G e1). Every point sampled each millimetre (a maximum's sampling error ~1e-7 m).
  Unit tractor = rigid_unit(3.6, 1.4, 5.8, 2.55, 2.55);
  tractor.hitch = 0.5;
  const Unit trailer = rigid_unit(7.7, 1.59, 13.59, 2.55, 2.55);
  const Vehicle v{"EU 16.5 m", "test", {tractor, trailer}};
  const AnnulusRun r = annulus_run(v);
  const double xg = tractor.body_front_x(), yg = -0.5 * tractor.width, rho = 12.5, a0 = 2.0;
  const double lam = tractor.hitch, L2 = trailer.wheelbase;
  const ClosedTractrix ct{a0, rho, 4 * pi * rho, xg};
  auto kingpin_rate = [&](double uu, double th2) {
    Vec2 g;
    double phi, th1;
    ct.at(uu, g, phi, th1);
    const Vec2 e1(std::cos(th1), std::sin(th1)), n1(-e1.y(), e1.x());
    const Vec2 t(std::cos(phi), std::sin(phi));
    const double w1 = std::sin(phi - th1) / xg;
    const Vec2 dk = t + w1 * ((lam - xg) * n1 + yg * e1);
    const Vec2 n2(-std::sin(th2), std::cos(th2));
    return n2.dot(dk) / L2;
  };
  const Vec2 o(a0, rho);
  const double lap = a0 + 2 * pi * rho, end = a0 + 4 * pi * rho, h = 1e-3;
  double th2 = 0, swing = 0, outer = 0, inner = 1e300;
  const int steps = static_cast<int>(std::round(end / h));
  for (int k = 0; k <= steps; ++k) {
    const double uu = k * h;
    Vec2 g;
    double phi, th1;
    ct.at(uu, g, phi, th1);
    const Vec2 e1(std::cos(th1), std::sin(th1)), n1(-e1.y(), e1.x());
    const Vec2 r1 = g - xg * e1 - yg * n1;
    const Vec2 e2(std::cos(th2), std::sin(th2)), n2(-e2.y(), e2.x());
    const Vec2 r2 = r1 + lam * e1 - L2 * e2;
    struct Frame {
      Vec2 r, e, n;
      const Unit* u;
    };
    for (const Frame& f : {Frame{r1, e1, n1, &tractor}, Frame{r2, e2, n2, &trailer}}) {
      const Unit& u = *f.u;
      const double hw = 0.5 * u.width;
      for (double x : {u.body_front_x(), u.body_rear_x()})
        for (double y : {-hw, hw}) {
          const Vec2 p = f.r + x * f.e + y * f.n;
          if (uu <= a0 + pi * rho) swing = std::max(swing, -p.y());
          if (uu >= lap) outer = std::max(outer, (p - o).norm());
        }
      if (uu >= lap) {
        const Vec2 q((o - f.r).dot(f.e), (o - f.r).dot(f.n));
        const Vec2 near(std::clamp(q.x(), u.body_rear_x(), u.body_front_x()),
                        std::clamp(q.y(), -hw, hw));
        inner = std::min(inner, (q - near).norm());
      }
    }
    // RK4 step of the trailer heading
    const double k1 = kingpin_rate(uu, th2), k2 = kingpin_rate(uu + h / 2, th2 + h / 2 * k1),
                 k3 = kingpin_rate(uu + h / 2, th2 + h / 2 * k2),
                 k4 = kingpin_rate(uu + h, th2 + h * k3);
    th2 += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  INFO("swing " << r.swing_out.value << " oracle " << swing << "; inner " << r.inner.value
                << " oracle " << inner);
  CHECK(r.swing_out.value == Approx(swing).margin(1e-5));
  CHECK(r.outer.value == Approx(outer).margin(1e-5));
  CHECK(r.inner.value == Approx(inner).margin(1e-5));
}

TEST_CASE("geom.regulatory.low_speed_turn_single_unit_against_the_closed_tractrix") {
  const Unit u = rigid_unit(6.1, 1.2, 9.1, 2.44, 2.3);
  const Vehicle v{"rigid", "test", {u}};
  const LowSpeedTurn r = low_speed_turn(v);
  CHECK(r.turn.guide_error < 1e-6);
  const double xg = u.wheelbase, yg = -0.5 * u.track, rho = 12.5, a0 = 2.0;
  const double arc = 0.5 * pi * rho, exit = r.course.exit;
  CHECK(exit == Approx(2 * 9.1));
  const ClosedTractrix ct{a0, rho, arc, xg};
  const Vec2 o(a0, rho);
  auto d = [&](Vec2 p) {
    const Vec2 q = p - o;
    return std::hypot(std::max(q.x(), 0.0), std::max(-q.y(), 0.0));
  };
  auto each = [&](double uu, auto&& f) {
    Vec2 g;
    double phi, theta;
    ct.at(uu, g, phi, theta);
    for (double x : {u.body_front_x(), u.body_rear_x()})
      for (double y : {-0.5 * u.width, 0.5 * u.width}) f(body_point(g, theta, xg, yg, x, y));
    for (double x : {0.0, u.wheelbase})
      for (double y : {-0.5 * u.track, 0.5 * u.track}) f(body_point(g, theta, xg, yg, x, y));
  };
  const double total = a0 + arc + exit;
  const double outer = oracle_max(0, total, [&](double uu) {
    double m = 0;
    each(uu, [&](Vec2 p) { m = std::max(m, d(p)); });
    return m;
  });
  // the inner: the left side of the body (a corner, or O's foot on it inside the sector)
  const double inner = -oracle_max(0, total, [&](double uu) {
    double m = 1e300;
    each(uu, [&](Vec2 p) { m = std::min(m, d(p)); });
    Vec2 g;
    double phi, theta;
    ct.at(uu, g, phi, theta);
    const Vec2 rear = body_point(g, theta, xg, yg, 0, 0);
    const Vec2 e(std::cos(theta), std::sin(theta)), n(-e.y(), e.x());
    const Vec2 q((o - rear).dot(e), (o - rear).dot(n));
    const Vec2 near(std::clamp(q.x(), u.body_rear_x(), u.body_front_x()),
                    std::clamp(q.y(), -0.5 * u.width, 0.5 * u.width));
    return -std::min(m, (q - near).norm());
  });
  CHECK(r.outer.value == Approx(outer).margin(1e-6));
  CHECK(r.inner.value == Approx(inner).margin(1e-6));
  CHECK(r.swept_width == Approx(outer - inner).margin(2e-6));
  CHECK(r.outer.value > 12.5 + 0.01);  // the front corner outside the wheel's 12.5 m
}

TEST_CASE("geom.regulatory.sae_circles_single_unit_closed_form") {
  Unit u = rigid_unit(6.1, 1.2, 9.1, 2.44, 2.3);
  const Vehicle none{"rigid", "test", {u}};
  CHECK_THROWS_AS(sae_turning_circle(none), std::invalid_argument);
  const double lock = 40 * pi / 180;
  u.max_steer = lock;
  const Vehicle v{"rigid", "test", {u}};
  const SaeCircles c = sae_turning_circle(v);
  // rear axle centre on r = L / tan(lock); outer front tyre face at (L, r + t/2) from O;
  // the body's outer corners at (x, r + w/2)
  const double r = 6.1 / std::tan(lock);
  CHECK(c.lead_radius == Approx(6.1 / std::sin(lock)).epsilon(1e-14));
  CHECK(c.kerb_to_kerb == Approx(2 * std::hypot(6.1, r + 1.15)).epsilon(1e-13));
  const double X = std::max(std::abs(u.body_front_x()), std::abs(u.body_rear_x()));
  CHECK(c.wall_to_wall == Approx(2 * std::hypot(X, r + 1.22)).epsilon(1e-13));
  CHECK(c.combination_wall == c.wall_to_wall);
  CHECK(c.steady);
  // Driven from the tangent with the outer front tyre on the kerb-to-kerb circle, the unit
  // settles to the lock: the body's outer corner on the wall-to-wall circle by the second lap.
  const AnnulusRun run = circle_run(v, Vec2(u.wheelbase, -0.5 * u.track), 0.5 * c.kerb_to_kerb);
  CHECK(run.outer.value == Approx(0.5 * c.wall_to_wall).margin(1e-4));
}

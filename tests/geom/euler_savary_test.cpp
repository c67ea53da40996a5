// Alexander–Maddocks 1988 (3.1), (3.7), (3.8) on simulated multi-unit motion (euler_savary.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/euler_savary.hpp"

using namespace offtrack::geom;
using namespace offtrack::test;

namespace {

Trajectory run(const Vehicle& v, const Path& p, std::vector<double> init = {}) {
  SolveOptions o;
  o.tolerance = 1e-10;
  o.initial_headings = std::move(init);
  return solve(v, p, o);
}

// Arcs and spirals of both hands with straights between, lengths in metres.
Path mixed_path() {
  return Path({{0, 0}, 0.2},
              {make_straight(8), make_spiral(10, INFINITY, 15, true), make_arc(15, 1.2, true),
               make_spiral(8, 15, INFINITY, true), make_straight(5), make_arc(20, 1.5, false),
               make_spiral(12, 20, 40, false), make_arc(13, 2.5, true)});
}

// Five-point central differences of a track F(s) (test-side only: the library never
// differentiates numerically). Returns the curvature cross(F', F'') / |F'|^3.
template <class F>
double fd_curvature(F&& f, double s, double h) {
  const Vec2 m2 = f(s - 2 * h), m1 = f(s - h), p1 = f(s + h), p2 = f(s + 2 * h), c = f(s);
  const Vec2 d1 = (m2 - 8 * m1 + 8 * p1 - p2) / (12 * h);
  const Vec2 d2 = (-m2 + 16 * m1 - 30 * c + 16 * p1 - p2) / (12 * h * h);
  return cross(d1, d2) / std::pow(d1.norm(), 3);
}

struct Worst {
  double es = 0, cr = 0;
  int checked = 0;
};

Worst check_all(const Trajectory& t, double step) {
  Worst w;
  for (double s = 0.0; s <= t.length(); s += step) {
    for (std::size_t j = 0; j < t.vehicle().size(); ++j) {
      const UnitInstant k = unit_instant(t, s, j);
      // Nearly translating: theta_1 - theta_0 is then a difference of two headings ~pi and loses
      // eps pi / |theta_1| of its relative accuracy, which (3.8) inherits. Skip |Omega L| < 1e-7.
      if (std::abs(k.Omega) * k.L < 1e-7) continue;
      const EulerSavaryResiduals r = euler_savary_residuals(k);
      // Dimensionless (3.1) relative to its terms; (3.8) relative to the distances involved.
      w.es = std::max(w.es, std::abs(r.es0) / (1.0));
      w.es = std::max(w.es, std::abs(r.es1) / (1.0 + std::abs(k.omega1 / k.Omega)));
      w.cr = std::max(w.cr, std::abs(r.cr0) / (k.L + std::abs(k.r0)));
      w.cr = std::max(w.cr, std::abs(r.cr1) / (k.L + std::abs(k.r1)));
      ++w.checked;
    }
  }
  return w;
}

}  // namespace

TEST_CASE("geom.euler_savary.relations_hold_on_a_tractor_semitrailer_sayers_table_1") {
  const Trajectory t = run(sayers_table1(), mixed_path());
  const Worst w = check_all(t, 0.37);
  INFO("worst (3.1) " << w.es << ", worst (3.8) " << w.cr);
  CHECK(w.checked > 300);
  CHECK(w.es < 1e-9);
  CHECK(w.cr < 1e-9);
}

TEST_CASE("geom.euler_savary.relations_hold_on_doubles_with_negative_hitch_offset_table_2") {
  const Trajectory t = run(sayers_table2(), mixed_path());
  const Worst w = check_all(t, 0.41);
  INFO("worst (3.1) " << w.es << ", worst (3.8) " << w.cr);
  CHECK(w.checked > 800);
  CHECK(w.es < 1e-9);
  CHECK(w.cr < 1e-9);
}

TEST_CASE("geom.euler_savary.relations_hold_reversing_and_with_the_rear_axle_pushed_backwards") {
  // A single unit backed round an arc (theta_0 = pi while the rear axle runs backwards), and a
  // tight left turn (radius below the wheelbase) where the rear axle of unit 1 reverses: Sayers'
  // "pushed backwards" case, theta_0 switching between 0 and pi.
  const Path back({{0, 0}, 0.0}, {make_straight(3, true), make_arc(9, 0.8, true, true),
                                  make_spiral(6, 9, 20, false, true)});
  const Worst wb = check_all(run(single(3.0), back), 0.05);
  const Path tight({{0, 0}, 0.0}, {make_straight(2), make_arc(3.0, 4.0, true)});
  const Trajectory tt = run(sayers_table1(), tight);
  bool saw_pushed = false;
  for (double s = 0; s <= tt.length(); s += 0.05)
    if (unit_instant(tt, s, 1).theta0 == pi) saw_pushed = true;
  CHECK(saw_pushed);
  const Worst wt = check_all(tt, 0.05);
  INFO("reverse: (3.1) " << wb.es << " (3.8) " << wb.cr << "; tight: (3.1) " << wt.es << " (3.8) "
                         << wt.cr);
  CHECK(std::max(wb.es, wt.es) < 1e-9);
  CHECK(std::max(wb.cr, wt.cr) < 1e-9);
}

TEST_CASE("geom.euler_savary.curvatures_are_those_of_the_simulated_paths") {
  const Path path = mixed_path();
  const Trajectory t = run(sayers_table2(), path);
  double worst_lead = 0, worst_chain = 0, worst_fd = 0, worst_v = 0;
  for (double s = 1.0; s < path.length() - 1; s += 0.53) {
    const PathPoint pp = path.at(s);
    const UnitInstant k0 = unit_instant(t, s, 0);
    // Unit 1's front point is the lead point: its curvature is the path's (forward motion).
    worst_lead = std::max(worst_lead, std::abs(k0.kappa1 - pp.curvature));
    // The dolly (unit 3) has lambda = 0: the pup's front point is the dolly's rear axle.
    const UnitInstant k2 = unit_instant(t, s, 2), k3 = unit_instant(t, s, 3);
    worst_chain = std::max(worst_chain, std::abs(k3.kappa1 - k2.kappa0));
    // The hitch of unit j moves with unit j's rigid rotation about its instant centre.
    for (std::size_t j = 0; j + 1 < 4; ++j) {
      const UnitInstant a = unit_instant(t, s, j), b = unit_instant(t, s, j + 1);
      const Vec2 rel = b.front - a.centre;
      const Vec2 v = a.Omega * Vec2(-rel.y(), rel.x());
      worst_v = std::max(worst_v, (v - b.v_front).norm());
    }
    // Against the trajectory's own tracks by finite differences (where the path is smooth
    // enough around s for the stencil: away from segment boundaries by 2h).
    const double h = 0.02;
    bool smooth = true;
    for (std::size_t i = 1; i < path.size(); ++i)
      if (std::abs(path.segment_start(i) - s) < 3 * h) smooth = false;
    if (!smooth) continue;
    for (std::size_t j = 0; j < 4; ++j) {
      const UnitInstant k = unit_instant(t, s, j);
      const double fr = fd_curvature([&](double x) { return t.at(x).front[j]; }, s, h);
      const double rr = fd_curvature([&](double x) { return t.at(x).rear[j]; }, s, h);
      worst_fd = std::max({worst_fd, std::abs(fr - k.kappa1), std::abs(rr - k.kappa0)});
    }
  }
  INFO("lead " << worst_lead << " chain " << worst_chain << " rigid v " << worst_v << " fd "
               << worst_fd);
  CHECK(worst_lead < 1e-14);
  CHECK(worst_chain < 1e-12);
  CHECK(worst_v < 1e-12);
  // Finite differences of the dense output: truncation h^4 kappa^(5) and the interpolant's
  // error / h^2 bound this, not the library (measured 9e-10).
  CHECK(worst_fd < 1e-8);
}

TEST_CASE("geom.euler_savary.translation_and_pivoting_are_flagged") {
  // Dead straight: Omega = 0.
  const Trajectory t = run(sayers_table1(), Path({{0, 0}, 0}, {make_straight(10)}));
  const UnitInstant k = unit_instant(t, 5.0, 1);
  CHECK(k.translating);
  CHECK(std::isnan(k.centre.x()));
  CHECK(std::isnan(euler_savary_residuals(k).es1));
  CHECK(k.kappa1 == 0.0);  // (3.6): the hitch moves straight
  // A unit starting at right angles to its front point's path pivots about its rear axle: r_0 = 0
  // and r_1 = L (A–M Remark after Prop. 3).
  const Trajectory p = run(single(4.0), Path({{0, 0}, pi / 2}, {make_straight(1)}), {pi});
  const UnitInstant q = unit_instant(p, 0.0, 0);
  CHECK(std::abs(q.r0) < 1e-15);
  CHECK(std::abs(std::abs(q.r1) - 4.0) < 1e-14);
  CHECK(std::abs(euler_savary_residuals(q).cr0) < 1e-14);
  CHECK_THROWS_AS(unit_instant(p, 0.0, 1), std::out_of_range);
}

// General-motion Bresse circles (unit_bresse.hpp) from simulated trajectories against the drawbar
// closed forms of bresse.hpp (Figliolini 2023) on a line and on both circular tractrices.
#include <catch2/catch.hpp>
#include <cmath>

#include "geom/vehicles.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/bresse.hpp"
#include "offtrack/geom/theory/unit_bresse.hpp"

using namespace offtrack::geom;
using offtrack::test::single;

namespace {

Trajectory run(const Path& p, double a, double heading0) {
  SolveOptions o;
  o.method = Method::exact;
  o.initial_headings = {heading0};
  return solve(single(a), p, o);
}

void check_same(const UnitBresse& g, const DrawbarInvariants& d, double scale) {
  REQUIRE(g.ok);
  const double tol = 1e-9 * scale;
  CHECK((g.instant_center - d.instant_center).norm() < tol);
  CHECK(std::abs(g.diameter - d.inflection_diameter) < tol);
  CHECK((g.inflection_pole - d.inflection_pole).norm() < tol);
  CHECK((g.inflection_center - d.inflection_center).norm() < tol);
  CHECK((g.cuspidal_pole - d.cuspidal_pole).norm() < tol);
  CHECK((g.inflection_point_front - d.inflection_point_A).norm() < tol);
}

}  // namespace

TEST_CASE("geom.unit_bresse.linear_tractrix_matches_the_drawbar_closed_form") {
  const double a = 2.85;
  // Figliolini's frame: A runs up +Y from the origin, B starts at (a, 0) (unit heading 180 deg).
  const Trajectory t = run(Path({{0, 0}, pi / 2}, {make_straight(10)}), a, pi);
  for (double s : {0.3, 1.0, 2.5, 5.0}) {
    INFO("s = " << s);
    const DrawbarInvariants d = linear_drawbar(a, s);
    check_same(unit_bresse(t, s, 0), d, std::max(1.0, d.inflection_diameter));
    // A front point moving straight lies on its inflection circle (Figliolini §2).
    const UnitBresse g = unit_bresse(t, s, 0);
    CHECK(std::abs((t.at(s).front[0] - g.inflection_center).norm() - 0.5 * g.diameter) <
          1e-9 * g.diameter);
  }
}

TEST_CASE("geom.unit_bresse.circular_tractrices_match_the_drawbar_closed_forms") {
  const double a = 2.85, rA = 5.0;  // Figliolini's Figs. 11-12
  for (auto branch : {tractrix::Branch::inner, tractrix::Branch::outer}) {
    const tractrix::CircularTractrix c(a, rA, branch);
    const bool inner = branch == tractrix::Branch::inner;
    const Trajectory t =
        run(Path({{rA, 0}, pi / 2}, {make_arc(rA, 2 * pi, true)}), a, inner ? 0.0 : pi);
    for (double phi : {0.2, 0.7, 1.5, 3.0}) {
      INFO((inner ? "inner" : "outer") << " phi = " << phi);
      const DrawbarInvariants d = circular_drawbar(c, phi);
      check_same(unit_bresse(t, phi * rA, 0), d,
                 std::max({1.0, d.inflection_diameter, d.instant_center.norm()}));
    }
  }
}

TEST_CASE("geom.unit_bresse.every_unit_of_a_tractor_semitrailer_on_a_spiral_turn") {
  // No closed form: check the construction's own invariants on a multi-unit vehicle — the
  // inflection circle passes through I and F', the return circle is its mirror in the pole
  // tangent, and the poles lie on the axle line.
  const Vehicle v = offtrack::test::sayers_table1();
  const Path p({{0, 0}, 0}, {make_straight(10), make_spiral(12, INFINITY, 14, true),
                             make_arc(14, 1.2, true), make_spiral(12, 14, INFINITY, true)});
  const Trajectory t = solve(v, p);
  for (double s : {14.0, 22.0, 30.0, 38.0}) {
    for (std::size_t j = 0; j < v.size(); ++j) {
      INFO("s = " << s << " unit " << j + 1);
      const UnitBresse b = unit_bresse(t, s, j);
      REQUIRE(b.ok);
      const double r = 0.5 * b.diameter;
      CHECK(std::abs((b.instant_center - b.inflection_center).norm() - r) < 1e-9 * (1 + r));
      CHECK(std::abs((b.inflection_point_front - b.inflection_center).norm() - r) < 1e-9 * (1 + r));
      CHECK((b.return_center + b.inflection_center - 2 * b.instant_center).norm() < 1e-9 * (1 + r));
      const VehicleState st = t.at(s);
      const Vec2 e = (st.front[j] - st.rear[j]).normalized();
      CHECK(std::abs(cross(e, b.inflection_pole - b.instant_center)) < 1e-9 * (1 + r));
    }
  }
}

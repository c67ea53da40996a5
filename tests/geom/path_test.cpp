// Paths: Fresnel integrals, clothoid integral, segment evaluation, reverse semantics.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "geom/quadrature.hpp"
#include "offtrack/geom/core/fresnel.hpp"
#include "offtrack/geom/path/path.hpp"

using namespace offtrack::geom;
using offtrack::test::integrate;
using cplx = std::complex<double>;

TEST_CASE("geom.path.fresnel_matches_quadrature_and_tabulated_values") {
  // Tabulated (Abramowitz & Stegun Table 7.7): C(1) = 0.7798934004, S(1) = 0.4382591474.
  CHECK(fresnel(1.0).real() == Approx(0.7798934003768228).epsilon(1e-15));
  CHECK(fresnel(1.0).imag() == Approx(0.4382591473903548).epsilon(1e-15));
  for (double x : {0.1, 0.7, 1.49, 1.5, 1.51, 2.0, 3.3, 5.0, 8.0, 20.0, 60.0}) {
    const cplx q = integrate([](double t) { return std::polar(1.0, 0.5 * pi * t * t); }, 0, x,
                             static_cast<int>(std::ceil(x * x * 8)) + 4);
    INFO("x = " << x);
    INFO("err = " << std::abs(fresnel(x) - q));
    INFO("err = " << std::abs(fresnel(x) - q));
    // The bound grows with x^2: both this oracle and the continued fraction round the phase
    // pi x^2 / 2, whose ulp grows like x^2.
    CHECK(std::abs(fresnel(x) - q) < 4e-15 * (1 + x * x / 100));
    CHECK(std::abs(fresnel(-x) + fresnel(x)) == 0.0);  // odd
  }
  CHECK(std::abs(fresnel(1e6) - cplx(0.5, 0.5)) < 1e-6);  // the asymptote
}

TEST_CASE("geom.path.fresnel_clothoid_integral_in_both_branches") {
  // (b, c, u) covering the Fresnel branch, the Taylor branch and the switch between them.
  const double cases[][3] = {{0.0, 0.04, 30.0},    {0.1, -0.01, 25.0},  {-0.2, 0.003, 40.0},
                             {0.05, 1e-6, 30.0},   {0.05, 1.2e-6, 29},  {1.0, 1e-4, 10.0},
                             {0.0, 2.0, 3.0},      {0.3, -0.05, 15},    {2.0, 0.0, 7.0},
                             {0.02, 0.00111, 1.0}, {0.02, 0.00112, 1.0}};
  for (const auto& [b, c, u] : cases) {
    const double bb = b, cc = c;
    const double phase = std::abs(b) * u + 0.5 * std::abs(c) * u * u;
    const cplx q = integrate([=](double t) { return std::polar(1.0, bb * t + 0.5 * cc * t * t); },
                             0, u, static_cast<int>(phase * 8) + 8);
    INFO("b = " << b << " c = " << c << " u = " << u);
    INFO("err = " << std::abs(clothoid_integral(b, c, u) - q));
    INFO("err = " << std::abs(clothoid_integral(b, c, u) - q));
    CHECK(std::abs(clothoid_integral(b, c, u) - q) < 1e-14 * (1 + u));
  }
}

TEST_CASE("geom.path.arc_ends_where_geometry_says") {
  // A left quarter circle of radius 10 from the origin heading east ends at (10, 10) heading north.
  const Path left({{0, 0}, 0.0}, {make_arc(10, pi / 2, true)});
  const PathPoint e = left.at(left.length());
  CHECK(e.position.x() == Approx(10).margin(1e-13));
  CHECK(e.position.y() == Approx(10).margin(1e-13));
  CHECK(e.heading == Approx(pi / 2).margin(1e-15));
  CHECK(e.curvature == Approx(0.1));
  // Right turn: ends at (10, -10), heading south.
  const Path right({{0, 0}, 0.0}, {make_arc(10, pi / 2, false)});
  CHECK(right.at(right.length()).position.y() == Approx(-10).margin(1e-13));
  // Every point of the arc is at the radius from the centre (0, 10).
  for (double s = 0; s <= left.length(); s += 0.37)
    CHECK((left.at(s).position - Vec2(0, 10)).norm() == Approx(10).epsilon(1e-15));
}

TEST_CASE("geom.path.straight_is_the_zero_curvature_arc") {
  const Path p({{1, 2}, 0.5}, {make_straight(7.5)});
  const PathPoint e = p.at(7.5);
  CHECK(e.position.x() == Approx(1 + 7.5 * std::cos(0.5)).epsilon(1e-15));
  CHECK(e.position.y() == Approx(2 + 7.5 * std::sin(0.5)).epsilon(1e-15));
  CHECK(e.curvature == 0.0);
}

TEST_CASE("geom.path.spiral_against_quadrature_forward_and_reverse") {
  for (int dir : {+1, -1}) {
    const Segment sp = make_spiral(40.0, INFINITY, 25.0, true, dir < 0);
    const Pose start{{3, -4}, 0.3};
    const Path p(start, {sp});
    const double c = (1.0 / 25.0) / 40.0;
    for (double u : {0.0, 1.0, 13.3, 27.0, 40.0}) {
      const PathPoint pt = p.at(u);
      const cplx q = integrate(
          [&](double t) { return std::polar(1.0, start.heading + dir * 0.5 * c * t * t); }, 0, u,
          64);
      INFO("dir = " << dir << " u = " << u);
      CHECK(std::abs(pt.position.x() - (3 + dir * q.real())) < 1e-13);
      CHECK(std::abs(pt.position.y() - (-4 + dir * q.imag())) < 1e-13);
      CHECK(pt.heading == Approx(start.heading + dir * 0.5 * c * u * u).margin(1e-15));
      CHECK(pt.curvature == Approx(c * u).margin(1e-17));
    }
  }
}

TEST_CASE("geom.path.segments_join_tangentially_and_continuously") {
  const Path p({{0, 0}, 0.0},
               {make_straight(5), make_spiral(10, INFINITY, 20, false), make_arc(20, 1.0, false),
                make_spiral(10, 20, INFINITY, false), make_straight(3, true)});
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double s = p.segment_start(i);
    const PathPoint a = p.at(s, i - 1), b = p.at(s, i);
    CHECK((a.position - b.position).norm() < 1e-13);
    CHECK(a.heading == Approx(b.heading).margin(1e-15));
    // Analytic continuation just past the boundary agrees to second order.
    const PathPoint a2 = p.at(s + 1e-4, i - 1), b2 = p.at(s + 1e-4, i);
    if (p.segment(i).direction == p.segment(i - 1).direction)
      CHECK((a2.position - b2.position).norm() < 1e-8);
  }
  CHECK(p.segment_index(0.0) == 0);
  CHECK(p.segment_index(5.0) == 1);
  CHECK(p.segment_index(p.length()) == p.size() - 1);
}

TEST_CASE("geom.path.reverse_arc_keeps_its_centre_on_the_named_side") {
  // Facing east at the origin, backing round a centre on the vehicle's LEFT (0, 8): the lead point
  // moves west-ish, stays on the circle, and the facing heading decreases.
  const Path p({{0, 0}, 0.0}, {make_arc(8, 0.5, true, true)});
  const PathPoint e = p.at(p.length());
  CHECK((e.position - Vec2(0, 8)).norm() == Approx(8).epsilon(1e-15));
  CHECK(e.position.x() < 0);
  CHECK(e.heading == Approx(-0.5).margin(1e-15));
  CHECK(e.direction == -1);
  // The centre is still on the vehicle's left at the end: centre - p is along the left normal.
  CHECK((Vec2(0, 8) - e.position).normalized().dot(left_normal(e.heading)) ==
        Approx(1.0).epsilon(1e-14));
}

TEST_CASE("geom.path.rejects_bad_segments") {
  CHECK_THROWS_WITH(make_straight(0), Catch::Contains("positive"));
  CHECK_THROWS_WITH(make_arc(-1, 1, true), Catch::Contains("radius"));
  CHECK_THROWS_WITH(make_arc(1, NAN, true), Catch::Contains("angle"));
  CHECK_THROWS_WITH(make_spiral(5, INFINITY, INFINITY, true), Catch::Contains("finite"));
  CHECK_THROWS_WITH(Path({{0, 0}, 0}, {}), Catch::Contains("at least one"));
}

TEST_CASE("geom.path.default_path_has_its_start_pose") {
  // A path with no segments (a path file that follows a plan, before io::resolve) keeps the
  // size() + 1 boundary poses: its start. Found by fuzzing
  // (fuzz/regressions/path/follow-unresolved).
  const Path p;
  CHECK(p.size() == 0);
  CHECK(p.length() == 0);
  CHECK(p.segment_start(0) == 0);
  const Pose& start = p.segment_start_pose(0);
  CHECK(start.position.x() == 0);
  CHECK(start.position.y() == 0);
  CHECK(start.heading == 0);
}

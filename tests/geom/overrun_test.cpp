// Overrun, least clearance, forbidden side and chaining (geom/swept/overrun.hpp) against closed
// forms: rectangles cut by straight kerbs, rectangular islands (depth = the greatest distance to
// the island's boundary, by hand), the wedge beyond a kerb's convex corner (depth = distance to
// the corner), and chains with and without gaps. Depth to depth_tolerance (1 mm).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "offtrack/geom/swept/overrun.hpp"

using namespace offtrack;
using geom::Vec2;

namespace {

std::vector<geom::PolygonWithHoles> rect(double x0, double y0, double x1, double y1) {
  return {{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}};
}

geom::ObstacleLine open_line(std::vector<Vec2> pts, int side) {
  geom::ObstacleLine o;
  o.points = std::move(pts);
  o.side = side;
  return o;
}

geom::ObstacleLine island(double x0, double y0, double x1, double y1) {
  geom::ObstacleLine o;
  o.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  o.closed = true;
  return o;
}

}  // namespace

TEST_CASE("geom.overrun.kerb_cuts_a_rectangle", "[geom]") {
  // Region [0, 10] x [-2, 2]; a kerb along y = 0 forbidding its right (y < 0): the part is
  // [0, 10] x [-2, 0]: depth 2, area 20, 10 m of kerb; tyres inside it: wheels.
  const auto region = rect(0, -2, 10, 2);
  const auto kerb = open_line({{-5, 0}, {15, 0}}, -1);
  auto r = geom::find_overruns(region, rect(2, -1, 4, 1), {kerb});
  REQUIRE(r.size() == 1);
  CHECK(r[0].depth == Approx(2.0).margin(1e-3));
  CHECK(r[0].deepest.y() == Approx(-2.0).margin(1e-3));
  CHECK(r[0].area == Approx(20.0).margin(1e-6));
  CHECK(r[0].length == Approx(10.0).margin(1e-5));
  CHECK(r[0].wheels);
  // Tyres on the allowed side only: the body alone.
  r = geom::find_overruns(region, rect(2, 0.5, 4, 1.5), {kerb});
  REQUIRE(r.size() == 1);
  CHECK_FALSE(r[0].wheels);
  // Mountable: only the tyres conflict; with the tyres clear the body's part is an allowed
  // overhang.
  geom::ObstacleLine mountable = kerb;
  mountable.mountable = true;
  r = geom::find_overruns(region, rect(2, 0.5, 4, 1.5), {mountable});
  REQUIRE(r.size() == 1);
  CHECK(r[0].allowed);
  CHECK(r[0].depth == Approx(2.0).margin(1e-3));
  r = geom::find_overruns(region, rect(2, -1, 4, 1), {mountable});
  REQUIRE(r.size() == 1);
  CHECK_FALSE(r[0].allowed);
  CHECK(r[0].depth == Approx(1.0).margin(1e-3));  // the tyres' own depth
  CHECK(r[0].area == Approx(2.0).margin(1e-6));
}

TEST_CASE("geom.overrun.islands_whole_and_in_part", "[geom]") {
  const auto region = rect(0, 0, 10, 10);
  // Covered whole: a 1.2 x 6 island; the greatest distance to its boundary is half its width.
  auto r = geom::find_overruns(region, {}, {island(2, 2, 3.2, 8)});
  REQUIRE(r.size() == 1);
  CHECK(r[0].depth == Approx(0.6).margin(1e-3));
  CHECK(r[0].area == Approx(7.2).margin(1e-6));
  CHECK(r[0].length == Approx(14.4).margin(1e-5));
  // In part: island [8, 12] x [4, 6] cut at x = 10: part [8, 10] x [4, 6], deepest on the cut
  // where the distance to the island's boundary is min(2, 2, 1, 1) = 1; 6 m of its outline.
  r = geom::find_overruns(region, {}, {island(8, 4, 12, 6)});
  REQUIRE(r.size() == 1);
  CHECK(r[0].depth == Approx(1.0).margin(1e-3));
  CHECK(r[0].area == Approx(4.0).margin(1e-6));
  CHECK(r[0].length == Approx(6.0).margin(1e-5));
}

TEST_CASE("geom.overrun.wedge_beyond_a_convex_corner", "[geom]") {
  // A kerb east along y = 0 to the corner, then north: its right side is the convex side; the
  // square [1, 3] x [-3, -1] lies beyond the corner, in the wedge: depth = |(3, -3)| to the corner.
  const auto kerb = open_line({{-10, 0}, {0, 0}, {0, 10}}, -1);
  const auto r = geom::find_overruns(rect(1, -3, 3, -1), {}, {kerb});
  REQUIRE(r.size() == 1);
  CHECK(r[0].depth == Approx(3 * std::sqrt(2.0)).margin(1e-3));
  CHECK(r[0].area == Approx(4.0).margin(1e-6));
  // The other side (left, inside the corner) holds none of it.
  CHECK(geom::find_overruns(rect(1, -3, 3, -1), {}, {open_line(kerb.points, 1)}).empty());
}

TEST_CASE("geom.overrun.least_clearance", "[geom]") {
  const auto swept = rect(0, 0, 10, 10);
  const auto c = geom::least_clearance(swept, {},
                                       {open_line({{-5, -3}, {15, -3}}, -1), island(12, 4, 13, 5),
                                        open_line({{-5, 25}, {15, 25}}, 1), island(9, 9, 11, 11)});
  REQUIRE(c.size() == 3);  // the line 15 m away is beyond 10 m
  CHECK(c[0].min_clearance == Approx(3.0).margin(1e-3));
  CHECK(c[1].min_clearance == Approx(2.0).margin(1e-3));
  // The swept path enters the island [9, 11]^2 by its corner [9, 10]^2: minus the depth there,
  // the distance from (10, 10) to the island's boundary, 1.
  CHECK(c[2].min_clearance == Approx(-1.0).margin(1e-3));
}

TEST_CASE("geom.overrun.forbidden_side_from_the_lead_path", "[geom]") {
  const std::vector<Vec2> kerb = {{0, 0}, {10, 0}};
  CHECK(geom::forbidden_side(kerb, {{0, 3}, {10, 3}}) == -1);  // lead on the left
  CHECK(geom::forbidden_side(kerb, {{0, -3}, {10, -2}}) == 1);
  CHECK_THROWS_AS(geom::forbidden_side(kerb, {{5, 3}, {5, -3}}), std::invalid_argument);
  // Nearest at a vertex of an L: the outer side of the corner.
  const std::vector<Vec2> l = {{-10, 0}, {0, 0}, {0, 10}};
  CHECK(geom::forbidden_side(l, {{2, -2}, {3, -3}}) == 1);   // lead outside: inside forbidden
  CHECK(geom::forbidden_side(l, {{-2, 2}, {-3, 3}}) == -1);  // lead inside: outside forbidden
}

TEST_CASE("geom.overrun.chains_and_gaps", "[geom]") {
  // Three pieces of one kerb drawn in any direction, ends within 0.5 mm: one chain.
  std::vector<std::vector<Vec2>> pieces = {
      {{0, 0}, {5, 0}}, {{10, 0.0004}, {5.0003, 0}}, {{10, 0}, {10, 5}}};
  std::vector<geom::ChainGap> gaps;
  auto c = geom::chain_lines(pieces, {false, false, false}, 0.001, 0.05, &gaps);
  REQUIRE(c.size() == 1);
  CHECK(c[0].points.size() == 4);
  CHECK(c[0].members == std::vector<std::size_t>{0, 1, 2});
  CHECK(gaps.empty());
  // A 10 mm gap: two chains and the gap reported.
  pieces[1] = {{5.01, 0}, {10, 0}};
  c = geom::chain_lines(pieces, {false, false, false}, 0.001, 0.05, &gaps);
  CHECK(c.size() == 2);
  REQUIRE(gaps.size() == 1);
  CHECK(gaps[0].distance == Approx(0.01).margin(1e-9));
  // Four lines closing a ring: closed.
  c = geom::chain_lines({{{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}, {{1, 1}, {0, 1}}, {{0, 1}, {0, 0}}},
                        {false, false, false, false});
  REQUIRE(c.size() == 1);
  CHECK(c[0].closed);
  CHECK_FALSE(geom::simple_ring({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
  CHECK(geom::simple_ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
}

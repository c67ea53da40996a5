// Clearance offset and conflicts (geom/swept/clearance.hpp) against closed forms.
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/swept/clearance.hpp"

using namespace offtrack;
using geom::Vec2;

namespace {

std::vector<geom::PolygonWithHoles> square(double a) {
  return {{{{0, 0}, {a, 0}, {a, a}, {0, a}}, {}}};
}

double area(const std::vector<geom::PolygonWithHoles>& ps) {
  double s = 0;
  for (const auto& p : ps) {
    const auto& r = p.outer;
    for (std::size_t i = 0; i < r.size(); ++i) s += geom::cross(r[i], r[(i + 1) % r.size()]) / 2;
  }
  return s;
}

}  // namespace

TEST_CASE("geom.clearance.offset_square_area", "[geom]") {
  // Minkowski sum of an a x a square and a disc of radius C: a^2 + 4 a C + pi C^2; Clipper's round
  // joins lie inside the circle by at most the arc tolerance t: area short by < 2 pi C t.
  const double a = 10, C = 0.5, t = 0.001;
  const auto off = geom::offset_envelope(square(a), C, t);
  REQUIRE(off.size() == 1);
  const double exact = a * a + 4 * a * C + geom::pi * C * C;
  CHECK(area(off) <= exact + 1e-6);
  CHECK(area(off) >= exact - 2 * geom::pi * C * t);
  // Every offset vertex lies within [C - t, C] of the square.
  for (const Vec2& p : off[0].outer) {
    const double dx = std::max({0.0, -p.x(), p.x() - a}), dy = std::max({0.0, -p.y(), p.y() - a});
    const double d = std::hypot(dx, dy);
    CHECK(d <= C + 2e-6);
    CHECK(d >= C - t - 2e-6);
  }
}

TEST_CASE("geom.clearance.line_through_a_square", "[geom]") {
  // A kerb line y = 3 across a 10 m square: one conflict from x = 0 to 10, greatest distance to
  // the boundary 3 (to the bottom edge) at any x in [3, 7]; a line outside: none.
  geom::Obstacle kerb{{{-5, 3}, {15, 3}}, {}, false};
  geom::Obstacle away{{{-5, 20}, {15, 20}}, {}, false};
  const auto c = geom::find_conflicts(square(10), {kerb, away});
  REQUIRE(c.size() == 1);
  CHECK(c[0].obstacle == 0);
  CHECK(c[0].run.front().x() == Approx(0).margin(1e-12));
  CHECK(c[0].run.back().x() == Approx(10).margin(1e-12));
  CHECK(c[0].max_intrusion == Approx(3).margin(1e-9));
  CHECK(c[0].where.x() >= 3 - 1e-9);
  CHECK(c[0].where.x() <= 7 + 1e-9);
}

TEST_CASE("geom.clearance.arc_obstacle_and_closed_polygon", "[geom]") {
  // A circle (closed, two half-circle bulges) of radius 2 centred on the square's corner (10, 10):
  // the quarter inside is one run, lying on the circle (chords within 1 mm of it).
  geom::Obstacle circle{{{12, 10}, {8, 10}}, {1.0, 1.0}, true};
  const auto c = geom::find_conflicts(square(10), {circle});
  REQUIRE(c.size() == 1);
  for (const Vec2& p : c[0].run) CHECK((p - Vec2(10, 10)).norm() == Approx(2).margin(1e-3));
  // On the quarter circle inside, distance to the boundary is min(10 - x, 10 - y), largest at
  // 45 degrees: 2 / sqrt(2) (flattened chords lie inside the arc by <= 1 mm).
  CHECK(c[0].max_intrusion == Approx(std::sqrt(2.0)).margin(1.1e-3));
}

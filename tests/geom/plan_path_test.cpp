// Paths from drawn polylines (geom/path/plan_path.hpp): exact following of lines and bulge arcs,
// chaining in any order and direction, fillets tangent to both legs, steering transitions.
#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/path/plan_path.hpp"

using namespace offtrack;
using geom::Vec2;

namespace {

const double b90 = std::tan(geom::pi / 8);  // bulge of a quarter circle

/// The drawn right turn: (0,0) -> (50,0), quarter circle of 15 m to (65,-15), down to (65,-50).
std::vector<geom::PolylinePart> turn_parts() {
  return {{{{0, 0}, {50, 0}}, {0, 0}, false},
          {{{65, -50}, {65, -15}}, {0, 0}, false},   // drawn backwards
          {{{65, -15}, {50, 0}}, {b90, 0}, false}};  // counter-clockwise, backwards
}

}  // namespace

TEST_CASE("geom.plan_path.follows_lines_and_arcs_exactly", "[geom]") {
  const auto pieces = geom::chain(turn_parts());
  REQUIRE(pieces.size() == 3);
  const geom::FollowResult r = geom::follow(pieces, {});
  CHECK(r.notes.empty());
  CHECK(r.path.length() == Approx(50 + 15 * geom::pi / 2 + 35).epsilon(1e-14));
  // Every drawn vertex is on the path, to rounding.
  CHECK((r.path.at(50).position - Vec2(50, 0)).norm() < 1e-12);
  CHECK((r.path.at(50 + 15 * geom::pi / 2).position - Vec2(65, -15)).norm() < 1e-12);
  CHECK((r.path.at(r.path.length()).position - Vec2(65, -50)).norm() < 1e-12);
  // Mid-arc: on the circle of centre (50, -15).
  CHECK((r.path.at(50 + 7.5 * geom::pi / 2).position - Vec2(50, -15)).norm() ==
        Approx(15).epsilon(1e-14));
  CHECK(r.path.segment(1).kappa_from == Approx(-1.0 / 15));
}

TEST_CASE("geom.plan_path.chain_gap_names_the_vertices", "[geom]") {
  auto parts = turn_parts();
  parts[1].points[1] = Vec2(65, -15.01);  // 1 cm gap
  try {
    (void)geom::chain(parts);
    FAIL("no ChainError");
  } catch (const geom::ChainError& e) {
    CHECK(e.gap == Approx(0.01).margin(1e-9));
    CHECK(((e.a_part == 1 && e.b_part == 2) || (e.a_part == 2 && e.b_part == 1)));
  }
}

TEST_CASE("geom.plan_path.kink_error_and_fillet", "[geom]") {
  const std::vector<geom::PolylinePart> parts = {{{{0, 0}, {30, 0}, {30, -30}}, {0, 0, 0}, false}};
  const auto pieces = geom::chain(parts);
  geom::FollowOptions o;
  o.min_radius = 12;
  CHECK_THROWS_AS(geom::follow(pieces, o), geom::CornerError);
  o.corners = geom::CornerPolicy::fillet;
  const geom::FollowResult r = geom::follow(pieces, o);
  REQUIRE(r.notes.size() == 1);
  // Line-line fillet: tangent points 12 m before and after the corner, centre (18, -12).
  REQUIRE(r.path.size() == 3);
  CHECK(r.path.segment_start(1) == Approx(18).epsilon(1e-12));
  const Vec2 mid = r.path.at(18 + 6 * geom::pi / 2).position;
  CHECK((mid - Vec2(18, -12)).norm() == Approx(12).epsilon(1e-12));
  CHECK((r.path.at(r.path.length()).position - Vec2(30, -30)).norm() < 1e-12);
  // Tangent continuity is built in; the end heading is due south.
  CHECK(r.path.at(r.path.length()).heading == Approx(-geom::pi / 2).margin(1e-12));
}

TEST_CASE("geom.plan_path.fillet_line_and_arc", "[geom]") {
  // A straight meeting an arc (radius 40, turning right) at a 20 degree kink: the fillet of
  // radius 6 is tangent to both, so its centre is 6 m from the line and 40 - 6 m from the arc's.
  const double a = geom::rad(20);
  const Vec2 v(20, 0);
  // Arc of radius 40 leaving v heading -20 deg, turning right, 30 degrees.
  const Vec2 end =
      v + 40 * (geom::unit(-a + geom::pi / 2 - geom::rad(30)) - geom::unit(-a + geom::pi / 2));
  const std::vector<geom::PolylinePart> parts = {
      {{{0, 0}, v, end}, {0, std::tan(-geom::rad(30) / 4), 0}, false}};
  geom::FollowOptions o;
  o.min_radius = 6;
  o.corners = geom::CornerPolicy::fillet;
  const geom::FollowResult r = geom::follow(geom::chain(parts), o);
  REQUIRE(r.path.size() == 3);
  const geom::PathPoint f0 = r.path.at(r.path.segment_start(1)),
                        f1 = r.path.at(r.path.segment_start(2));
  const Vec2 centre = f0.position + 6 * geom::left_normal(f0.heading) * -1.0;
  CHECK(std::abs(f0.position.y()) < 1e-12);  // starts on the line
  const Vec2 arc_centre = v + 40 * geom::unit(-a - geom::pi / 2);
  CHECK((f1.position - arc_centre).norm() == Approx(40).epsilon(1e-12));  // ends on the arc
  CHECK((centre - arc_centre).norm() == Approx(34).epsilon(1e-12));       // tangent inside
  CHECK((r.path.at(r.path.length()).position - end).norm() < 1e-9);
}

TEST_CASE("geom.plan_path.transition_shift", "[geom]") {
  // A clothoid of length T centred on a line-arc step keeps the heading and shifts the path
  // beyond sideways by dk T^2 / 24 (second order): check against the exact Path.
  const double R = 50, T = 6;
  geom::Transition t{10.0, 1.0, 5.0, false};
  std::vector<geom::Segment> segs = {geom::make_straight(20), geom::make_arc(R, 0.5, true)};
  std::vector<std::string> notes;
  const double dd = std::asin(5.0 / R);
  t.steer_rate = 10.0 * dd / T;  // so the clothoid is T long
  const auto with = geom::with_transitions(segs, t, notes);
  REQUIRE(with.size() == 3);
  CHECK(with[1].length == Approx(T).epsilon(1e-12));
  const geom::Path p0({}, segs), p1({}, with);
  CHECK(p1.length() == Approx(p0.length()).epsilon(1e-14));
  const auto e0 = p0.at(p0.length()), e1 = p1.at(p1.length());
  CHECK(e1.heading == Approx(e0.heading).epsilon(1e-14));
  // The rest of the path is translated by T^2 / (24 R) (leading order; relative error O(T / R)).
  const double shift = (e1.position - e0.position).norm();
  CHECK(shift == Approx(T * T / (24 * R)).epsilon(0.03));
}

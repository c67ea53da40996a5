#include <catch2/catch.hpp>

#include <cmath>

#include "offtrack/geom/swept/convex_overlap.hpp"

using namespace offtrack::geom;

namespace {

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

std::vector<Vec2> rotated_square(double half, double angle) {
  std::vector<Vec2> r;
  for (int k = 0; k < 4; ++k) {
    const double t = angle + pi / 4 + k * pi / 2;
    r.emplace_back(half * std::sqrt(2.0) * std::cos(t), half * std::sqrt(2.0) * std::sin(t));
  }
  return r;
}

}  // namespace

TEST_CASE("geom.convex_overlap.axis_aligned_rectangles_closed_form") {
  // Overlap of [0,4]x[0,2] and [1,6]x[1,5]: [1,4]x[1,2] = 3 m^2, whatever the orientations.
  auto a = rect(0, 0, 4, 2), b = rect(1, 1, 6, 5);
  CHECK(convex_overlap_area(a, b) == Approx(3.0).margin(1e-14));
  std::vector<Vec2> b_cw(b.rbegin(), b.rend());
  CHECK(convex_overlap_area(b_cw, a) == Approx(3.0).margin(1e-14));
  CHECK(convex_overlap_area(a, rect(5, 5, 6, 6)) == 0.0);
  CHECK(convex_overlap_area(a, rect(4, 0, 5, 2)) == Approx(0.0).margin(1e-15));  // touching
  CHECK(convex_overlap_area(a, a) == Approx(8.0).margin(1e-14));
}

TEST_CASE("geom.convex_overlap.square_and_its_rotation_octagon") {
  // A unit square and itself turned 45 degrees about its centre overlap in a regular octagon:
  // area = 2 (sqrt 2 - 1) * side^2 ... for side 2 (half 1): 8 (sqrt 2 - 1).
  const double area = convex_overlap_area(rotated_square(1, 0), rotated_square(1, pi / 4));
  CHECK(area == Approx(8 * (std::sqrt(2.0) - 1)).epsilon(1e-14));
  CHECK(signed_area(rotated_square(1, 0.3)) == Approx(4.0).epsilon(1e-14));
}

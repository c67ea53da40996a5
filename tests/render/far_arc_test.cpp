// Arcs and circles of far radius (render/far_arc.hpp): the polylines against the closed form of
// the circle (vertices on it, chord sagitta, coverage of the part in view, point counts), and
// scenes with such shapes rendered to every format. The first scene is the fuzzing input
// fuzz/regressions/render/arc-timeout, which ran for ever inside cairo_arc before.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "offtrack/render/far_arc.hpp"
#include "offtrack/render/render.hpp"
#include "tools.hpp"

using namespace offtrack::render;
using namespace offtrack::render::test;

namespace {

constexpr double pi = std::numbers::pi;

/// Distance from `p` to the segment ab.
double to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double to_pieces(const Vec2& p, const std::vector<Ring>& pieces) {
  double best = INFINITY;
  for (const Ring& r : pieces)
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
      best = std::min(best, to_segment(p, r[i], r[i + 1]));
  return best;
}

/// Crossing-number point-in-polygon test.
bool inside(const Vec2& p, const Ring& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

const ViewDisc a4_view{Vec2(148.5, 105), 0.5 * std::hypot(297.0, 210.0) + 2};

}  // namespace

TEST_CASE("render.far_arc.vertices_on_circle_and_chords_within_sagitta") {
  const double s = far_arc_sagitta_mm;
  for (double r : {2e5, 1e6, 1e8}) {
    for (double offset : {0.0, 60.0, -150.0}) {  // where the circle crosses the view, mm
      INFO("r " << r << " offset " << offset);
      const Vec2 c = a4_view.centre - Vec2(0.3 * (r + offset), 0.9539392014169456 * (r + offset));
      const auto pieces = far_arc_pieces(c, r, 0, 2 * pi, a4_view, s);
      REQUIRE(!pieces.empty());
      for (const Ring& piece : pieces) {
        REQUIRE(piece.size() >= 2);
        for (std::size_t i = 0; i < piece.size(); ++i) {
          CHECK(std::abs((piece[i] - c).norm() - r) <= 1e-12 * r);
          if (i == 0) continue;
          // Sagitta of the chord, r (1 - cos(half angle)), from the angle between the radii.
          const Vec2 u = piece[i - 1] - c, v = piece[i] - c;
          const double half = 0.5 * std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
          CHECK(2 * r * std::pow(std::sin(half / 2), 2) <= s * (1 + 1e-9));
        }
      }
      // Every point of the circle in the view is within the sagitta of a piece: closed-form
      // points over the view's angular extent, 2001 of them.
      const Vec2 to_view = a4_view.centre - c;
      const double phi = std::atan2(to_view.y(), to_view.x());
      const double beta = std::asin(a4_view.reach / to_view.norm());
      int in_view = 0;
      for (int k = 0; k <= 2000; ++k) {
        const double t = phi - beta + 2 * beta * k / 2000;
        const Vec2 p = c + r * Vec2(std::cos(t), std::sin(t));
        if ((p - a4_view.centre).norm() > a4_view.reach) continue;
        ++in_view;
        CHECK(to_pieces(p, pieces) <= s + 1e-9 * r);
      }
      CHECK(in_view > 100);
    }
  }
}

TEST_CASE("render.far_arc.point_count_is_bounded_by_the_view") {
  // With r > far_radius_factor x the half-diagonal, at most sqrt(reach / (2000 s)) + 2 points.
  const double bound = std::sqrt(a4_view.reach / (2000 * far_arc_sagitta_mm)) + 2;
  for (double r : {2e5, 1e7, 1e12, 1e129, 1e300}) {
    INFO(r);
    const Vec2 c = a4_view.centre - Vec2(0, r);
    const auto pieces = far_arc_pieces(c, r, 0, 2 * pi, a4_view, far_arc_sagitta_mm);
    REQUIRE(pieces.size() == 1);
    CHECK(static_cast<double>(pieces[0].size()) <= bound);
  }
  // Whatever the radius and sagitta, never more than max_far_arc_points.
  const auto dense = far_arc_pieces(Vec2(148.5, 0), 105, 0, 2 * pi, a4_view, 1e-300);
  for (const Ring& p : dense) CHECK(p.size() <= static_cast<std::size_t>(max_far_arc_points));
}

TEST_CASE("render.far_arc.misses_and_partial_spans") {
  const double s = far_arc_sagitta_mm;
  // The fuzzing input's arc: centre near the page's corner, radius 1e129 mm: not in view.
  CHECK(
      far_arc_pieces(Vec2(0.1, 2.5e-88), 1.3863348470604074e129, -1e-12, 0.75, a4_view, s).empty());
  // A circle holding the whole view, and one beyond it.
  CHECK(far_arc_pieces(a4_view.centre, 1e6, 0, 2 * pi, a4_view, s).empty());
  CHECK(far_arc_pieces(a4_view.centre + Vec2(2e6, 0), 1e6, 0, 2 * pi, a4_view, s).empty());
  // The circle through the view centre from below: the view is at angle pi/2. An arc from 0 to
  // pi/4 misses it; one from pi to 0 (clockwise) passes it, running from the larger angle down;
  // a start of 2 pi x 1e6 more is the same arc.
  const double r = 1e6;
  const Vec2 c = a4_view.centre - Vec2(0, r);
  CHECK(far_arc_pieces(c, r, 0, pi / 4, a4_view, s).empty());
  const auto cw = far_arc_pieces(c, r, pi, 0, a4_view, s);
  REQUIRE(cw.size() == 1);
  CHECK(cw[0].front().x() < cw[0].back().x());  // from angle > pi/2 (left) to < pi/2 (right)
  const auto shifted = far_arc_pieces(c, r, pi + 2e6 * pi, 2e6 * pi, a4_view, s);
  REQUIRE(shifted.size() == 1);
  CHECK((shifted[0].front() - cw[0].front()).norm() < 1e-3);
  // An arc ending inside the view ends exactly at its end point.
  const auto ends = far_arc_pieces(c, r, pi, pi / 2, a4_view, s);
  REQUIRE(ends.size() == 1);
  CHECK((ends[0].back() - (c + r * Vec2(std::cos(pi / 2), std::sin(pi / 2)))).norm() < 1e-9);
  // A full turn starting at the view: two pieces (the start's and the end's), in order.
  const auto seam = far_arc_pieces(c, r, pi / 2, pi / 2 + 2 * pi, a4_view, s);
  REQUIRE(seam.size() == 2);
  CHECK(seam[0].front().x() == Approx(seam[1].back().x()).margin(1e-6));
}

TEST_CASE("render.far_arc.disc_interior_is_the_circle_inside_the_view") {
  const double s = far_arc_sagitta_mm;
  CHECK(far_disc(a4_view.centre, 1e6, a4_view, s).cover == FarDisc::Cover::all);
  CHECK(far_disc(a4_view.centre + Vec2(0, 3e6), 1e6, a4_view, s).cover == FarDisc::Cover::none);
  for (double r : {2e5, 1e9}) {
    INFO(r);
    // Circle centre below and left; its edge crosses the view 30 mm from the view centre.
    const Vec2 dir = Vec2(0.6, 0.8);
    const Vec2 c = a4_view.centre - (r + 30) * dir;
    const FarDisc d = far_disc(c, r, a4_view, s);
    REQUIRE(d.cover == FarDisc::Cover::part);
    // A grid over the view: inside the circle (by more than the sagitta) <=> inside the ring.
    int in = 0, out = 0;
    for (double x = -190; x <= 190; x += 7.3)
      for (double y = -190; y <= 190; y += 7.3) {
        const Vec2 p = a4_view.centre + Vec2(x, y);
        if ((p - a4_view.centre).norm() > a4_view.reach) continue;
        const double depth = r - (p - c).norm();  // > 0 inside the circle
        if (std::abs(depth) <= 2 * s + 1e-12 * r) continue;
        INFO(x << " " << y << " depth " << depth);
        CHECK(inside(p, d.interior) == (depth > 0));
        ++(depth > 0 ? in : out);
      }
    CHECK(in > 50);
    CHECK(out > 50);
  }
}

TEST_CASE("render.far_arc.circle_polygon_sides") {
  // ceil(pi / acos(1 - s / r)) in the ordinary range; 16 at least, 65536 at most.
  CHECK(circle_polygon_sides(100, 0.01) == static_cast<int>(std::ceil(pi / std::acos(1 - 1e-4))));
  CHECK(circle_polygon_sides(0.5, 0.01) == 16);
  CHECK(circle_polygon_sides(1e-300, 0.01) == 16);
  CHECK(circle_polygon_sides(1e12, 0.01) == 65536);
  CHECK(circle_polygon_sides(1e300, 0.01) == 65536);
}

TEST_CASE("render.far_arc.scenes_render_in_every_format") {
  const PageSetup page{parse_paper("A4"), Orientation::landscape, {}};
  Style style = default_style();
  style.roles["curve"] = RoleStyle{};
  style.roles["curve"].line_width_mm = 1;
  style.roles["envelope_fill"].fill = Rgba{0, 0, 255, 255};
  // The fuzzing input (fuzz/regressions/render/arc-timeout): in no format did it finish.
  Scene fuzzed;
  fuzzed.layer("paper", Space::paper)
      .add(Arc{Vec2(0.1, 2.513455854232436e-88), 1.3863348470604074e129, 1e-12, -0.75}, "curve");
  // A far arc through the page centre, and a far filled circle holding the bottom-left corner.
  Scene visible;
  visible.layer("paper", Space::paper)
      .add(Arc{Vec2(148.5, 105 - 1e7), 1e7, pi / 4, 3 * pi / 4}, "curve")
      .add(Circle{-(1e9 - 20) / std::sqrt(2.0) * Vec2(1, 1), 1e9},  // (0, 0) 20 mm inside
           "envelope_fill");
  const Placement pl = place_centred(world_bounds(visible), Scale::metric(1), page.drawable());
  RenderOptions opt;
  opt.dpi = 100;
  for (const Scene* scene : {&fuzzed, &visible})
    for (Format f : {Format::svg, Format::pdf, Format::png, Format::dxf}) {
      const std::string bytes = render_to_memory(*scene, style, page, pl, f, opt);
      CHECK(bytes.size() > 100);
    }
  // The PNG: the arc's line is at y = 105 mm around the page centre (1 mm wide), white 3 mm off
  // it; the circle fills the bottom-left corner (the page corner is 20 mm inside it).
  TempDir dir("far-arc");
  render_file(visible, style, page, pl, Format::png, dir.file("far.png"), opt);
  const std::string script = std::string(OFFTRACK_SOURCE_DIR) + "/tests/render/png_pixel.py";
  const auto pixel = [&](double x_mm, double y_down_mm) {
    const int x = static_cast<int>(x_mm / 25.4 * 100), y = static_cast<int>(y_down_mm / 25.4 * 100);
    return run("python3 '" + script + "' '" + dir.file("far.png") + "' " + std::to_string(x) + " " +
               std::to_string(y))
        .out;
  };
  CHECK(pixel(148.5, 105) == "0 0 0 255\n");
  CHECK(pixel(100, 105) == "0 0 0 255\n");
  CHECK(pixel(148.5, 108) == "255 255 255 255\n");
  CHECK(pixel(1, 209) == "0 0 255 255\n");
  CHECK(pixel(296, 1) == "255 255 255 255\n");
}

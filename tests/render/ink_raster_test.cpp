// The label placer's raster (render/ink_raster.hpp, render/label_grid.hpp) against brute force:
// the separable dilation against marking a disc around every inked cell, the count of inked
// cells under a rotated rectangle against testing every cell of the page, and the page drawn in
// bands against the page drawn at once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "offtrack/render/ink_raster.hpp"
#include "offtrack/render/label_grid.hpp"
#include "offtrack/render/layout.hpp"
#include "offtrack/render/paper.hpp"
#include "offtrack/render/scale.hpp"
#include "offtrack/render/scene.hpp"
#include "offtrack/render/style.hpp"

using namespace offtrack;
using namespace offtrack::render;
using detail::Grid;
using detail::InkRaster;
using detail::Pose;
using detail::Rect;

namespace {

/// A raster of `w` x `h` cells with about one cell in `sparsity` inked (seeded: reproducible).
InkRaster random_raster(int w, int h, int sparsity, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> pick(0, sparsity - 1);
  InkRaster r(w, h, 5.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (pick(gen) == 0) r.set(x, y);
  return r;
}

}  // namespace

TEST_CASE("render.ink_raster.dilation_is_the_disc_around_every_inked_cell") {
  // Widths that end inside a word, on a word boundary and one past it; radii of whole and
  // fractional cells (2.25: the placer's 0.45 mm at 5 px/mm).
  for (const int w : {61, 64, 129})
    for (const double radius : {0.0, 1.0, 2.25, 3.7}) {
      const InkRaster in = random_raster(w, 37, 40, static_cast<unsigned>(w * 10 + radius * 4));
      InkRaster fast = in;
      fast.dilate(radius);
      const int reach = static_cast<int>(std::ceil(radius));
      int mismatches = 0, inked = 0;
      for (int v = 0; v < in.height(); ++v)
        for (int u = 0; u < w; ++u) {
          bool want = false;
          for (int dy = -reach; dy <= reach && !want; ++dy)
            for (int dx = -reach; dx <= reach && !want; ++dx) {
              const int x = u - dx, y = v - dy;
              want = dx * dx + dy * dy <= radius * radius + 1e-9 && x >= 0 && y >= 0 && x < w &&
                     y < in.height() && in.get(x, y);
            }
          mismatches += want != fast.get(u, v) ? 1 : 0;
          inked += want ? 1 : 0;
        }
      INFO("width " << w << ", radius " << radius);
      CHECK(mismatches == 0);
      CHECK(inked > 0);
    }
}

TEST_CASE("render.ink_raster.covered_counts_every_inked_cell_centre_inside") {
  // 200 x 150 cells at 5 px/mm: a 40 x 30 mm page. Rectangles at any angle, partly off the page
  // too (cells off the raster count as ink), with and without a count limit.
  const double page_h = 30.0, k = 5.0;
  const InkRaster raster = random_raster(200, 150, 25, 17);
  const Grid grid(raster, page_h);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> at_x(-5, 45), at_y(-5, 35), size(0.1, 9), angle(-3.2, 3.2);
  int checked = 0, nonzero = 0;
  for (int i = 0; i < 2000; ++i) {
    const Rect rect{-size(gen) / 2, -size(gen) / 2, size(gen), size(gen) / 3};
    // Every fifth rectangle axis-aligned or vertical, as most labels are.
    const double rot = i % 5 == 0 ? (i % 10 == 0 ? 0.0 : geom::pi / 2) : angle(gen);
    const Pose pose{Vec2(at_x(gen), at_y(gen)), rot};
    int want = 0;
    const double c = std::cos(rot), s = std::sin(rot);
    // Every cell of the rectangle's bounding box grown by 2 cells (an independent walk).
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const double fx : {rect.x0, rect.x1})
      for (const double fy : {rect.y0, rect.y1}) {
        const Vec2 p = pose.at + Vec2(c * fx - s * fy, s * fx + c * fy);
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
      }
    const int cx0 = static_cast<int>(std::floor(x0 * k)) - 2, cx1 = static_cast<int>(x1 * k) + 2;
    const int cy0 = static_cast<int>(std::floor((page_h - y1) * k)) - 2,
              cy1 = static_cast<int>((page_h - y0) * k) + 2;
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) {
        const Vec2 p((cx + 0.5) / k, page_h - (cy + 0.5) / k);
        const Vec2 d = p - pose.at;
        const double fx = c * d.x() + s * d.y(), fy = -s * d.x() + c * d.y();
        if (fx >= rect.x0 && fx <= rect.x1 && fy >= rect.y0 && fy <= rect.y1 && raster.at(cx, cy))
          ++want;
      }
    INFO("rectangle " << i);
    REQUIRE(grid.covered(rect, pose) == want);
    const int limited = grid.covered(rect, pose, 3);
    CHECK((want < 3 ? limited == want : limited >= 3));
    CHECK(grid.clear_under(rect, pose) == (want == 0));
    ++checked;
    nonzero += want > 0 ? 1 : 0;
  }
  CHECK(nonzero > checked / 4);
  CHECK(nonzero < checked);
}

TEST_CASE("render.ink_raster.bands_draw_the_page_drawn_at_once") {
  // Lines, a dashed arc, a filled polygon and text crossing the band borders (256 rows of
  // A4 landscape at 5 px/mm: 1050 rows), drawn in bands of 256, 7 and 1 rows and at once.
  Scene scene;
  Layer& world = scene.layer("world", Space::world);
  world.add(Polyline{{Vec2(10, 20), Vec2(250, 190), Vec2(50, 180)}, false}, "envelope_outline");
  world.add(Arc{Vec2(140, 100), 70, 0.3, 4.0}, "angle_marks");
  world.add(Polygon{{{Vec2(200, 30), Vec2(270, 50), Vec2(220, 160)}}, FillRule::nonzero},
            "envelope_outline");
  Text note;
  note.anchor = Vec2(40, 51.1);
  note.text = "Band border 51.2 mm";
  world.add(note, "title_text");
  const PageSetup page{parse_paper("A4"), Orientation::landscape, {}};
  Box box;
  box.extend(Vec2(0, 0));
  box.extend(Vec2(280, 200));
  const Placement placement = place_centred(box, Scale::metric(1000), page.drawable());
  const Layout laid = lay_out(scene, default_style(), page, placement);
  const InkRaster whole = detail::rasterize_ink(laid.layers, default_style(), page, placement,
                                                kPlacerPxPerMm, 0.97, 100000);
  int inked = 0;
  for (int y = 0; y < whole.height(); ++y)
    for (int x = 0; x < whole.width(); ++x) inked += whole.get(x, y) ? 1 : 0;
  CHECK(inked > 1000);
  for (const int band : {detail::kInkBandRows, 7, 1}) {
    const InkRaster banded = detail::rasterize_ink(laid.layers, default_style(), page, placement,
                                                   kPlacerPxPerMm, 0.97, band);
    REQUIRE(banded.width() == whole.width());
    REQUIRE(banded.height() == whole.height());
    int differ = 0;
    for (int y = 0; y < whole.height(); ++y)
      for (int x = 0; x < whole.width(); ++x) differ += banded.get(x, y) != whole.get(x, y) ? 1 : 0;
    INFO("band " << band);
    CHECK(differ == 0);
  }
}

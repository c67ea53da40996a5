// The label placer's raster (render/ink_raster.hpp, render/label_grid.hpp) against brute force:
// the separable dilation against marking a disc around every inked cell, the count of inked
// cells under a rotated rectangle against testing every cell of the page, and the page drawn in
// bands against the page drawn at once; a blank row is not stored, before or after a dilation.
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

/// A raster of `w` x `h` cells with about one cell in `sparsity` inked (seeded: reproducible),
/// in the rows for which `inked_row` is true (all by default).
template <class Rows = bool (*)(int)>
InkRaster random_raster(
    int w, int h, int sparsity, unsigned seed, Rows inked_row = [](int) { return true; }) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> pick(0, sparsity - 1);
  InkRaster r(w, h, 5.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (pick(gen) == 0 && inked_row(y)) r.set(x, y);
  return r;
}

/// Cells of `in` dilated by `radius` cells, by brute force: a disc around every inked cell.
std::vector<std::vector<bool>> brute_dilation(const InkRaster& in, double radius) {
  const int reach = static_cast<int>(std::ceil(radius));
  std::vector<std::vector<bool>> out(static_cast<std::size_t>(in.height()),
                                     std::vector<bool>(static_cast<std::size_t>(in.width())));
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x) {
      if (!in.get(x, y)) continue;
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const int u = x + dx, v = y + dy;
          if (dx * dx + dy * dy <= radius * radius + 1e-9 && u >= 0 && v >= 0 && u < in.width() &&
              v < in.height())
            out[static_cast<std::size_t>(v)][static_cast<std::size_t>(u)] = true;
        }
    }
  return out;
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
      const auto want = brute_dilation(in, radius);
      int mismatches = 0, inked = 0;
      for (int v = 0; v < in.height(); ++v)
        for (int u = 0; u < w; ++u) {
          const bool cell = want[static_cast<std::size_t>(v)][static_cast<std::size_t>(u)];
          mismatches += cell != fast.get(u, v) ? 1 : 0;
          inked += cell ? 1 : 0;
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
  // Lines, a dashed arc, a filled polygon and text crossing the band borders (A4 landscape at
  // 5 px/mm: 1050 rows), drawn in bands of kInkBandRows, 256, 7 and 1 rows and at once.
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
  for (const int band : {detail::kInkBandRows, 256, 7, 1}) {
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

TEST_CASE("render.ink_raster.blank_rows_are_not_stored") {
  // Ink in two bands of rows (10..14 and 30..31) of 60: only those rows are stored; the in-place
  // dilation stores exactly the rows within its reach of them and is the brute-force disc.
  const auto in_bands = [](int y) { return (y >= 10 && y <= 14) || (y >= 30 && y <= 31); };
  for (const int w : {61, 130})
    for (const double radius : {0.0, 1.0, 2.25, 3.7}) {
      const InkRaster in = random_raster(w, 60, 6, static_cast<unsigned>(w + radius * 8), in_bands);
      int inked_rows = 0;
      for (int y = 0; y < in.height(); ++y) {
        bool inked = false;
        for (int x = 0; x < w; ++x) inked = inked || in.get(x, y);
        inked_rows += inked ? 1 : 0;
      }
      INFO("width " << w << ", radius " << radius);
      REQUIRE(inked_rows == 7);  // every row of the bands has ink at this sparsity
      CHECK(in.rows_stored() == 7);
      InkRaster fast = in;  // a copy stores the same rows
      CHECK(fast.rows_stored() == 7);
      fast.dilate(radius);
      const auto want = brute_dilation(in, radius);
      int mismatches = 0, want_rows = 0;
      for (int v = 0; v < in.height(); ++v) {
        bool row_inked = false;
        for (int u = 0; u < w; ++u) {
          const bool cell = want[static_cast<std::size_t>(v)][static_cast<std::size_t>(u)];
          mismatches += cell != fast.get(u, v) ? 1 : 0;
          row_inked = row_inked || cell;
        }
        want_rows += row_inked ? 1 : 0;
      }
      CHECK(mismatches == 0);
      CHECK(fast.rows_stored() == want_rows);
      CHECK(in.rows_stored() == 7);  // the copy was dilated, not the original
      fast.clear();
      CHECK(fast.rows_stored() == 0);
      CHECK_FALSE(fast.any(0, 0, w - 1, fast.height() - 1));
    }
}

// Internal (not installed): the label placer's ink raster, part of the layout stage.
//
// A raster of square cells over the page, one bit a cell, set where there is ink; row 0 at the
// top of the page, column 0 at its left edge, `px_per_mm` cells a mm. rasterize_ink() draws
// laid-out layers with Cairo (cairo_painter.hpp, the backends' own drawing, not a backend) in
// bands of rows, so the Cairo surface it needs is a strip of the page, not the page.
//
// Memory. A row is stored only once a cell of it is inked (an ANSI C page at 5 px/mm is 2 160
// rows of 352 bytes, 760 kB a raster): the placer keeps seven rasters, four of them mostly blank
// rows (the vehicles, the markers, the labels placed, and the labels with the markers), and
// dilate() works in place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "offtrack/render/layout.hpp"

namespace offtrack::render::detail {

class InkRaster {
 public:
  InkRaster() = default;
  /// An empty raster of `width` x `height` cells (both >= 0).
  InkRaster(int width, int height, double px_per_mm);
  InkRaster(const InkRaster& other);
  InkRaster& operator=(const InkRaster& other);
  InkRaster(InkRaster&&) noexcept = default;
  InkRaster& operator=(InkRaster&&) noexcept = default;

  int width() const { return width_; }
  int height() const { return height_; }
  double px_per_mm() const { return px_per_mm_; }

  /// Whether cell (x, y) is inked; cells off the raster count as ink.
  bool at(int x, int y) const { return x < 0 || y < 0 || x >= width_ || y >= height_ || get(x, y); }
  /// Cell (x, y), on the raster.
  bool get(int x, int y) const { return ((row(y)[x >> 6] >> (x & 63)) & 1u) != 0; }
  /// Inks cell (x, y), on the raster.
  void set(int x, int y) { row(y)[x >> 6] |= std::uint64_t{1} << (x & 63); }
  /// Clears every cell (and frees the rows).
  void clear();
  /// Rows stored (with an inked cell once).
  int rows_stored() const;

  /// Inks every cell within `radius_px` cells of an inked one: the cells (u, v) with
  /// (u - x)^2 + (v - y)^2 <= radius_px^2 of an inked (x, y), on the raster. Separable: a disc is
  /// a stack of horizontal runs, so each row is the union of the rows within reach, each widened
  /// by its run's half-width.
  void dilate(double radius_px);

  /// Inks every cell of row `y` whose column is set in `columns` (a row of words()).
  void or_row(int y, const std::vector<std::uint64_t>& columns);
  /// Inks all of row `y`.
  void fill_row(int y);

  /// Calls f(x) for each inked cell of row `y` in columns x0..x1 (on the raster), left to right,
  /// until f returns false; returns false if f did.
  template <class F>
  bool each_inked(int y, int x0, int x1, F f) const {
    const std::uint64_t* r = row(y);
    const int w0 = x0 >> 6, w1 = x1 >> 6;
    for (int w = w0; w <= w1; ++w) {
      std::uint64_t bits = r[w];
      if (w == w0) bits &= ~std::uint64_t{0} << (x0 & 63);
      if (w == w1 && (x1 & 63) != 63) bits &= (std::uint64_t{1} << ((x1 & 63) + 1)) - 1;
      while (bits) {
        const int x = (w << 6) + __builtin_ctzll(bits);
        if (!f(x)) return false;
        bits &= bits - 1;
      }
    }
    return true;
  }

  /// Whether any cell of columns x0..x1 and rows y0..y1 (all on the raster) is inked.
  bool any(int x0, int y0, int x1, int y1) const;

  /// Words (64 cells) a row.
  int words() const { return words_; }

 private:
  using Row = std::unique_ptr<std::uint64_t[]>;
  /// Row y's words; a row never inked reads as the blank row.
  const std::uint64_t* row(int y) const {
    const Row& r = rows_[static_cast<std::size_t>(y)];
    return r ? r.get() : blank_.data();
  }
  /// Row y's words for writing, stored (blank) if it was not.
  std::uint64_t* row(int y);
  /// Clears the bits past the last column of row `r`.
  void trim(std::uint64_t* r) const;

  int width_ = 0, height_ = 0, words_ = 0;
  double px_per_mm_ = 1;
  std::vector<Row> rows_;             // height_ rows, null until inked
  std::vector<std::uint64_t> blank_;  // words_ zeros
};

/// Rows of the page drawn at a time by rasterize_ink(): a strip of 64 rows of 4-byte pixels
/// (0.7 MB on ANSI C at 5 px/mm) instead of the whole page (24 MB). Narrower strips cost more
/// drawing passes; 64 rows was no slower than 256 on the WB-67 sheet (93 against 100-107 ms CPU)
/// and took 3 MiB less.
inline constexpr int kInkBandRows = 64;

/// Draws the items of `layers` marked `obstacle` (dashes drawn solid) on a white page at
/// `px_per_mm` cells a mm, ceil(page mm x px_per_mm) cells a side, and inks each cell whose
/// colour, composited over white, has a luminance (Rec. 601 weights) below `dark_below` (0..1).
/// The page is drawn `band_rows` rows at a time (any band height gives the same raster).
InkRaster rasterize_ink(const std::vector<LaidLayer>& layers, const Style& style,
                        const PageSetup& page, const Placement& placement, double px_per_mm,
                        double dark_below, int band_rows = kInkBandRows);

}  // namespace offtrack::render::detail

// Internal (not installed): the label placer's grid of cells a label's ink may not touch, over an
// ink raster (ink_raster.hpp). Rectangles are given in a text's frame (text_block.hpp Rect) at a
// pose on paper; a cell belongs to a rectangle when its centre is inside it.
#pragma once

#include <climits>
#include <utility>

#include "offtrack/render/ink_raster.hpp"
#include "offtrack/render/text_block.hpp"

namespace offtrack::render::detail {

class Grid {
 public:
  Grid(InkRaster r, double page_height) : r_(std::move(r)), h_(page_height) {}

  /// Marks every cell within `radius_mm` of an inked cell.
  void dilate(double radius_mm) { r_.dilate(radius_mm * r_.px_per_mm()); }

  /// Inked cells under the rectangle; cells off the raster count as ink. A rectangle too far off
  /// to walk counts as kFarCovered: more than any label-sized rectangle near the page. Counting
  /// stops at `limit`: the result is exact below it, and >= limit otherwise.
  int covered(const Rect& rect, const Pose& pose, int limit = INT_MAX) const;

  /// Whether the rectangle covers no inked cell (covered() == 0).
  bool clear_under(const Rect& rect, const Pose& pose) const { return covered(rect, pose, 1) == 0; }

  static constexpr int kFarCovered = 1 << 16;

  void clear() { r_.clear(); }
  /// A grid of the same cells with none marked.
  Grid blank() const { return Grid(InkRaster(r_.width(), r_.height(), r_.px_per_mm()), h_); }

  /// Marks every cell outside `area` (paper mm): labels stay within the page's margins.
  void block_outside(const PaperRect& area);

  /// Marks the cells of the rectangle that are on the raster.
  void mark(const Rect& rect, const Pose& pose);

  /// A segment as a thin rectangle (paper mm), `half` mm either side.
  static std::pair<Rect, Pose> segment(const Vec2& a, const Vec2& b, double half);

 private:
  /// The cells a rectangle's box spans, the box as it is (`near`: no corner more than the
  /// raster's own size beyond it) or clipped to the raster.
  struct Box {
    int x0, y0, x1, y1;
    bool near;
  };
  /// The box of the rectangle, or none (returns false) when it is far and `on_raster` is not
  /// asked: a dimension label 1e143 mm away overflowed the cell numbers and walked for ever
  /// (fuzzing, fuzz/regressions/render/dimension-timeout).
  bool box(const Rect& rect, const Pose& pose, bool on_raster, Box& out) const;

  InkRaster r_;
  double h_;
};

}  // namespace offtrack::render::detail

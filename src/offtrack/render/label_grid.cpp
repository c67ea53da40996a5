// The label placer's grid. See label_grid.hpp.
//
// covered() walks only the inked cells of a rectangle's box (the raster's set bits, a word of 64
// cells at a time) and tests their centres against the rectangle, instead of testing every cell
// of the box; a box that is wholly on the raster and holds no ink is free at once. The centre
// test is the same expression for every cell, so the count is the count of the cell walk.
#include "offtrack/render/label_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace offtrack::render::detail {

namespace {

/// Whether the centre of cell (cx, cy) is inside `rect` at `pose` (c, s: the pose's cosine and
/// sine; k cells a mm; h the page height, mm).
struct Inside {
  const Rect& rect;
  const Pose& pose;
  double c, s, k, h;
  bool operator()(int cx, int cy) const {
    const Vec2 p((cx + 0.5) / k, h - (cy + 0.5) / k);  // paper mm
    const Vec2 d = p - pose.at;
    const double fx = c * d.x() + s * d.y(), fy = -s * d.x() + c * d.y();
    return fx >= rect.x0 && fx <= rect.x1 && fy >= rect.y0 && fy <= rect.y1;
  }
};

}  // namespace

bool Grid::box(const Rect& rect, const Pose& pose, bool on_raster, Box& out) const {
  const Ring q = rect_ring(rect, pose);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Vec2& p : q) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  const double k = r_.px_per_mm();
  const double fx0 = std::floor(x0 * k), fx1 = std::ceil(x1 * k);
  const double fy0 = std::floor((h_ - y1) * k), fy1 = std::ceil((h_ - y0) * k);
  const double w = r_.width(), h = r_.height();
  const bool near = fx0 >= -w && fx1 <= 2 * w && fy0 >= -h && fy1 <= 2 * h;
  if (!near && !on_raster) return false;
  // Near: the box as it is; far: the box within the raster (also for a NaN corner).
  const auto cell = [&](double v, double hi) {
    return static_cast<int>(near ? v : v >= 0 ? std::min(v, hi - 1) : 0.0);
  };
  out = Box{cell(fx0, w), cell(fy0, h), cell(fx1, w), cell(fy1, h), near};
  return true;
}

int Grid::covered(const Rect& rect, const Pose& pose, int limit) const {
  Box b{};
  if (!box(rect, pose, false, b)) return kFarCovered;
  const Inside inside{rect,           pose, std::cos(pose.rotation), std::sin(pose.rotation),
                      r_.px_per_mm(), h_};
  int n = 0;
  if (b.x0 > b.x1 || b.y0 > b.y1 || limit <= 0) return 0;
  if (b.x0 >= 0 && b.y0 >= 0 && b.x1 < r_.width() && b.y1 < r_.height()) {
    // On the raster: only inked cells can count.
    if (!r_.any(b.x0, b.y0, b.x1, b.y1)) return 0;
    for (int cy = b.y0; cy <= b.y1; ++cy) {
      const bool more = r_.each_inked(cy, b.x0, b.x1, [&](int cx) {
        if (inside(cx, cy)) ++n;
        return n < limit;
      });
      if (!more) return n;
    }
    return n;
  }
  // Partly off the raster (cells there count as ink): every cell.
  for (int cy = b.y0; cy <= b.y1; ++cy)
    for (int cx = b.x0; cx <= b.x1; ++cx)
      if (r_.at(cx, cy) && inside(cx, cy) && ++n >= limit) return n;
  return n;
}

void Grid::block_outside(const PaperRect& area) {
  const double k = r_.px_per_mm();
  std::vector<std::uint64_t> columns(static_cast<std::size_t>(r_.words()), 0);
  for (int x = 0; x < r_.width(); ++x) {
    const double px = (x + 0.5) / k;
    if (px < area.x || px > area.x + area.width) columns[x >> 6] |= std::uint64_t{1} << (x & 63);
  }
  for (int y = 0; y < r_.height(); ++y) {
    const double py = h_ - (y + 0.5) / k;
    if (py < area.y || py > area.y + area.height)
      r_.fill_row(y);
    else
      r_.or_row(y, columns);
  }
}

void Grid::mark(const Rect& rect, const Pose& pose) {
  Box b{};
  box(rect, pose, true, b);
  const Inside inside{rect,           pose, std::cos(pose.rotation), std::sin(pose.rotation),
                      r_.px_per_mm(), h_};
  for (int cy = std::max(b.y0, 0); cy <= std::min(b.y1, r_.height() - 1); ++cy)
    for (int cx = std::max(b.x0, 0); cx <= std::min(b.x1, r_.width() - 1); ++cx)
      if (inside(cx, cy)) r_.set(cx, cy);
}

std::pair<Rect, Pose> Grid::segment(const Vec2& a, const Vec2& b, double half) {
  const Vec2 d = b - a;
  const double len = d.norm();
  return {Rect{0, -half, len, half}, Pose{a, std::atan2(d.y(), d.x())}};
}

}  // namespace offtrack::render::detail

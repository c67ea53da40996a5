// The label placer's candidates. See label_candidates.hpp.
#include "offtrack/render/label_candidates.hpp"

#include <algorithm>
#include <cmath>

namespace offtrack::render::detail {

namespace {

/// A label set along the line from -> to (paper mm): the line's length and unit direction, the
/// text's reading rotation and its up, its width, and the frame-origin offsets that put its ink
/// clear above (ink bottom at +clear) or below (ink top at -clear) a line of half width
/// `line_half_width`; `cx` centres it. Empty for a degenerate or non-finite line.
struct LineFrame {
  double len = 0;
  Vec2 u{0, 0}, up{0, 0};
  double rot = 0, w = 0, clear = 0, above = 0, below = 0, cx = 0;
  /// The pose whose text is centred on the point `centre` offset by `side` (above or below).
  Pose pose(const Vec2& centre, double side) const {
    return Pose{centre + side * up - rotate(Vec2(cx, 0), rot), rot};
  }
};

std::optional<LineFrame> line_frame(const Block& b, const Vec2& from, const Vec2& to,
                                    double line_half_width) {
  const Vec2 d = to - from;
  LineFrame f;
  f.len = d.norm();
  if (!(f.len > 0 && std::isfinite(f.len))) return std::nullopt;
  f.u = d / f.len;
  f.rot = readable(f.u);
  f.up = rotate(Vec2(0, 1), f.rot);
  f.w = b.bounds.x1 - b.bounds.x0;
  f.clear = kLabelClearanceMm + line_half_width + 0.1;
  f.above = f.clear - b.bounds.y0;
  f.below = -f.clear - b.bounds.y1;
  f.cx = 0.5 * (b.bounds.x0 + b.bounds.x1);
  return f;
}

}  // namespace

/// Candidates along a line from `from` to `to` (paper mm; the label's text runs along it), on
/// either side, centred at distances from `from` sorted by closeness to `preferred` (0..1); the
/// label's near end at least `min_t` mm from `from`.
bool along(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& to,
           double preferred, double line_half_width, double min_t) {
  const auto f = line_frame(b, from, to, line_half_width);
  if (!f) return true;
  const double lo = 0.5 * f->w + std::max(min_t, 0.5), hi = f->len - 0.5 * f->w - 0.5;
  if (hi < lo) return true;
  // A position every 1 mm; a line longer than kMaxAlongPositions mm (more than any page: the A0
  // diagonal is 1456 mm) gets that many, spread evenly over it. A dimension of 1e12 mm on paper
  // ran for ever (fuzzing: fuzz/regressions/render/dimension-timeout).
  std::vector<double> ts;
  if (hi - lo <= kMaxAlongPositions) {
    for (double t = lo; t <= hi + 1e-9; t += 1.0) ts.push_back(t);
  } else {
    for (int i = 0; i <= kMaxAlongPositions; ++i)
      ts.push_back(lo + (hi - lo) * i / kMaxAlongPositions);
  }
  const double t0 = std::clamp(preferred * f->len, lo, hi);
  std::stable_sort(ts.begin(), ts.end(),
                   [&](double x, double y) { return std::abs(x - t0) < std::abs(y - t0); });
  for (double t : ts)
    for (double side : {f->above, f->below})
      if (!out(Candidate{f->pose(from + t * f->u, side), {}, false})) return false;
  return true;
}

/// Candidates beyond the end `tip` of a line coming from `from`: the text on an extension line,
/// its near end `min_mm` to `max_mm` mm beyond the tip.
bool beyond(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& tip,
            double line_half_width, double max_mm, double min_mm) {
  const auto f = line_frame(b, from, tip, line_half_width);
  if (!f) return true;
  for (double gap = min_mm; gap <= max_mm; gap += 1.0)
    for (double side : {f->above, f->below})
      if (!out(Candidate{f->pose(tip + (gap + 0.5 * f->w) * f->u, side),
                         Leader(tip, tip + (gap + f->w + 0.5) * f->u), true}))
        return false;
  return true;
}

/// Candidates beyond the end `tip` of a line coming from `from` with a horizontal landing, as CAD
/// draws a leader: an extension of `gap` mm along the line, then a shelf under the horizontal
/// text, to the side the line points to. For a long label that does not fit along its leader.
bool landing(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& tip,
             double line_half_width, double max_mm) {
  const auto f = line_frame(b, from, tip, line_half_width);
  if (!f) return true;
  const double side = f->u.x() >= 0 ? 1.0 : -1.0;
  for (double gap = 2.0; gap <= max_mm; gap += 1.0) {
    const Vec2 elbow = tip + gap * f->u;
    const Vec2 shelf_end = elbow + Vec2(side * (f->w + 1.0), 0);
    // Text above the shelf, starting 0.5 mm from the elbow.
    const double x = side > 0 ? elbow.x() + 0.5 - b.bounds.x0 : elbow.x() - 0.5 - b.bounds.x1;
    if (!out(Candidate{Pose{Vec2(x, elbow.y() + f->clear - b.bounds.y0), 0.0},
                       Leader(tip, elbow, shelf_end), true}))
      return false;
  }
  return true;
}

/// Candidates around a point `target` for an unrotated block: its preferred pose first, then the
/// compass positions at growing distances (with a leader beyond the first ring).
bool around(const CandidateSink& out, const Block& b, const Pose& preferred, const Vec2& target) {
  if (!out(Candidate{preferred, {}, false})) return false;
  const double w = b.bounds.x1 - b.bounds.x0, h = b.bounds.y1 - b.bounds.y0;
  const Vec2 mid(0.5 * (b.bounds.x0 + b.bounds.x1), 0.5 * (b.bounds.y0 + b.bounds.y1));
  // Start the compass at the preferred side.
  const Vec2 pref = preferred.map(mid) - target;
  const double a0 = pref.norm() > 1e-9 ? std::atan2(pref.y(), pref.x()) : geom::pi / 4;
  const int directions = 16;
  for (double dist : {0.6, 1.2, 2.5, 4.0, 6.0, 9.0, 13.0}) {
    for (int k = 0; k < directions; ++k) {
      // Alternate either side of the preferred direction: 0, +1, -1, +2, -2, ...
      const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
      const double a = a0 + step * 2 * geom::pi / directions;
      const Vec2 v(std::cos(a), std::sin(a));
      const double support = std::abs(v.x()) * w / 2 + std::abs(v.y()) * h / 2;
      const Vec2 centre = target + (dist + support) * v;
      Candidate c{Pose{centre - mid, 0}, {}, dist > 2.0};
      // From near the target to the box's edge point facing it.
      if (c.is_leader) c.leader = Leader(target + 0.5 * v, centre - (support + 0.3) * v);
      if (!out(c)) return false;
    }
  }
  return true;
}

}  // namespace offtrack::render::detail

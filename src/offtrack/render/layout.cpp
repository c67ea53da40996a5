// The layout stage and the label placer. See layout.hpp.
#include "offtrack/render/layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>

#include "offtrack/base/error.hpp"
#include "offtrack/render/cairo_backend.hpp"
#include "offtrack/render/math_text.hpp"
#include "offtrack/render/text_metrics.hpp"

namespace offtrack::render {

namespace {

constexpr double kLineSpacing = 1.2;  // x the em, between baselines of multi-line text
constexpr double kHaloPadMm = 0.5;    // halo beyond the label's ink
constexpr double kLabelGapMm = 0.5;   // placed labels keep this far from each other (plus cells)

/// The rotation (radians CCW on paper) of text along paper direction `dir`, never upside down:
/// in (-pi/2, pi/2].
double readable(const Vec2& dir) {
  double a = std::atan2(dir.y(), dir.x());
  if (a > geom::pi / 2 + 1e-12) a -= geom::pi;
  if (a <= -geom::pi / 2 + 1e-12) a += geom::pi;
  return a;
}

Vec2 rotate(const Vec2& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// A rectangle in a text's own frame (mm, x along the baseline, y up).
struct Rect {
  double x0, y0, x1, y1;
};

/// Shaped text in its own frame: origin at the alignment anchor, unrotated.
struct Block {
  struct Line {
    Vec2 origin;  // baseline start, frame mm
    ShapedLine shaped;
    std::string text;
  };
  std::vector<Line> lines;
  std::vector<Rect> ink;  // per glyph with ink
  Rect bounds{0, 0, 0, 0};
  double size_mm = 0, cap_mm = 0;
  FontFace font = FontFace::regular;
  bool empty() const { return ink.empty(); }
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t start = 0;;) {
    const std::size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return lines;
}

Block make_block(const std::string& text, HAlign h, VAlign v, double size_pt, FontFace font) {
  Block b;
  b.font = font;
  b.size_mm = size_pt * mm_per_pt;
  const FaceMetrics fm = face_metrics(font, b.size_mm);
  b.cap_mm = fm.cap_height;
  const std::vector<std::string> lines = split_lines(text);
  const double spacing = kLineSpacing * b.size_mm;
  const double n1 = static_cast<double>(lines.size() - 1);
  double b0 = 0;  // first baseline, y up from the anchor
  switch (v) {
    case VAlign::baseline:
      b0 = 0;
      break;
    case VAlign::top:
      b0 = -fm.cap_height;
      break;
    case VAlign::middle:
      b0 = (n1 * spacing - fm.cap_height) / 2;
      break;
    case VAlign::bottom:
      b0 = n1 * spacing + fm.descent;
      break;
  }
  bool first = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Block::Line line{{0, 0}, shape_markup(font, lines[i], b.size_mm), lines[i]};
    const double w = line.shaped.advance;
    const double x = h == HAlign::left ? 0 : h == HAlign::centre ? -w / 2 : -w;
    line.origin = Vec2(x, b0 - static_cast<double>(i) * spacing);
    for (const ShapedGlyph& g : line.shaped.glyphs) {
      if (!(g.ink_x1 > g.ink_x0)) continue;
      const Rect r{x + g.ink_x0, line.origin.y() + g.ink_y0, x + g.ink_x1,
                   line.origin.y() + g.ink_y1};
      b.ink.push_back(r);
      if (first) {
        b.bounds = r;
        first = false;
      } else {
        b.bounds = {std::min(b.bounds.x0, r.x0), std::min(b.bounds.y0, r.y0),
                    std::max(b.bounds.x1, r.x1), std::max(b.bounds.y1, r.y1)};
      }
    }
    b.lines.push_back(std::move(line));
  }
  return b;
}

/// A position for a block: its frame's origin on paper and rotation.
struct Pose {
  Vec2 at;
  double rotation = 0;
  Vec2 map(const Vec2& frame) const { return at + rotate(frame, rotation); }
};

Ring rect_ring(const Rect& r, const Pose& p, double pad = 0) {
  return {p.map({r.x0 - pad, r.y0 - pad}), p.map({r.x1 + pad, r.y0 - pad}),
          p.map({r.x1 + pad, r.y1 + pad}), p.map({r.x0 - pad, r.y1 + pad})};
}

void emit_block(LaidLayer& layer, const Block& b, const Pose& p, const std::string& role) {
  for (const Block::Line& line : b.lines) {
    if (line.shaped.glyphs.empty()) continue;
    GlyphRun run;
    run.origin = p.map(line.origin);
    run.rotation = p.rotation;
    run.size_mm = b.size_mm;
    run.cap_mm = b.cap_mm;
    run.font = b.font;
    run.text = plain_text(line.text);
    for (const ShapedGlyph& g : line.shaped.glyphs)
      run.glyphs.push_back(RunGlyph{g.index, g.x, g.dy, g.font, g.size_mm, g.cp});
    layer.items.push_back(LaidItem{std::move(run), role, true});
  }
}

/// A filled arrowhead (paper mm) with its tip at `tip` pointing along unit `dir`.
Ring arrowhead(const Vec2& tip, const Vec2& dir, double length) {
  const double half = length / 6.0;
  const Vec2 base = tip - length * dir;
  const Vec2 side(-dir.y() * half, dir.x() * half);
  return {tip, base + side, base - side};
}

// ---- the placer's raster ------------------------------------------------------------------------

/// Cells (row 0 at the top of the page) that a label's ink may not touch.
class Grid {
 public:
  Grid(detail::InkRaster r, double page_height) : r_(std::move(r)), h_(page_height) {}

  /// Marks every cell within `radius` mm of an inked cell.
  void dilate(double radius_mm) {
    const double rp = radius_mm * r_.px_per_mm;
    const int reach = static_cast<int>(std::ceil(rp));
    std::vector<std::pair<int, int>> disc;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx)
        if (dx * dx + dy * dy <= rp * rp + 1e-9) disc.emplace_back(dx, dy);
    std::vector<unsigned char> out(r_.ink.size(), 0);
    for (int y = 0; y < r_.height; ++y)
      for (int x = 0; x < r_.width; ++x) {
        if (!r_.ink[index(x, y)]) continue;
        for (const auto& [dx, dy] : disc) {
          const int u = x + dx, v = y + dy;
          if (u >= 0 && v >= 0 && u < r_.width && v < r_.height) out[index(u, v)] = 1;
        }
      }
    r_.ink = std::move(out);
  }

  /// Calls f(x, y) for every cell whose centre is inside the rectangle `rect` (frame) at `pose`,
  /// and returns true; or, when the rectangle's box reaches more than the raster's own size
  /// beyond it (no label or leader near the page does; a dimension label 1e143 mm away overflowed
  /// the cell numbers and walked for ever: fuzzing, fuzz/regressions/render/dimension-timeout),
  /// returns false after calling f for its cells on the raster only if `on_raster`, else for none.
  template <class F>
  bool cells(const Rect& rect, const Pose& pose, F f, bool on_raster = false) const {
    const Ring q = rect_ring(rect, pose);
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Vec2& p : q) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    const double k = r_.px_per_mm;
    const double fx0 = std::floor(x0 * k), fx1 = std::ceil(x1 * k);
    const double fy0 = std::floor((h_ - y1) * k), fy1 = std::ceil((h_ - y0) * k);
    const double w = r_.width, h = r_.height;
    const bool near = fx0 >= -w && fx1 <= 2 * w && fy0 >= -h && fy1 <= 2 * h;
    if (!near && !on_raster) return false;
    // Near: the box as it is; far: the box within the raster (also for a NaN corner).
    const auto cell = [&](double v, double hi) {
      return static_cast<int>(near ? v : v >= 0 ? std::min(v, hi - 1) : 0.0);
    };
    const int cx0 = cell(fx0, w), cx1 = cell(fx1, w), cy0 = cell(fy0, h), cy1 = cell(fy1, h);
    const double c = std::cos(pose.rotation), s = std::sin(pose.rotation);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) {
        const Vec2 p((cx + 0.5) / k, h_ - (cy + 0.5) / k);  // paper mm
        const Vec2 d = p - pose.at;
        const double fx = c * d.x() + s * d.y(), fy = -s * d.x() + c * d.y();
        if (fx >= rect.x0 && fx <= rect.x1 && fy >= rect.y0 && fy <= rect.y1) f(cx, cy);
      }
    return near;
  }

  /// Inked cells under the rectangle; cells off the raster count as ink. A rectangle too far off
  /// to walk (cells()) counts as kFarCovered: more than any label-sized rectangle near the page.
  int covered(const Rect& rect, const Pose& pose) const {
    static constexpr int kFarCovered = 1 << 16;
    int n = 0;
    if (!cells(rect, pose, [&](int x, int y) { n += r_.at(x, y) ? 1 : 0; })) return kFarCovered;
    return n;
  }

  void clear() { std::fill(r_.ink.begin(), r_.ink.end(), 0); }

  /// Marks every cell outside `area` (paper mm): labels stay within the page's margins.
  void block_outside(const PaperRect& area) {
    const double k = r_.px_per_mm;
    for (int y = 0; y < r_.height; ++y)
      for (int x = 0; x < r_.width; ++x) {
        const double px = (x + 0.5) / k, py = h_ - (y + 0.5) / k;
        if (px < area.x || px > area.x + area.width || py < area.y || py > area.y + area.height)
          r_.ink[index(x, y)] = 1;
      }
  }

  void mark(const Rect& rect, const Pose& pose) {
    cells(
        rect, pose,
        [&](int x, int y) {
          if (x >= 0 && y >= 0 && x < r_.width && y < r_.height) r_.ink[index(x, y)] = 1;
        },
        true);
  }

  /// A segment as a thin rectangle (paper mm), `half` mm either side.
  static std::pair<Rect, Pose> segment(const Vec2& a, const Vec2& b, double half) {
    const Vec2 d = b - a;
    const double len = d.norm();
    return {Rect{0, -half, len, half}, Pose{a, std::atan2(d.y(), d.x())}};
  }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * r_.width + x; }
  detail::InkRaster r_;
  double h_;
};

// ---- candidates ---------------------------------------------------------------------------------

struct Candidate {
  Pose pose;
  std::vector<std::vector<Vec2>> leaders;  // paper mm polylines (extension lines, leaders)
  bool is_leader = false;                  // placed away from its preferred spot
  double angle = 0;                        // a radial dimension's leader direction (radians)
};

/// A radial dimension whose leader turns with its label: drawn once the label is placed.
struct Radial {
  Vec2 centre;  // paper mm
  double radius = 0, arrow = 0;
  std::size_t layer = 0;
  bool obstacle = true;
};

/// One movable label waiting for the placer.
struct Pending {
  Block block;
  std::string role;
  std::size_t label_layer = 0, leader_layer = 0;
  std::vector<Candidate> candidates;
  std::optional<Radial> radial;
};

/// Most label positions tried along one line (along()).
constexpr int kMaxAlongPositions = 2000;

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

/// Candidates along a line from `from` to `to` (paper mm; the label's text runs along it), on
/// either side, centred at distances from `from` sorted by closeness to `preferred` (0..1).
void along(std::vector<Candidate>& out, const Block& b, const Vec2& from, const Vec2& to,
           double preferred, double line_half_width, double min_t = 0) {
  const auto f = line_frame(b, from, to, line_half_width);
  if (!f) return;
  const double lo = std::max(min_t, 0.5 * f->w + 0.5), hi = f->len - 0.5 * f->w - 0.5;
  if (hi < lo) return;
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
      out.push_back({f->pose(from + t * f->u, side), {}, false});
}

/// Candidates beyond the end `tip` of a line coming from `from`: the text on an extension line.
void beyond(std::vector<Candidate>& out, const Block& b, const Vec2& from, const Vec2& tip,
            double line_half_width, double max_mm = 40) {
  const auto f = line_frame(b, from, tip, line_half_width);
  if (!f) return;
  for (double gap = 1.0; gap <= max_mm; gap += 1.0)
    for (double side : {f->above, f->below}) {
      Candidate c{f->pose(tip + (gap + 0.5 * f->w) * f->u, side), {}, true};
      c.leaders.push_back({tip, tip + (gap + f->w + 0.5) * f->u});
      out.push_back(std::move(c));
    }
}

/// Candidates beyond the end `tip` of a line coming from `from` with a horizontal landing, as CAD
/// draws a leader: an extension of `gap` mm along the line, then a shelf under the horizontal
/// text, to the side the line points to. For a long label that does not fit along its leader.
void landing(std::vector<Candidate>& out, const Block& b, const Vec2& from, const Vec2& tip,
             double line_half_width, double max_mm = 30) {
  const auto f = line_frame(b, from, tip, line_half_width);
  if (!f) return;
  const double side = f->u.x() >= 0 ? 1.0 : -1.0;
  for (double gap = 2.0; gap <= max_mm; gap += 1.0) {
    const Vec2 elbow = tip + gap * f->u;
    const Vec2 shelf_end = elbow + Vec2(side * (f->w + 1.0), 0);
    // Text above the shelf, starting 0.5 mm from the elbow.
    const double x = side > 0 ? elbow.x() + 0.5 - b.bounds.x0 : elbow.x() - 0.5 - b.bounds.x1;
    Candidate c{Pose{Vec2(x, elbow.y() + f->clear - b.bounds.y0), 0.0}, {}, true};
    c.leaders.push_back({tip, elbow, shelf_end});
    out.push_back(std::move(c));
  }
}

/// Candidates around a point `target` for an unrotated block: its preferred pose first, then the
/// compass positions at growing distances (with a leader beyond the first ring).
void around(std::vector<Candidate>& out, const Block& b, const Pose& preferred,
            const Vec2& target) {
  out.push_back({preferred, {}, false});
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
      if (c.is_leader) {
        // From near the target to the box's edge point facing it.
        const Vec2 edge = centre - (support + 0.3) * v;
        c.leaders.push_back({target + 0.5 * v, edge});
      }
      out.push_back(std::move(c));
    }
  }
}

}  // namespace

bool halo_may_cover(const std::string& role) {
  if (role == "vehicle_outline" || role == "vehicle_wheels" || role == "wheel_paths") return false;
  return !(role.size() > 5 && role.compare(role.size() - 5, 5, "_path") == 0);
}

namespace {

/// The layout under construction.
class Builder {
 public:
  Builder(const Scene& scene, const Style& style, const PageSetup& page, const Placement& placement)
      : scene_(scene), style_(style), page_(page), placement_(placement) {
    for (const Layer& l : scene.layers) out_.layers.push_back(LaidLayer{l.name, l.space, {}});
  }

  Layout run() {
    for (std::size_t li = 0; li < scene_.layers.size(); ++li) {
      const Layer& layer = scene_.layers[li];
      for (const Item& item : layer.items) {
        layer_ = li;
        space_ = layer.space;
        item_ = &item;
        s_ = &style_.role(item.role);
        std::visit(*this, item.shape);
      }
    }
    place();
    return std::move(out_);
  }

  // Pass-through geometry.
  template <class S>
  void keep(const S& s) {
    out_.layers[layer_].items.push_back(LaidItem{s, item_->role, item_->obstacle});
  }
  void operator()(const Polyline& s) { keep(s); }
  void operator()(const Polygon& s) { keep(s); }
  void operator()(const Circle& s) { keep(s); }
  void operator()(const Arc& s) { keep(s); }
  void operator()(const Hatch& s) { keep(s); }

  void operator()(const Text& t) {
    if (t.text.empty()) return;
    const Block b =
        make_block(t.text, t.halign, t.valign, t.size_pt.value_or(s_->font_size_pt), s_->font);
    const Pose pose{to_paper(t.anchor), t.rotation};
    if (!t.movable || b.empty()) {
      emit_block(out_.layers[layer_], b, pose, item_->role);
      return;
    }
    Pending p{b, item_->role, layer_, ensure(kDimensionsLayer), {}, std::nullopt};
    around(p.candidates, b, pose, to_paper(t.target.value_or(t.anchor)));
    pending_.push_back(std::move(p));
  }

  void operator()(const Dimension& d) {
    Vec2 a = to_paper(d.a), b = to_paper(d.b);
    const double len = (b - a).norm();
    if (!(len > 0)) return;
    const Vec2 u = (b - a) / len, left(-u.y(), u.x());
    if (d.offset_mm != 0) {
      const double sign = d.offset_mm > 0 ? 1 : -1;
      const double gap = 1.0, over = 1.5;
      const Vec2 da = a + d.offset_mm * left, db = b + d.offset_mm * left;
      if (std::abs(d.offset_mm) > gap) {
        line({a + sign * gap * left, da + sign * over * left}, true);
        line({b + sign * gap * left, db + sign * over * left}, true);
      }
      a = da;
      b = db;
    }
    const double arrow = s_->arrow_mm;
    if (len >= 2.5 * arrow) {  // arrows inside, tips on the points
      line({a + 0.5 * arrow * u, b - 0.5 * arrow * u}, false);
      fill(arrowhead(a, -u, arrow));
      fill(arrowhead(b, u, arrow));
    } else {  // too short: arrows outside pointing in, with short leaders
      line({a - 2 * arrow * u, b + 2 * arrow * u}, false);
      fill(arrowhead(a, u, arrow));
      fill(arrowhead(b, -u, arrow));
    }
    if (d.movable) {
      label_along(d.label, a, b, 0.5);
    } else {
      label_fixed(d.label, a, b);
    }
  }

  void operator()(const RadialDimension& d) {
    const Vec2 c = to_paper(d.centre);
    const double r = length(d.radius);
    const double arrow = s_->arrow_mm;
    if (d.label.empty() || !(d.angle_range > 0)) {
      radial_lines(c, r, d.angle, layer_, item_->obstacle);
      if (!d.label.empty()) {
        const Vec2 tip = c + r * geom::unit(d.angle);
        label_along(d.label, c, tip, 2.0 / 3.0, arrow + 0.5, true);
      }
      return;
    }
    // The leader turns with its label: candidates at angles away from the preferred one in
    // steps of about 1 mm at the arrow tip, along the leader first (any angle), then beyond it.
    ensure(kLabelsLayer);
    const Block b = make_block(d.label, HAlign::left, VAlign::baseline, s_->font_size_pt, s_->font);
    Pending p{b, item_->role, ensure(kLabelsLayer), ensure(kDimensionsLayer), {}, std::nullopt};
    p.radial = Radial{c, r, arrow, layer_, item_->obstacle};
    const double step = std::max(1.0 / std::max(r, 1.0), geom::rad(0.25));
    std::vector<double> angles{d.angle};
    for (int k = 1; k * step <= d.angle_range + 1e-12; ++k) {
      angles.push_back(d.angle + k * step);
      angles.push_back(d.angle - k * step);
    }
    const double half = 0.5 * s_->line_width_mm;
    for (int pass = 0; pass < 3; ++pass)
      for (double ang : angles) {
        const Vec2 tip = c + r * geom::unit(ang);
        const std::size_t first = p.candidates.size();
        if (pass == 0) {
          const Vec2 end = tip - (arrow + 0.5) * geom::unit(ang);
          if (r > arrow + 0.5) along(p.candidates, b, c, end, 2.0 / 3.0, half, 0.25 * r);
        } else if (pass == 1) {
          beyond(p.candidates, b, c, tip, half);
        } else {
          landing(p.candidates, b, c, tip, half);
        }
        for (std::size_t i = first; i < p.candidates.size(); ++i) p.candidates[i].angle = ang;
      }
    if (p.candidates.empty()) {
      radial_lines(c, r, d.angle, layer_, item_->obstacle);
      p.radial.reset();
      p.candidates.push_back(
          {Pose{c + 0.5 * r * geom::unit(d.angle), readable(geom::unit(d.angle))},
           {},
           false,
           d.angle});
    }
    pending_.push_back(std::move(p));
  }

 private:
  /// A radial dimension's leader and arrowhead (paper mm) on output layer `layer`.
  void radial_lines(const Vec2& c, double r, double angle, std::size_t layer, bool obstacle) {
    const Vec2 u = geom::unit(angle), tip = c + r * u;
    out_.layers[layer].items.push_back(LaidItem{
        PaperStroke{{c, tip - 0.5 * s_->arrow_mm * u}, false, false}, item_->role, obstacle});
    out_.layers[layer].items.push_back(
        LaidItem{PaperFill{arrowhead(tip, u, s_->arrow_mm), false}, item_->role, obstacle});
  }

  Vec2 to_paper(const Vec2& p) const { return space_ == Space::world ? placement_.to_paper(p) : p; }
  double length(double l) const { return space_ == Space::world ? placement_.to_paper(l) : l; }

  void line(std::vector<Vec2> pts, bool solid) {
    out_.layers[layer_].items.push_back(
        LaidItem{PaperStroke{std::move(pts), false, solid}, item_->role, item_->obstacle});
  }
  void fill(Ring ring) {
    out_.layers[layer_].items.push_back(
        LaidItem{PaperFill{std::move(ring), false}, item_->role, item_->obstacle});
  }

  /// The index of the output layer `name`, appended (in the current item's space) if absent.
  std::size_t ensure(const char* name) {
    for (std::size_t i = 0; i < out_.layers.size(); ++i)
      if (out_.layers[i].name == name) return i;
    out_.layers.push_back(LaidLayer{name, space_, {}});
    return out_.layers.size() - 1;
  }

  /// A dimension label's text, shaped and waiting for its candidates (none for empty text).
  std::optional<Pending> dimension_label(const std::string& text) {
    const std::size_t labels = ensure(kLabelsLayer);
    if (text.empty()) return std::nullopt;
    const Block b = make_block(text, HAlign::left, VAlign::baseline, s_->font_size_pt, s_->font);
    if (b.empty()) return std::nullopt;
    return Pending{b, item_->role, labels, ensure(kDimensionsLayer), {}, std::nullopt};
  }

  /// A dimension label centred on from -> to and above it as the text reads: where its builder
  /// put it.
  void label_fixed(const std::string& text, const Vec2& from, const Vec2& to) {
    std::optional<Pending> pending = dimension_label(text);
    if (!pending) return;
    Pending& p = *pending;
    const Block& b = p.block;
    const Vec2 d = to - from;
    if (!(d.norm() > 0)) return;
    const double rot = readable(d);
    const Vec2 up = rotate(Vec2(0, 1), rot);
    const double clear = kLabelClearanceMm + 0.5 * s_->line_width_mm + 0.1;
    const double cx = 0.5 * (b.bounds.x0 + b.bounds.x1);
    const Vec2 mid = 0.5 * (from + to);
    p.candidates.push_back(
        {Pose{mid + (clear - b.bounds.y0) * up - rotate(Vec2(cx, 0), rot), rot}, {}, false});
    pending_.push_back(std::move(p));
  }

  /// A dimension label along from -> to, movable along the line and beyond `to`.
  void label_along(const std::string& text, const Vec2& from, const Vec2& to, double preferred,
                   double end_clear = 0.5, bool radial = false) {
    std::optional<Pending> pending = dimension_label(text);
    if (!pending) return;
    Pending& p = *pending;
    const Block& b = p.block;
    const Vec2 d = to - from;
    const double len = d.norm();
    const Vec2 end = len > end_clear ? to - end_clear * d / len : to;
    // Radii: keep clear of the centre's clutter (the inner quarter).
    along(p.candidates, b, from, end, preferred, 0.5 * s_->line_width_mm, radial ? 0.25 * len : 0);
    beyond(p.candidates, b, from, to, 0.5 * s_->line_width_mm, radial ? 40 : 12);
    if (!radial) beyond(p.candidates, b, to, from, 0.5 * s_->line_width_mm, 12);
    if (p.candidates.empty())  // too short for anything: centred on the line, as it is
      p.candidates.push_back({Pose{0.5 * (from + to), readable(d)}, {}, false});
    pending_.push_back(std::move(p));
  }

  void place() {
    if (pending_.empty()) return;
    const double dark = 0.7, faint = 0.97;
    Grid blocked(
        detail::rasterize_ink(out_.layers, style_, page_, placement_, kPlacerPxPerMm, dark),
        page_.height_mm());
    blocked.dilate(kLabelClearanceMm);
    blocked.block_outside(page_.drawable());
    std::vector<LaidLayer> keep_visible;
    for (const LaidLayer& l : out_.layers) {
      LaidLayer k{l.name, l.space, {}};
      for (const LaidItem& it : l.items)
        if (it.obstacle && !halo_may_cover(it.role)) k.items.push_back(it);
      keep_visible.push_back(std::move(k));
    }
    const Grid protect(
        detail::rasterize_ink(keep_visible, style_, page_, placement_, kPlacerPxPerMm, faint),
        page_.height_mm());

    Grid placed = protect;  // ink of the labels placed so far (dilated), for leaders' lines
    placed.clear();
    Grid outside = placed;  // beyond the drawable area: no leader reaches the frame or margins
    outside.block_outside(page_.drawable());
    outside.dilate(kLabelClearanceMm);
    for (const Pending& p : pending_) {
      const auto radial_crosses = [&](const Candidate& c) {
        if (!p.radial) return false;
        const Vec2 tip = p.radial->centre + p.radial->radius * geom::unit(c.angle);
        const auto [r, pose] = Grid::segment(p.radial->centre, tip, 0.2);
        return placed.covered(r, pose) > 0;
      };
      const auto cost = [&](const Candidate& c) {
        int n = 0;
        for (const Rect& r : p.block.ink) n += blocked.covered(r, c.pose);
        // A turning leader may not run through labels placed before.
        if (radial_crosses(c)) n += 100000;
        return n;
      };
      // A leader may cross some line work (it is a line itself), but never a label placed before
      // or the edge of the drawing area.
      const auto leader_cost = [&](const Candidate& c) {
        int n = 0;
        for (const auto& pl : c.leaders)
          for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
            const auto [r, pose] = Grid::segment(pl[i], pl[i + 1], 0.1);
            n += blocked.covered(r, pose);
            const auto [wide, wide_pose] = Grid::segment(pl[i], pl[i + 1], kLabelGapMm);
            if (placed.covered(wide, wide_pose) > 0 || outside.covered(wide, wide_pose) > 0)
              return 100000;
          }
        return n;
      };
      const Candidate* chosen = nullptr;
      LabelFit fit = LabelFit::clear;
      int covered = 0;
      // 1. The first free candidate (preference order), leaders allowed only if their own line
      // is mostly clear too.
      for (const Candidate& c : p.candidates) {
        if (cost(c) != 0) continue;
        if (c.is_leader && leader_cost(c) > 40) continue;
        chosen = &c;
        fit = c.is_leader ? LabelFit::leader : LabelFit::clear;
        break;
      }
      bool halo = false;
      if (!chosen) {
        // 2. The least-covered candidate whose halo hides no protected ink; else 3. the least
        // covered one, without a halo.
        const Candidate* best_halo = nullptr;
        const Candidate* best = nullptr;
        int best_halo_cost = 0, best_cost = 0;
        for (const Candidate& c : p.candidates) {
          // A leader into a label or out of the drawing area only as a last resort.
          const int k = cost(c) + (leader_cost(c) >= 100000 ? 100000 : 0);
          if (!best || k < best_cost) best = &c, best_cost = k;
          if (best_halo && k >= best_halo_cost) continue;
          if (protect.covered(p.block.bounds, c.pose) == 0 &&
              halo_clear(protect, p.block.bounds, c.pose))
            best_halo = &c, best_halo_cost = k;
        }
        if (best_halo) {
          chosen = best_halo, halo = true, fit = LabelFit::halo, covered = best_halo_cost;
        } else {
          chosen = best, fit = LabelFit::overlapping, covered = best_cost;
        }
      }
      if (p.radial) {
        s_ = &style_.role(p.role);
        item_role_ = p.role;
        radial_lines_for(*p.radial, chosen->angle);
        const Vec2 tip = p.radial->centre + p.radial->radius * geom::unit(chosen->angle);
        const auto [r, pose] = Grid::segment(p.radial->centre, tip, kLabelClearanceMm);
        blocked.mark(r, pose);
      }
      LaidLayer& labels = out_.layers[p.label_layer];
      if (halo)
        labels.items.push_back(LaidItem{
            PaperFill{rect_ring(p.block.bounds, chosen->pose, kHaloPadMm), true}, p.role, false});
      emit_block(labels, p.block, chosen->pose, p.role);
      for (const auto& pl : chosen->leaders) {
        out_.layers[p.leader_layer].items.push_back(
            LaidItem{PaperStroke{pl, false, true}, p.role, true});
        for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
          const auto [r, pose] = Grid::segment(pl[i], pl[i + 1], kLabelClearanceMm);
          blocked.mark(r, pose);
        }
      }
      // Later labels keep off this one.
      const double pad = kLabelGapMm + kLabelClearanceMm;
      for (const Rect& r : p.block.ink) {
        blocked.mark(Rect{r.x0 - pad, r.y0 - pad, r.x1 + pad, r.y1 + pad}, chosen->pose);
        placed.mark(Rect{r.x0 - 0.3, r.y0 - 0.3, r.x1 + 0.3, r.y1 + 0.3}, chosen->pose);
      }
      std::string text;
      for (const auto& l : p.block.lines) text += (text.empty() ? "" : "\n") + l.text;
      out_.labels.push_back(LabelReport{text, fit, covered});
      if (std::getenv("OFFTRACK_DEBUG_LABELS"))
        std::fprintf(stderr, "label '%s': %s, %d cells covered, %zu candidates\n", text.c_str(),
                     fit == LabelFit::clear    ? "clear"
                     : fit == LabelFit::leader ? "leader"
                     : fit == LabelFit::halo   ? "halo"
                                               : "overlapping",
                     covered, p.candidates.size());
    }
  }

  void radial_lines_for(const Radial& rd, double angle) {
    const Vec2 u = geom::unit(angle), tip = rd.centre + rd.radius * u;
    out_.layers[rd.layer].items.push_back(LaidItem{
        PaperStroke{{rd.centre, tip - 0.5 * rd.arrow * u}, false, false}, item_role_, rd.obstacle});
    out_.layers[rd.layer].items.push_back(
        LaidItem{PaperFill{arrowhead(tip, u, rd.arrow), false}, item_role_, rd.obstacle});
  }

  static bool halo_clear(const Grid& protect, const Rect& bounds, const Pose& pose) {
    const Rect r{bounds.x0 - kHaloPadMm, bounds.y0 - kHaloPadMm, bounds.x1 + kHaloPadMm,
                 bounds.y1 + kHaloPadMm};
    return protect.covered(r, pose) == 0;
  }

  const Scene& scene_;
  const Style& style_;
  const PageSetup& page_;
  const Placement& placement_;
  Layout out_;
  std::vector<Pending> pending_;
  std::size_t layer_ = 0;
  Space space_ = Space::world;
  const Item* item_ = nullptr;
  const RoleStyle* s_ = nullptr;
  std::string item_role_;
};

}  // namespace

Layout lay_out(const Scene& scene, const Style& style, const PageSetup& page,
               const Placement& placement) {
  return Builder(scene, style, page, placement).run();
}

std::vector<std::string> layer_names(const Layout& layout) {
  std::vector<std::string> out;
  for (const LaidLayer& l : layout.layers) out.push_back(l.name);
  return out;
}

std::vector<std::string> split_layer_list(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string name = list.substr(start, comma - start);
    while (!name.empty() && name.front() == ' ') name.erase(name.begin());
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (!name.empty()) out.push_back(name);
    start = comma + 1;
  }
  return out;
}

void select_layers(Layout& layout, const LayerSelection& selection, const std::string& key) {
  if (selection.empty()) return;
  const std::vector<std::string> names = layer_names(layout);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  for (const auto* list : {&selection.only, &selection.hide})
    for (const std::string& n : *list)
      if (std::find(names.begin(), names.end(), n) == names.end())
        throw InputError({}, key, fmt::format("no layer named '{}' on this drawing", n),
                         "layers: " + known + " (see --list-layers)");
  std::vector<LaidLayer> kept;
  for (LaidLayer& l : layout.layers) {
    const bool listed =
        std::find(selection.only.begin(), selection.only.end(), l.name) != selection.only.end();
    const bool hidden =
        std::find(selection.hide.begin(), selection.hide.end(), l.name) != selection.hide.end();
    if ((selection.only.empty() || listed) && !hidden) kept.push_back(std::move(l));
  }
  layout.layers = std::move(kept);
}

}  // namespace offtrack::render

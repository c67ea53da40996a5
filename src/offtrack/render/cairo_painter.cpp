// Drawing laid-out layers with Cairo. See cairo_painter.hpp.
//
// Coordinates: scene points are mapped to paper mm (bottom-left origin, y up) by the Placement (or
// taken as they are on paper layers), then to Cairo user space (mm, top-left origin, y down) by
// flipping y. Cairo's CTM only scales mm to device units, uniformly, so line widths and dashes can
// be given in mm and text sizes in mm (pt x 25.4/72).
#include "offtrack/render/cairo_painter.hpp"

#include <cairo-ft.h>
#include <fmt/format.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "offtrack/render/far_arc.hpp"
#include "offtrack/render/math_text.hpp"
#include "offtrack/render/text_metrics.hpp"

namespace offtrack::render::detail {

namespace {

// ---- RAII -------------------------------------------------------------------------------------

struct FontFaceDeleter {
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
};
struct FtLibraryDeleter {
  void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
using CairoFontFace = std::unique_ptr<cairo_font_face_t, FontFaceDeleter>;
using FtLibrary = std::unique_ptr<std::remove_pointer_t<FT_Library>, FtLibraryDeleter>;

/// cairo_save / cairo_restore for a scope.
class Saved {
 public:
  explicit Saved(cairo_t* cr) : cr_(cr) { cairo_save(cr_); }
  ~Saved() { cairo_restore(cr_); }
  Saved(const Saved&) = delete;
  Saved& operator=(const Saved&) = delete;

 private:
  cairo_t* cr_;
};

// ---- fonts ------------------------------------------------------------------------------------

const cairo_user_data_key_t ft_face_key{};

/// The DejaVu faces (text_metrics.hpp font_file), loaded once per process from their files. The
/// FT_Face of each is owned by its cairo font face (released with it, through user data), as
/// cairo-ft requires; the FT_Library outlives both because it is declared first.
class Fonts {
 public:
  Fonts() {
    FT_Library lib = nullptr;
    if (FT_Init_FreeType(&lib) != 0) throw std::runtime_error("FreeType: cannot initialise");
    library_.reset(lib);
    for (FontFace f : {FontFace::regular, FontFace::bold, FontFace::mono, FontFace::serif,
                       FontFace::serif_italic})
      faces_[static_cast<std::size_t>(f)] = load(font_file(f));
  }

  cairo_font_face_t* face(FontFace f) const { return faces_[static_cast<std::size_t>(f)].get(); }

 private:
  CairoFontFace load(const char* file) {
    // Appended in place: `std::string(dir) + "/" + file` trips GCC 12's -Warray-bounds (a
    // false positive once fonts() is inlined into the glyph painter).
    std::string path = OFFTRACK_FONT_DIR;
    path.append("/").append(file);
    FT_Face ft = nullptr;
    if (FT_New_Face(library_.get(), path.c_str(), 0, &ft) != 0)
      throw std::runtime_error(fmt::format(
          "cannot load font {} (install fonts-dejavu-core and fonts-dejavu-extra)", path));
    CairoFontFace face(cairo_ft_font_face_create_for_ft_face(ft, FT_LOAD_NO_HINTING));
    const cairo_status_t st = cairo_font_face_set_user_data(
        face.get(), &ft_face_key, ft, [](void* p) { FT_Done_Face(static_cast<FT_Face>(p)); });
    if (st != CAIRO_STATUS_SUCCESS) {
      FT_Done_Face(ft);
      check(st, "font face");
    }
    check(cairo_font_face_status(face.get()), "font face");
    return face;
  }

  FtLibrary library_;
  std::array<CairoFontFace, 5> faces_;
};

const Fonts& fonts() {
  static const Fonts f;
  return f;
}

// ---- drawing ----------------------------------------------------------------------------------

struct Frame {
  double page_height_mm;
  const Placement* placement;
  Space space;

  /// Layer point -> Cairo user space (mm, y down).
  Vec2 map(const Vec2& p) const {
    const Vec2 q = space == Space::world ? placement->to_paper(p) : p;
    return {q.x(), page_height_mm - q.y()};
  }
  /// Layer length -> mm.
  double length(double l) const { return space == Space::world ? placement->to_paper(l) : l; }
};

void set_line(cairo_t* cr, const RoleStyle& s) {
  set_colour(cr, s.stroke);
  cairo_set_line_width(cr, s.line_width_mm);
  cairo_set_dash(cr, s.dash_mm.data(), static_cast<int>(s.dash_mm.size()), 0);
  cairo_set_line_cap(cr, s.dash_mm.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

void stroke(cairo_t* cr, const RoleStyle& s) {
  if (!s.stroke.visible()) {
    cairo_new_path(cr);
    return;
  }
  set_line(cr, s);
  cairo_stroke(cr);
}

void rings_path(cairo_t* cr, const Frame& f, const std::vector<Ring>& rings) {
  cairo_new_path(cr);
  for (const Ring& r : rings) {
    if (r.size() < 2) continue;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 p = f.map(r[i]);
      if (i == 0)
        cairo_move_to(cr, p.x(), p.y());
      else
        cairo_line_to(cr, p.x(), p.y());
    }
    cairo_close_path(cr);
  }
}

void set_rule(cairo_t* cr, FillRule rule) {
  cairo_set_fill_rule(
      cr, rule == FillRule::even_odd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
}

/// Parallel lines over the current clip: `angle` radians CCW on paper, `spacing` mm, phased to
/// the page origin. `box` bounds the clip in Cairo user space.
void hatch_lines(cairo_t* cr, double page_height, double angle, double spacing, double x0,
                 double y0, double x1, double y1) {
  // Paper (y up) direction d and normal n; in Cairo space y is negated.
  const Vec2 d(std::cos(angle), std::sin(angle));
  const Vec2 n(-d.y(), d.x());
  double tmin = INFINITY, tmax = -INFINITY, umin = INFINITY, umax = -INFINITY;
  for (const Vec2& c : {Vec2(x0, y0), Vec2(x1, y0), Vec2(x0, y1), Vec2(x1, y1)}) {
    const Vec2 p(c.x(), page_height - c.y());  // back to paper coordinates
    tmin = std::min(tmin, p.dot(n));
    tmax = std::max(tmax, p.dot(n));
    umin = std::min(umin, p.dot(d));
    umax = std::max(umax, p.dot(d));
  }
  const double k0 = std::ceil(tmin / spacing), k1 = std::floor(tmax / spacing);
  if (k1 - k0 > 200000) throw std::invalid_argument("hatch too dense (more than 200000 lines)");
  cairo_new_path(cr);
  // Counted, not `++k` on a double: from 2^53 on that would not advance (an extent of 1e300 mm).
  if (!(k1 >= k0)) return;  // no line crosses (or extents at infinity)
  const auto lines = static_cast<long long>(k1 - k0);
  for (long long i = 0; i <= lines; ++i) {
    const double k = k0 + static_cast<double>(i);
    const Vec2 a = k * spacing * n + umin * d, b = k * spacing * n + umax * d;
    cairo_move_to(cr, a.x(), page_height - a.y());
    cairo_line_to(cr, b.x(), page_height - b.y());
  }
}

void hatch(cairo_t* cr, const Frame& f, const std::vector<Ring>& rings, FillRule rule, double angle,
           double spacing, const RoleStyle& s) {
  if (!s.stroke.visible()) return;
  Saved saved(cr);
  rings_path(cr, f, rings);
  set_rule(cr, rule);
  double x0, y0, x1, y1;
  cairo_path_extents(cr, &x0, &y0, &x1, &y1);
  cairo_clip(cr);
  hatch_lines(cr, f.page_height_mm, angle, spacing, x0, y0, x1, y1);
  stroke(cr, s);
}

/// Fill (role fill), hatch (role hatch), stroke: the common treatment of closed shapes. The path
/// is (re)built by `build`.
template <class Build>
void closed_shape(cairo_t* cr, const Frame& f, const RoleStyle& s, FillRule rule, Build build,
                  const std::vector<Ring>* rings) {
  if (s.fill) {
    build();
    set_rule(cr, rule);
    set_colour(cr, *s.fill);
    cairo_fill(cr);
  }
  if (s.hatch && rings) hatch(cr, f, *rings, rule, s.hatch->angle, s.hatch->spacing_mm, s);
  build();
  stroke(cr, s);
}

class CairoPainter {
 public:
  CairoPainter(cairo_t* cr, const Style& style, const Frame& f, Rgba paper_colour, bool solid,
               const std::optional<UserBox>& view)
      : cr_(cr), style_(style), f_(f), paper_colour_(paper_colour), solid_(solid), view_(view) {}

  void draw(const LaidItem& item) {
    s_ = &style_.role(item.role);
    if (solid_) {
      RoleStyle solid = *s_;
      solid.dash_mm.clear();
      s_ = &solid;
      std::visit(*this, item.shape);
      s_ = nullptr;
      return;
    }
    std::visit(*this, item.shape);
  }

  void operator()(const Polyline& p) {
    if (p.points.size() < 2) return;
    cairo_new_path(cr_);
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const Vec2 q = f_.map(p.points[i]);
      if (i == 0)
        cairo_move_to(cr_, q.x(), q.y());
      else
        cairo_line_to(cr_, q.x(), q.y());
    }
    if (p.closed) cairo_close_path(cr_);
    stroke(cr_, *s_);
  }

  void operator()(const Polygon& p) {
    closed_shape(
        cr_, f_, *s_, p.rule, [&] { rings_path(cr_, f_, p.rings); }, &p.rings);
  }

  void operator()(const Circle& c) {
    const Vec2 q = f_.map(c.centre);
    const double r = f_.length(c.radius);
    if (const View v = view(); r > far_radius_factor * v.half_diagonal) return far_circle(q, r, v);
    const auto build = [&] {
      cairo_new_path(cr_);
      cairo_arc(cr_, q.x(), q.y(), r, 0, 2 * geom::pi);
      cairo_close_path(cr_);
    };
    if (s_->hatch) {
      // Hatching clips to a polygon; a 0.01 mm chord error is invisible at any scale.
      const int n = circle_polygon_sides(r, 0.01);
      std::vector<Ring> ring(1);
      for (int i = 0; i < n; ++i)
        ring[0].push_back(c.centre + c.radius * geom::unit(2 * geom::pi * i / n));
      closed_shape(cr_, f_, *s_, FillRule::nonzero, build, &ring);
    } else {
      closed_shape(cr_, f_, *s_, FillRule::nonzero, build, nullptr);
    }
  }

  void operator()(const Arc& a) {
    const Vec2 q = f_.map(a.centre);
    const double r = f_.length(a.radius);
    const bool full = std::abs(a.end - a.start) >= 2 * geom::pi;
    cairo_new_path(cr_);
    if (const View v = view(); r > far_radius_factor * v.half_diagonal) {
      // far_arc.hpp: Cairo's arc would not finish; the part that can show, as a polyline.
      // Cairo's angles are the paper's negated (y down), as for cairo_arc below.
      const double t0 = full ? 0.0 : -a.start, t1 = full ? 2 * geom::pi : -a.end;
      for (const Ring& piece : far_arc_pieces(q, r, t0, t1, v.disc, far_arc_sagitta_mm))
        path(piece, false);
    } else if (full) {
      cairo_arc(cr_, q.x(), q.y(), r, 0, 2 * geom::pi);
      cairo_close_path(cr_);
    } else if (a.end >= a.start) {  // CCW on paper = decreasing angle in y-down Cairo space
      cairo_arc_negative(cr_, q.x(), q.y(), r, -a.start, -a.end);
    } else {
      cairo_arc(cr_, q.x(), q.y(), r, -a.start, -a.end);
    }
    stroke(cr_, *s_);
  }

  void operator()(const PaperStroke& p) {
    if (p.points.size() < 2) return;
    cairo_new_path(cr_);
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const Vec2 q = paper(p.points[i]);
      if (i == 0)
        cairo_move_to(cr_, q.x(), q.y());
      else
        cairo_line_to(cr_, q.x(), q.y());
    }
    if (p.closed) cairo_close_path(cr_);
    if (p.solid || solid_) {
      if (!s_->stroke.visible()) return cairo_new_path(cr_);
      set_line(cr_, *s_);
      cairo_set_dash(cr_, nullptr, 0, 0);
      cairo_stroke(cr_);
    } else {
      stroke(cr_, *s_);
    }
  }

  void operator()(const PaperFill& p) {
    const Rgba colour = p.halo ? paper_colour_ : s_->stroke;
    if (!colour.visible() || p.ring.size() < 3) return;
    cairo_new_path(cr_);
    for (std::size_t i = 0; i < p.ring.size(); ++i) {
      const Vec2 q = paper(p.ring[i]);
      if (i == 0)
        cairo_move_to(cr_, q.x(), q.y());
      else
        cairo_line_to(cr_, q.x(), q.y());
    }
    cairo_close_path(cr_);
    set_colour(cr_, colour);
    cairo_fill(cr_);
  }

  void operator()(const GlyphRun& g) {
    if (g.glyphs.empty() || !s_->text_colour.visible()) return;
    // A world point beyond 1.8e305 m at 1:1 maps past 1.8e308 mm, to infinity: that text lies
    // beyond every page, and translating to it would leave Cairo in an error state (a singular
    // matrix) that fails the whole drawing (fuzzing: fuzz/regressions/render/text-at-infinity).
    if (!(std::isfinite(g.origin.x()) && std::isfinite(g.origin.y()))) return;
    Saved saved(cr_);
    const Vec2 o = paper(g.origin);
    cairo_translate(cr_, o.x(), o.y());
    cairo_rotate(cr_, -g.rotation);
    set_colour(cr_, s_->text_colour);
    // One show per stretch of glyphs in the same face, size and baseline (marked-up text has
    // several); one cluster per character (the layout shapes one glyph per code point), so PDF
    // and SVG keep the text searchable and copyable.
    for (std::size_t i = 0; i < g.glyphs.size();) {
      const RunGlyph& first = g.glyphs[i];
      std::size_t j = i + 1;
      while (j < g.glyphs.size() && g.glyphs[j].font == first.font &&
             g.glyphs[j].size_mm == first.size_mm && g.glyphs[j].dy == first.dy)
        ++j;
      cairo_set_font_face(cr_, fonts().face(first.font));
      cairo_set_font_size(cr_, first.size_mm);
      const double y = first.dy == 0 ? 0.0 : -first.dy;
      std::vector<cairo_glyph_t> glyphs;
      std::vector<cairo_text_cluster_t> clusters;
      std::string text;
      glyphs.reserve(j - i);
      for (std::size_t k = i; k < j; ++k) {
        glyphs.push_back(cairo_glyph_t{g.glyphs[k].index, g.glyphs[k].x, y});
        const std::size_t before = text.size();
        append_utf8(text, g.glyphs[k].cp);
        clusters.push_back(cairo_text_cluster_t{static_cast<int>(text.size() - before), 1});
      }
      cairo_show_text_glyphs(cr_, text.data(), static_cast<int>(text.size()), glyphs.data(),
                             static_cast<int>(glyphs.size()), clusters.data(),
                             static_cast<int>(clusters.size()), cairo_text_cluster_flags_t{});
      i = j;
    }
    cairo_new_path(cr_);
  }

  // Not in a layout (resolved by lay_out()).
  void operator()(const Text&) {}
  void operator()(const Dimension&) {}
  void operator()(const RadialDimension&) {}

  void operator()(const Hatch& h) { hatch(cr_, f_, h.rings, h.rule, h.angle, h.spacing_mm, *s_); }

 private:
  /// Paper mm -> Cairo user space (and back: the flip is its own inverse).
  Vec2 paper(const Vec2& p) const { return {p.x(), f_.page_height_mm - p.y()}; }

  /// What far_arc.hpp needs of the page (the clip's extents, Cairo user space): its half-diagonal
  /// (the far-radius threshold) and the disc that holds all ink that can show, the page grown by
  /// the line width (a line wider than the page counts as wide as the page) and 1 mm.
  struct View {
    double half_diagonal;
    ViewDisc disc;
  };
  View view() const {
    double x0, y0, x1, y1;
    if (view_)
      x0 = view_->x0, y0 = view_->y0, x1 = view_->x1, y1 = view_->y1;
    else
      cairo_clip_extents(cr_, &x0, &y0, &x1, &y1);
    const double half = 0.5 * std::hypot(x1 - x0, y1 - y0);
    return {
        half,
        {Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1)), half + std::min(s_->line_width_mm, 2 * half) + 1}};
  }

  /// A path through `points` (Cairo user space).
  void path(const Ring& points, bool closed) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i == 0)
        cairo_move_to(cr_, points[i].x(), points[i].y());
      else
        cairo_line_to(cr_, points[i].x(), points[i].y());
    }
    if (closed) cairo_close_path(cr_);
  }

  /// A circle of far radius (far_arc.hpp) at `q`, radius `r` (Cairo user space, mm): filled and
  /// hatched over its inside within the view (all of the view when it holds the view), its
  /// outline stroked where it passes the view; the treatment of closed_shape().
  void far_circle(const Vec2& q, double r, const View& v) {
    const FarDisc disc = far_disc(q, r, v.disc, far_arc_sagitta_mm);
    if (disc.cover == FarDisc::Cover::none) return;
    std::vector<Ring> inside(1);  // paper mm, for hatch() through a paper-space frame
    if (disc.cover == FarDisc::Cover::all) {
      const Vec2 o = v.disc.centre, e(v.disc.reach, v.disc.reach);
      inside[0] = {o - e, Vec2(o.x() + e.x(), o.y() - e.y()), o + e,
                   Vec2(o.x() - e.x(), o.y() + e.y())};
    } else {
      inside[0] = disc.interior;
    }
    for (Vec2& p : inside[0]) p = paper(p);
    const Frame on_paper{f_.page_height_mm, f_.placement, Space::paper};
    if (s_->fill) {
      rings_path(cr_, on_paper, inside);
      set_rule(cr_, FillRule::nonzero);
      set_colour(cr_, *s_->fill);
      cairo_fill(cr_);
    }
    if (s_->hatch)
      hatch(cr_, on_paper, inside, FillRule::nonzero, s_->hatch->angle, s_->hatch->spacing_mm, *s_);
    if (disc.cover == FarDisc::Cover::part) {
      cairo_new_path(cr_);
      path(disc.outline, false);
      stroke(cr_, *s_);
    }
  }

  cairo_t* cr_;
  const Style& style_;
  Frame f_;
  Rgba paper_colour_;
  bool solid_;
  std::optional<UserBox> view_;
  const RoleStyle* s_ = nullptr;
};

}  // namespace

void set_colour(cairo_t* cr, const Rgba& c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo: {}: {}", what, cairo_status_to_string(status)));
}
Rgba paper_colour(const Style& style) {
  return style.background ? Rgba{style.background->r, style.background->g, style.background->b, 255}
                          : Rgba{255, 255, 255, 255};
}

FontOptions font_options() {
  FontOptions o(cairo_font_options_create());
  cairo_font_options_set_hint_style(o.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(o.get(), CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(o.get(), CAIRO_ANTIALIAS_GRAY);
  return o;
}
void paint_layers(cairo_t* cr, std::span<const LaidLayer> layers, const Style& style,
                  double page_height_mm, const Placement& placement, Paint what,
                  const std::optional<UserBox>& view) {
  const Rgba paper = paper_colour(style);
  const bool ink = what == Paint::ink;
  for (const LaidLayer& layer : layers) {
    CairoPainter painter(cr, style, Frame{page_height_mm, &placement, layer.space}, paper, ink,
                         view);
    for (const LaidItem& item : layer.items)
      if (!ink || item.obstacle) painter.draw(item);
  }
}

}  // namespace offtrack::render::detail

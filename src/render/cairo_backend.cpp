// The Cairo adapter. Everything Cairo- or FreeType-shaped stays in this file.
//
// Coordinates: scene points are mapped to paper mm (bottom-left origin, y up) by the Placement (or
// taken as they are on paper layers), then to Cairo user space (mm, top-left origin, y down) by
// flipping y. Cairo's CTM only scales mm to device units, uniformly, so line widths and dashes can
// be given in mm and text sizes in mm (pt x 25.4/72).
#include "render/cairo_backend.hpp"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace offtrack::render::detail {

namespace {

constexpr double pt_per_mm = 1 / mm_per_pt;

// ---- RAII -------------------------------------------------------------------------------------

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct FontFaceDeleter {
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
};
struct FontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
struct FtLibraryDeleter {
  void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;
using CairoFontFace = std::unique_ptr<cairo_font_face_t, FontFaceDeleter>;
using FontOptions = std::unique_ptr<cairo_font_options_t, FontOptionsDeleter>;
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

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo: {}: {}", what, cairo_status_to_string(status)));
}

// ---- fonts ------------------------------------------------------------------------------------

const cairo_user_data_key_t ft_face_key{};

/// The three DejaVu faces, loaded once per process from their files. The FT_Face of each is owned
/// by its cairo font face (released with it, through user data), as cairo-ft requires; the
/// FT_Library outlives both because it is declared first.
class Fonts {
 public:
  Fonts() {
    FT_Library lib = nullptr;
    if (FT_Init_FreeType(&lib) != 0) throw std::runtime_error("FreeType: cannot initialise");
    library_.reset(lib);
    const std::array<const char*, 3> files = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf",
                                              "DejaVuSansMono.ttf"};
    for (std::size_t i = 0; i < files.size(); ++i) faces_[i] = load(files[i]);
  }

  cairo_font_face_t* face(FontFace f) const { return faces_[static_cast<std::size_t>(f)].get(); }

 private:
  CairoFontFace load(const char* file) {
    const std::string path = std::string(OFFTRACK_FONT_DIR) + "/" + file;
    FT_Face ft = nullptr;
    if (FT_New_Face(library_.get(), path.c_str(), 0, &ft) != 0)
      throw std::runtime_error(
          fmt::format("cannot load font {} (install fonts-dejavu-core)", path));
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
  std::array<CairoFontFace, 3> faces_;
};

const Fonts& fonts() {
  static const Fonts f;
  return f;
}

// ---- output streams ---------------------------------------------------------------------------

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/// "YYYY-MM-DDThh:mm:ssZ" for `epoch` (seconds since 1970-01-01T00:00:00Z, >= 0).
std::string pdf_date(std::int64_t epoch) {
  std::time_t t = static_cast<std::time_t>(epoch < 0 ? 0 : epoch);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

/// Cairo names an SVG document's groups after a process-wide surface counter ("surface6"), so the
/// same drawing would get other ids after other renders. Renumbers them 1, 2, ... in order of first
/// appearance, everywhere they occur (id="surfaceN", xlink:href="#surfaceN").
std::string normalise_svg_ids(const std::string& svg) {
  static constexpr std::string_view word = "surface";
  std::vector<std::pair<std::string, std::string>> seen;  // old number -> new number
  std::string out;
  out.reserve(svg.size());
  std::size_t pos = 0;
  while (true) {
    const std::size_t at = svg.find(word, pos);
    if (at == std::string::npos) break;
    std::size_t end = at + word.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    const bool quoted = at > 0 && (svg[at - 1] == '"' || svg[at - 1] == '#');
    out.append(svg, pos, at + word.size() - pos);
    if (quoted && end > at + word.size()) {
      const std::string num = svg.substr(at + word.size(), end - at - word.size());
      auto it =
          std::find_if(seen.begin(), seen.end(), [&](const auto& p) { return p.first == num; });
      if (it == seen.end()) {
        seen.emplace_back(num, std::to_string(seen.size() + 1));
        it = seen.end() - 1;
      }
      out += it->second;
    } else {
      out.append(svg, at + word.size(), end - at - word.size());
    }
    pos = end;
  }
  out.append(svg, pos, std::string::npos);
  return out;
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

void set_colour(cairo_t* cr, const Rgba& c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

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
  for (double k = k0; k <= k1; ++k) {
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
  CairoPainter(cairo_t* cr, const Style& style, const Frame& f, Rgba paper_colour,
               bool solid = false)
      : cr_(cr), style_(style), f_(f), paper_colour_(paper_colour), solid_(solid) {}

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
    const auto build = [&] {
      cairo_new_path(cr_);
      cairo_arc(cr_, q.x(), q.y(), r, 0, 2 * geom::pi);
      cairo_close_path(cr_);
    };
    if (s_->hatch) {
      // Hatching clips to a polygon; a 0.01 mm chord error is invisible at any scale.
      const double tol = 0.01;
      const int n = std::max(16, static_cast<int>(std::ceil(geom::pi / std::acos(1 - tol / r))));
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
    cairo_new_path(cr_);
    if (std::abs(a.end - a.start) >= 2 * geom::pi) {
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
    Saved saved(cr_);
    cairo_set_font_face(cr_, fonts().face(g.font));
    cairo_set_font_size(cr_, g.size_mm);
    const Vec2 o = paper(g.origin);
    cairo_translate(cr_, o.x(), o.y());
    cairo_rotate(cr_, -g.rotation);
    std::vector<cairo_glyph_t> glyphs;
    glyphs.reserve(g.glyphs.size());
    for (const auto& [index, x] : g.glyphs) glyphs.push_back(cairo_glyph_t{index, x, 0.0});
    set_colour(cr_, s_->text_colour);
    // One cluster per character (the layout shapes one glyph per code point), so PDF and SVG
    // keep the text searchable and copyable.
    std::vector<cairo_text_cluster_t> clusters;
    for (std::size_t i = 0; i < g.text.size();) {
      const auto b = static_cast<unsigned char>(g.text[i]);
      int len = b >= 0xF0 && b < 0xF8   ? 4
                : b >= 0xE0 && b < 0xF0 ? 3
                : b >= 0xC0 && b < 0xE0 ? 2
                                        : 1;
      for (int k = 1; k < len; ++k)
        if (i + k >= g.text.size() || (static_cast<unsigned char>(g.text[i + k]) & 0xC0) != 0x80) {
          len = 1;
          break;
        }
      clusters.push_back(cairo_text_cluster_t{len, 1});
      i += static_cast<std::size_t>(len);
    }
    if (clusters.size() == glyphs.size())
      cairo_show_text_glyphs(cr_, g.text.data(), static_cast<int>(g.text.size()), glyphs.data(),
                             static_cast<int>(glyphs.size()), clusters.data(),
                             static_cast<int>(clusters.size()), cairo_text_cluster_flags_t{});
    else
      cairo_show_glyphs(cr_, glyphs.data(), static_cast<int>(glyphs.size()));
    cairo_new_path(cr_);
  }

  // Not in a layout (resolved by lay_out()).
  void operator()(const Text&) {}
  void operator()(const Dimension&) {}
  void operator()(const RadialDimension&) {}

  void operator()(const Hatch& h) { hatch(cr_, f_, h.rings, h.rule, h.angle, h.spacing_mm, *s_); }

 private:
  /// Paper mm -> Cairo user space.
  Vec2 paper(const Vec2& p) const { return {p.x(), f_.page_height_mm - p.y()}; }

  cairo_t* cr_;
  const Style& style_;
  Frame f_;
  Rgba paper_colour_;
  bool solid_;
  const RoleStyle* s_ = nullptr;
};

/// The colour of the paper: the style's background, or white for a transparent page (a film
/// is read laid over a white plan, so a halo must look like the plan's paper).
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

}  // namespace

int png_pixels(double mm, double dpi) {
  return static_cast<int>(std::lround(mm / 25.4 * dpi));
}

std::string draw_with_cairo(const Layout& layout, const Style& style, const PageSetup& page,
                            const Placement& placement, Format format,
                            const RenderOptions& options) {
  const double w = page.width_mm(), h = page.height_mm();
  std::string bytes;
  Surface surface;
  double device_per_mm = 1;
  switch (format) {
    case Format::pdf: {
      surface.reset(
          cairo_pdf_surface_create_for_stream(append, &bytes, w * pt_per_mm, h * pt_per_mm));
      check(cairo_surface_status(surface.get()), "PDF surface");
      const std::string date = pdf_date(options.date_epoch);
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR,
                                     options.creator.c_str());
      if (!options.title.empty())
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE,
                                       options.title.c_str());
      if (!options.subject.empty())
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_SUBJECT,
                                       options.subject.c_str());
      device_per_mm = pt_per_mm;
      break;
    }
    case Format::svg:
      // The SVG user unit is the millimetre: width="297mm" viewBox="0 0 297 210".
      surface.reset(cairo_svg_surface_create_for_stream(append, &bytes, w, h));
      check(cairo_surface_status(surface.get()), "SVG surface");
      cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_MM);
      device_per_mm = 1;
      break;
    case Format::dxf:
      throw std::logic_error("DXF is not a Cairo format (render() sends it to dxf_backend)");
    case Format::png:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, png_pixels(w, options.dpi),
                                               png_pixels(h, options.dpi)));
      check(cairo_surface_status(surface.get()), "image surface");
      device_per_mm = options.dpi / 25.4;
      break;
  }

  {
    Context cr(cairo_create(surface.get()));
    check(cairo_status(cr.get()), "context");
    cairo_scale(cr.get(), device_per_mm, device_per_mm);
    const FontOptions fo = font_options();
    cairo_set_font_options(cr.get(), fo.get());
    if (style.background) {
      set_colour(cr.get(), *style.background);
      cairo_rectangle(cr.get(), 0, 0, w, h);
      cairo_fill(cr.get());
    }
    for (const LaidLayer& layer : layout.layers) {
      CairoPainter painter(cr.get(), style, Frame{h, &placement, layer.space}, paper_colour(style));
      for (const LaidItem& item : layer.items) painter.draw(item);
    }
    check(cairo_status(cr.get()), "drawing");
  }

  if (format == Format::png) {
    cairo_surface_flush(surface.get());
    check(cairo_surface_write_to_png_stream(surface.get(), append, &bytes), "PNG");
  } else {
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "finishing the document");
  }
  if (format == Format::svg) return normalise_svg_ids(bytes);
  return bytes;
}

InkRaster rasterize_ink(const std::vector<LaidLayer>& layers, const Style& style,
                        const PageSetup& page, const Placement& placement, double px_per_mm,
                        double dark_below) {
  const double w = page.width_mm(), h = page.height_mm();
  InkRaster r;
  r.px_per_mm = px_per_mm;
  r.width = static_cast<int>(std::ceil(w * px_per_mm));
  r.height = static_cast<int>(std::ceil(h * px_per_mm));
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, r.width, r.height));
  check(cairo_surface_status(surface.get()), "image surface");
  {
    Context cr(cairo_create(surface.get()));
    check(cairo_status(cr.get()), "context");
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    cairo_scale(cr.get(), px_per_mm, px_per_mm);
    const FontOptions fo = font_options();
    cairo_set_font_options(cr.get(), fo.get());
    for (const LaidLayer& layer : layers) {
      CairoPainter painter(cr.get(), style, Frame{h, &placement, layer.space}, paper_colour(style),
                           true);
      for (const LaidItem& item : layer.items)
        if (item.obstacle) painter.draw(item);
    }
    check(cairo_status(cr.get()), "drawing");
  }
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  r.ink.assign(static_cast<std::size_t>(r.width) * r.height, 0);
  const double limit = dark_below * 255.0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
      const double lum =
          0.299 * ((px >> 16) & 0xff) + 0.587 * ((px >> 8) & 0xff) + 0.114 * (px & 0xff);
      r.ink[static_cast<std::size_t>(y) * r.width + x] = lum < limit ? 1 : 0;
    }
  return r;
}

}  // namespace offtrack::render::detail

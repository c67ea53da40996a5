// Internal (not installed): drawing laid-out layers (layout.hpp) on a Cairo context. Shared by
// the Cairo backend (cairo_backend.cpp: PDF, SVG, PNG) and the label placer's ink raster
// (ink_raster.cpp), so that both draw the same primitives the same way; with dxf_backend.cpp these
// are the only files that include Cairo, FreeType or dxflib. Units on the Cairo side: user space in
// mm with y down from the page's top-left corner; the caller sets the device scale.
#pragma once

#include <cairo.h>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "offtrack/render/layout.hpp"

namespace offtrack::render::detail {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct FontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;
using FontOptions = std::unique_ptr<cairo_font_options_t, FontOptionsDeleter>;

/// Throws std::runtime_error naming `what` unless `status` is success.
void check(cairo_status_t status, const char* what);

/// Sets `c` (0..255 a channel) as the source colour.
void set_colour(cairo_t* cr, const Rgba& c);

/// Unhinted metrics and outlines, grey antialiasing: the same glyphs on every surface.
FontOptions font_options();

/// The colour of the paper: the style's background, or white for a transparent page (a film
/// is read laid over a white plan, so a halo must look like the plan's paper).
Rgba paper_colour(const Style& style);

/// What paint_layers() draws: every item as the style says (the backends), or the placer's ink
/// (the items marked `obstacle`, dashes drawn solid).
enum class Paint { all, ink };

/// A rectangle in Cairo user space (mm, y down).
struct UserBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Draws `layers` in order on `cr` for a page `page_height_mm` high. Far arcs and circles
/// (far_arc.hpp) are measured against `view` (the page as the caller sees it), or the clip's
/// extents when it is not given.
void paint_layers(cairo_t* cr, std::span<const LaidLayer> layers, const Style& style,
                  double page_height_mm, const Placement& placement, Paint what,
                  const std::optional<UserBox>& view = std::nullopt);

}  // namespace offtrack::render::detail

// The Cairo backend: the only file of offtrack that includes cairo.h (or FreeType's headers).
// It draws a laid-out Scene (layout.hpp) with a Style on a page and returns the file's bytes. Units
// on the Cairo side: user space in mm with y down from the page's top-left corner; the device scale
// is 72/25.4 (PDF points per mm), 1 (SVG, whose user unit is set to the mm) or dpi/25.4 (PNG).
#pragma once

#include <string>

#include <vector>

#include "offtrack/render/layout.hpp"
#include "offtrack/render/render.hpp"

namespace offtrack::render::detail {

/// Draws `layout` (of a validate()d scene) and returns the encoded PDF, SVG or PNG.
std::string draw_with_cairo(const Layout& layout, const Style& style, const PageSetup& page,
                            const Placement& placement, Format format,
                            const RenderOptions& options);

/// A page raster for the label placer: 1 where the drawn ink is dark (composited over white,
/// luminance below `dark_below`, 0..1), row 0 at the top of the page, `px_per_mm` square cells.
struct InkRaster {
  int width = 0, height = 0;
  double px_per_mm = 1;
  std::vector<unsigned char> ink;
  bool at(int x, int y) const {
    return x < 0 || y < 0 || x >= width || y >= height ||
           ink[static_cast<std::size_t>(y) * width + x] != 0;
  }
};

/// Draws `layers` (their items with `obstacle` set) on a white page at `px_per_mm`, dashes drawn
/// solid, and thresholds the result at `dark_below`.
InkRaster rasterize_ink(const std::vector<LaidLayer>& layers, const Style& style,
                        const PageSetup& page, const Placement& placement, double px_per_mm,
                        double dark_below);

/// PNG size in pixels for a page at `dpi`: round(mm / 25.4 * dpi) per side.
int png_pixels(double mm, double dpi);

}  // namespace offtrack::render::detail

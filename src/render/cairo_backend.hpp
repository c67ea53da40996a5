// The Cairo backend: the only file of offtrack that includes cairo.h (or FreeType's headers).
// It draws a validated Scene with a Style on a page and returns the file's bytes. Units on the
// Cairo side: user space in mm with y down from the page's top-left corner; the device scale is
// 72/25.4 (PDF points per mm), 1 (SVG, whose user unit is set to the mm) or dpi/25.4 (PNG).
#pragma once

#include <string>

#include "render/render.hpp"

namespace offtrack::render::detail {

/// Draws `scene` (already validate()d) and returns the encoded PDF, SVG or PNG.
std::string draw_with_cairo(const Scene& scene, const Style& style, const PageSetup& page,
                            const Placement& placement, Format format,
                            const RenderOptions& options);

/// PNG size in pixels for a page at `dpi`: round(mm / 25.4 * dpi) per side.
int png_pixels(double mm, double dpi);

}  // namespace offtrack::render::detail

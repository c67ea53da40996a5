// Internal (not installed): the label placer of the layout stage (layout.hpp's file comment says
// what it does). It sees the laid-out page through two ink rasters (ink_raster.hpp): all dark ink,
// widened by the clearance, and the faint and dark ink of what a halo may not cover.
#pragma once

#include <vector>

#include "offtrack/render/label_candidates.hpp"
#include "offtrack/render/layout.hpp"

namespace offtrack::render::detail {

/// Places each of `pending` in turn (scene order) on `out`: its glyph runs (and halo) on its label
/// layer, its leaders on its leader layer, a turning radial's leader and arrowhead on the radial's
/// layer; appends one LabelReport a label to out.labels.
void place_labels(const std::vector<Pending>& pending, Layout& out, const Style& style,
                  const PageSetup& page, const Placement& placement);

}  // namespace offtrack::render::detail

// Which layers of a layout a render draws (--layers, --hide): the step between the layout stage
// (layout.hpp) and the backends. Labels are placed before it, so they are the same whatever is
// shown.
#pragma once

#include <string>
#include <vector>

#include "offtrack/render/layout.hpp"

namespace offtrack::render {

/// The names of the layers of `layout`, in draw order.
std::vector<std::string> layer_names(const Layout& layout);

/// Which layers to draw: all but `hide`, or only `only` when it is non-empty.
struct LayerSelection {
  std::vector<std::string> only, hide;
  bool empty() const { return only.empty() && hide.empty(); }
};

/// Keeps the layers `selection` asks for. Throws InputError (at `key`) naming an unknown layer
/// and listing the known ones.
void select_layers(Layout& layout, const LayerSelection& selection, const std::string& key);

}  // namespace offtrack::render

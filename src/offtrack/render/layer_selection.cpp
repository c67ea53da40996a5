// The layer selection. See layer_selection.hpp.
#include "offtrack/render/layer_selection.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "offtrack/base/error.hpp"

namespace offtrack::render {

std::vector<std::string> layer_names(const Layout& layout) {
  std::vector<std::string> out;
  for (const LaidLayer& l : layout.layers) out.push_back(l.name);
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

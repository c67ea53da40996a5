// The layer options of the drawing commands (render, figure): --list-layers, --layers A,B and
// --hide A,B (layout.hpp: the selection applies after the labels are placed, so a label sits
// where it sits on the full drawing whatever is shown).
#pragma once

#include <string>

#include "offtrack/render/render.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace offtrack::cli {

struct LayerArgs {
  bool list = false;
  std::string only, hide;
};

/// Declares --list-layers, --layers and --hide on `app`.
void add_layer_options(CLI::App* app, LayerArgs& args);

/// With --list-layers: prints the names of the drawing's layers (one a line, draw order) and
/// returns true (nothing is to be written). Otherwise sets `options.layers` from --layers/--hide
/// (unknown names are reported by render(), exit 2) and returns false.
bool apply_layer_options(const LayerArgs& args, const render::Scene& scene,
                         const render::Style& style, const render::PageSetup& page,
                         const render::Placement& placement, render::RenderOptions& options);

}  // namespace offtrack::cli

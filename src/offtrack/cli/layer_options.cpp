#include "offtrack/cli/layer_options.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace offtrack::cli {

namespace {

/// Splits "a,b,c" into names (spaces around them trimmed, empty parts dropped).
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

}  // namespace

void add_layer_options(CLI::App* app, LayerArgs& args) {
  app->add_flag("--list-layers", args.list,
                "Print the drawing's layer names, one a line, and write nothing");
  app->add_option("--layers", args.only, "Draw only these layers (comma-separated names)");
  app->add_option("--hide", args.hide, "Draw every layer but these (comma-separated names)");
}

bool apply_layer_options(const LayerArgs& args, const render::Scene& scene,
                         const render::Style& style, const render::PageSetup& page,
                         const render::Placement& placement, render::RenderOptions& options) {
  if (args.list) {
    const render::Layout layout = render::lay_out_checked(scene, style, page, placement);
    for (const std::string& name : render::layer_names(layout)) fmt::print("{}\n", name);
    return true;
  }
  options.layers.only = split_layer_list(args.only);
  options.layers.hide = split_layer_list(args.hide);
  options.layers_key = args.only.empty() ? "--hide" : "--layers";
  return false;
}

}  // namespace offtrack::cli

// offtrack figure — the papers' figures (render/figures.hpp) as PDF, SVG or PNG:
//   offtrack figure NAME [-o OUT.pdf|.svg|.png] [--param k=v ...] [--dpi N] [--style S]
//                        [--caption none|below] [--width 85|170] [--list-layers|--layers|--hide]
//   offtrack figure --list
// --caption none (the default: a report or journal sets the caption itself) or below (the
// gallery); --width sets the figure for an 85 mm column or a 170 mm page (default: its own).
// Unknown names and bad parameters exit 2 (the known names / parameters are listed).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/cli/commands.hpp"
#include "offtrack/cli/data_dir.hpp"
#include "offtrack/cli/layer_options.hpp"
#include "offtrack/cli/output.hpp"
#include "offtrack/compose/figures.hpp"
#include "offtrack/compose/style_file.hpp"
#include "offtrack/io/source_date.hpp"
#include "offtrack/io/toml_reader.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "offtrack/render/render.hpp"
#include "offtrack/version.hpp"

namespace offtrack::cli::figure_command {

namespace {

struct FigureArgs {
  std::string name, output, style = "report";
  std::vector<std::string> params;
  double dpi = 150;
  std::string caption = "none";
  double width = 0;
  bool list = false;
  LayerArgs layers;
};

std::string known_names() {
  std::string s;
  for (const auto& f : compose::figures()) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}

double parse_value(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError({}, "--param", fmt::format("{}: '{}' is not a finite number", key, text));
  return v;
}

int run(const FigureArgs& a) {
  if (a.list) {
    for (const auto& f : compose::figures()) {
      std::string params;
      for (const auto& p : f.params)
        params += fmt::format("{}{}={}", params.empty() ? "" : " ", p.name, p.value);
      fmt::print("{:<16} {}{}\n", f.name, f.description,
                 params.empty() ? "" : "  [" + params + "]");
    }
    return exit_ok;
  }
  if (a.name.empty())
    throw InputError({}, "NAME", "a figure name is required (or --list)",
                     "known figures: " + known_names());
  const compose::FigureDef* def = compose::find_figure(a.name);
  if (!def) {
    std::vector<std::string> names;
    for (const auto& f : compose::figures()) names.push_back(f.name);
    const std::string near = closest_match(a.name, names);
    throw InputError({}, "NAME",
                     fmt::format("unknown figure '{}'{}", a.name,
                                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)),
                     "known figures: " + known_names());
  }
  compose::FigureParams overrides;
  for (const auto& kv : a.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError({}, "--param", fmt::format("expected k=v, got '{}'", kv));
    overrides[kv.substr(0, eq)] = parse_value(kv.substr(0, eq), kv.substr(eq + 1));
  }
  // A figure of a simulated design vehicle gets it from templates/vehicles/.
  std::optional<io::VehicleFile> vehicle;
  std::vector<std::string> inputs;
  compose::FigureInputs fin;
  if (a.caption != "none" && a.caption != "below")
    throw InputError({}, "--caption", fmt::format("'{}' is not none or below", a.caption),
                     "--caption none (default) or --caption below");
  fin.format.caption = a.caption == "below";
  if (a.width != 0 && a.width != 85 && a.width != 170)
    throw InputError({}, "--width", fmt::format("{} mm is not a column width", a.width),
                     "--width 85 (a column) or --width 170 (a page)");
  fin.format.width_mm = a.width;
  if (!def->vehicle.empty()) {
    inputs.push_back(data_path("templates/vehicles/" + def->vehicle + ".toml"));
    vehicle = io::read_vehicle(inputs.back());
    fin.vehicle = &vehicle->vehicle;
  }
  render::Figure fig;
  try {
    fig = compose::make_figure(*def, overrides, fin);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "--param", e.what());
  }
  const std::string output = a.output.empty() ? a.name + ".pdf" : a.output;
  const auto format = render::format_for_path(output, "-o");
  if (format == render::Format::dxf)
    throw InputError({}, "-o", "figures are PDF, SVG or PNG (not DXF)");
  const std::string style_path = compose::find_style(a.style, data_path("styles"));
  const render::Style style = compose::read_style(style_path);
  inputs.push_back(style_path);
  if (format == render::Format::png) render::validate_dpi(a.dpi, fig.page, "--dpi");
  render::RenderOptions ro;
  ro.dpi = a.dpi;
  ro.title = fig.title;
  ro.creator = fmt::format("offtrack {}", OFFTRACK_VERSION);
  ro.date_epoch = io::source_date_epoch();
  if (apply_layer_options(a.layers, fig.scene, style, fig.page, fig.placement, ro)) return exit_ok;
  write_output(output,
               render::render_to_memory(fig.scene, style, fig.page, fig.placement, format, ro),
               inputs);
  return exit_ok;
}

Command add_figure(CLI::App& parent) {
  auto args = std::make_shared<FigureArgs>();
  CLI::App* app = parent.add_subcommand(
      "figure", "Draw a figure of the papers (Figliolini 2023, Alexander-Maddocks 1988).");
  app->add_option("name", args->name, "Figure name (see --list)");
  app->add_flag("--list", args->list, "List the figures and their parameters");
  app->add_option("-o,--output", args->output,
                  "Output file (.pdf .svg .png); default NAME.pdf in the current directory");
  app->add_option("--param", args->params, "Parameter override k=v (repeatable)");
  app->add_option("--dpi", args->dpi, "PNG resolution, 30 to 1200 (default 150)");
  app->add_option("--style", args->style, "Style name or file (default: report)");
  app->add_option("--caption", args->caption,
                  "none (default: the report sets the caption) or below (drawn under the figure)");
  app->add_option("--width", args->width,
                  "Figure width: 85 (a column) or 170 (a page) mm; default: the figure's own");
  add_layer_options(app, args->layers);
  return {app, [args] { return run(*args); }};
}

const Registration registration{75, add_figure};

}  // namespace
}  // namespace offtrack::cli::figure_command

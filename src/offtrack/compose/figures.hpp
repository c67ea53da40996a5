// Named figures reproducing the papers (render/plot.hpp on geom's closed forms): Figliolini 2023
// Figs. 3a, 3b, 4a, 4b, 9a, 9b, 10a, 10b, 11a, 11b, 12, illustrations of Alexander–Maddocks 1988
// §5–§7, and the same centrode / Bresse-circle figure for a simulated WB-67 in a 90° turn.
//
// Each figure has numeric parameters with defaults (the paper's where it states them, e.g.
// a = 2.85 m, r_A = 5 m for Figliolini Figs. 11–12; chosen ones where the text lost them, listed
// in the description). Units: metres, degrees for angles. A figure of a simulated vehicle names it
// (FigureDef::vehicle) and is given it as a value (FigureInputs): figures read no files.
//
// Figures draw with the plot roles of render/style.hpp ("curve", "plot_path", "plot_body", ...),
// never a template's, so restyling a template sheet leaves the figures alone.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/render/plot.hpp"

namespace offtrack::compose {

struct FigureParam {
  std::string name;
  double value = 0;  ///< default
  std::string help;  ///< meaning and unit
};

using FigureParams = std::map<std::string, double, std::less<>>;

/// What a figure may need besides its parameters.
struct FigureInputs {
  const geom::Vehicle* vehicle = nullptr;  ///< the vehicle named by FigureDef::vehicle
  /// The print format (render/plot.hpp): column width (0: the figure's own) and caption or not.
  render::FigureFormat format;
};

struct FigureDef {
  std::string name;         ///< e.g. "figliolini-3a"
  std::string description;  ///< one line
  std::vector<FigureParam> params;
  /// The design vehicle the figure simulates ("wb-67": the caller passes the vehicle of
  /// templates/vehicles/wb-67.toml in FigureInputs), or "" if none.
  std::string vehicle;
  /// All params present. Throws std::invalid_argument for values outside the figure's domain or
  /// a missing input.
  std::function<render::Figure(const FigureParams&, const FigureInputs&)> make;
};

/// Every figure, in a stable order.
const std::vector<FigureDef>& figures();

/// The figure called `name`, or nullptr.
const FigureDef* find_figure(const std::string& name);

/// The figure with `overrides` (name -> value) applied over the defaults, in `inputs.format`
/// (a figure that draws no Plot loses its `caption` layer when the format has no caption). Throws
/// std::invalid_argument for an unknown parameter (naming the known ones), a non-finite value, a
/// value outside the figure's domain (e.g. a <= 0, r_A <= a) or a missing input.
render::Figure make_figure(const FigureDef& def, const FigureParams& overrides,
                           const FigureInputs& inputs = {});

// The parts of the catalogue, one per source (figures_*.cpp).
std::vector<FigureDef> figliolini_figures();
std::vector<FigureDef> figliolini_sketch_figures();  ///< Figliolini 2023 Figs. 1, 2, 5-8
std::vector<FigureDef> alexander_maddocks_figures();
std::vector<FigureDef> simulated_figures();
std::vector<FigureDef> wang_figures();    ///< Wang 2016, the toroidal-wheel bicycle
std::vector<FigureDef> sayers_figures();  ///< Sayers 1986 Figs. 2-4, 11, 13 (figures_sayers.hpp)

}  // namespace offtrack::compose

// Named figures reproducing the papers (plot.hpp on geom's closed forms): Figliolini 2023 Figs. 3a,
// 3b, 4a, 4b, 9a, 9b, 10a, 10b, 11a, 11b, 12, Alexander–Maddocks 1988 §5–§7, and the same
// centrode / Bresse-circle figure for a simulated WB-67 (templates/vehicles/wb-67.toml) in a 90°
// turn.
//
// Each figure has numeric parameters with defaults (the paper's where it states them, e.g.
// a = 2.85 m, r_A = 5 m for Figliolini Figs. 11–12; chosen ones where the text lost them, listed
// in the description). Units: metres, degrees for angles.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "render/plot.hpp"

namespace offtrack::render {

struct FigureParam {
  std::string name;
  double value = 0;  ///< default
  std::string help;  ///< meaning and unit
};

using FigureParams = std::map<std::string, double, std::less<>>;

struct FigureDef {
  std::string name;         ///< e.g. "figliolini-3a"
  std::string description;  ///< one line
  std::vector<FigureParam> params;
  /// All params present; `data_dir` is the project directory (for templates/vehicles/).
  /// Throws std::invalid_argument for values outside the figure's domain.
  std::function<Figure(const FigureParams&, const std::string& data_dir)> make;
};

/// Every figure, in a stable order.
const std::vector<FigureDef>& figures();

/// The figure called `name`, or nullptr.
const FigureDef* find_figure(const std::string& name);

/// The figure with `overrides` (name -> value) applied over the defaults. Throws
/// std::invalid_argument for an unknown parameter (naming the known ones), a non-finite value or
/// a value outside the figure's domain (e.g. a <= 0, r_A <= a). `data_dir`: the project
/// directory holding templates/vehicles/ (used by the vehicle figures; io::InputError if the
/// vehicle file cannot be read).
Figure make_figure(const FigureDef& def, const FigureParams& overrides,
                   const std::string& data_dir = ".");

}  // namespace offtrack::render

// The further runs of a template sheet ([[run]]: a check vehicle, the other turn): each drawn in
// its own layer "run-N" (N = 2, 3, ...: the template's own maneuver is run 1) with the line style
// of its role — `STYLE_envelope` for the swept path's outline, `STYLE_paths` for its front
// overhang and inner rear wheel paths and its outline at the start and the end (STYLE = "check" or
// "alternate") — so one legend tells them apart. World metres, in the template's path frame.
#pragma once

#include <string>
#include <vector>

#include "offtrack/compose/plan_check.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/render/scene.hpp"

namespace offtrack::compose {

struct SheetRun {
  std::string name;   ///< legend text
  std::string style;  ///< "check" | "alternate"
  const geom::Trajectory* trajectory = nullptr;
  const geom::SweptPath* swept = nullptr;
  const geom::Metrics* metrics = nullptr;
  const PlanCheck* check = nullptr;  ///< its plan check (null without a plan)
  geom::Vec2 shift{0.0, 0.0};        ///< its path frame -> the template's (metres)
};

/// The layer name of run `index` (0-based among the [[run]] entries): "run-2", "run-3", ...
std::string run_layer_name(std::size_t index);

/// Adds every run's layer after the layer "vehicles".
void add_runs(render::Scene& scene, const std::vector<SheetRun>& runs);

}  // namespace offtrack::compose

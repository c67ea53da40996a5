// The maneuver a swept-path command (analyze, envelope, trace) works on: either a template
// definition (`offtrack analyze TEMPLATE.toml`: its vehicle and its maneuver or design turn,
// exactly what `offtrack render` draws) or `--vehicle FILE --path FILE`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/base/units.hpp"
#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/geom/path/path.hpp"
#include "offtrack/io/template_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace offtrack::cli {

struct ManeuverArgs {
  std::string template_file, vehicle, path;
};

struct ManeuverInput {
  io::VehicleFile vehicle;
  geom::Path path;
  std::vector<double> unit_headings;  ///< radians; empty: aligned start
  Units units = Units::m;             ///< the template's or the path file's
  std::string vehicle_file;           ///< as named
  std::string path_name;              ///< the path file, or "TEMPLATE [design_turn]"
  std::vector<std::string> inputs;    ///< every file read (an output must not overwrite one)
  std::optional<geom::DesignTurn> design_turn;  ///< SI, for a template's design turn
  geom::Vec2 origin{0.0, 0.0};           ///< metres: plan coordinates of the path's local (0, 0)
  std::vector<std::string> notes;        ///< changes made to a drawn path (fillets, transitions)
  std::optional<io::TemplatePlan> plan;  ///< a template's [plan]
  std::vector<io::TemplateRun> runs;     ///< a template's [[run]] entries
};

/// Declares the positional TEMPLATE and --vehicle/--path on `app` (neither required: load()
/// checks that exactly one of the two forms is given).
void add_maneuver_options(CLI::App* app, ManeuverArgs& args);

/// Reads the maneuver. Throws InputError (exit 2) for a bad file or for giving both forms or
/// neither.
ManeuverInput load_maneuver(const ManeuverArgs& args);

}  // namespace offtrack::cli

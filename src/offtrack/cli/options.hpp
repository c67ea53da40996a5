// Helpers shared by the subcommands: checking option values, choosing units, warnings.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "offtrack/base/units.hpp"
#include "offtrack/cli/diagnostics.hpp"
#include "offtrack/cli/maneuver_input.hpp"
#include "offtrack/io/limits.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace offtrack::cli {

/// `value` if finite and > 0, else InputError naming `option` ("--step") and `what`
/// ("length").
double require_positive(double value, std::string_view option, std::string_view what);

/// `value`, given in a unit of `to_m` metres, in metres, when that is finite and at most `max_abs`
/// either way; else InputError naming `option` (`what`: "x", "y" for a part of it).
double option_offset(double value, std::string_view option, double to_m, double max_abs,
                     std::string_view what = {});

/// A finite angle in degrees, reduced modulo 360 to (-180, 180] (io::limits::reduce_degrees);
/// else InputError naming `option`.
double option_degrees(double degrees, std::string_view option);

/// The units named by `--units` (`text`, "m" or "ft"), or `fallback` when `text` is empty.
Units choose_units(const std::string& text, Units fallback);

/// What every swept-path command (analyze, envelope) reads: TEMPLATE or --vehicle and --path
/// (maneuver_input.hpp), --units,
/// --tolerance (envelope error bound, metres) and -o.
struct SweptArgs : ManeuverArgs {
  std::string units, output = "-";
  double tolerance = 0.005;
};

/// Declares the SweptArgs options on `app`; `units_help` says what --units applies to.
void add_swept_options(CLI::App* app, SweptArgs& args, const std::string& units_help);

/// Most samples one command may print (documented in templates/README.md).
inline constexpr double max_samples = 10'000'000;

/// Throws InputError when sampling `length_m` every `step_m` metres would exceed max_samples
/// (the message gives the count and the path length in `units`); it names `--step` when the step
/// was given (`step_given`), else says the default step was used.
void check_sample_count(double length_m, double step_m, Units units, bool step_given = true);

/// The envelope tolerance given by `--tolerance` (metres): positive, finite and at least ten units
/// of the envelope's integer grid (geom::kEnvelopeScale) and at most 1 m, else InputError.
double require_envelope_tolerance(double metres);

/// Decimals of the human-readable tables (JSON keeps round-trip numbers): lengths to 0.001 of
/// the output unit, angles to 0.01 degree.
inline constexpr int table_length_digits = 3;
inline constexpr int table_angle_digits = 2;

/// `x` with `digits` decimals, without the "-0.000" of a tiny negative value.
std::string fixed(double x, int digits);

}  // namespace offtrack::cli

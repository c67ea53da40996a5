// Helpers shared by the subcommands: checking option values, choosing units, warnings.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/units.hpp"

namespace offtrack::cli {

/// `value` if finite and > 0, else io::InputError naming `option` ("--step") and `what`
/// ("length").
double require_positive(double value, std::string_view option, std::string_view what);

/// The units named by `--units` (`text`, "m" or "ft"), or `fallback` when `text` is empty.
io::Units choose_units(const std::string& text, io::Units fallback);

/// Prints "offtrack: warning: MESSAGE" on stderr.
void warn(std::string_view message);
/// Prints "offtrack: note: MESSAGE" on stderr.
void note(std::string_view message);

}  // namespace offtrack::cli

// Warnings and notes on stderr, the same prefix for every subcommand. No CLI11 here: files that
// only report (events.cpp) need not compile the parser.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "offtrack/io/warning.hpp"

namespace offtrack::cli {

/// Prints "offtrack: warning: MESSAGE" on stderr.
void warn(std::string_view message);
/// Prints "offtrack: note: MESSAGE" on stderr.
void note(std::string_view message);

/// Prints each doubt about the input (io/plausibility.hpp) as "offtrack: warning: FILE:LINE:COL:
/// key 'KEY': MESSAGE (hint: HINT)" and counts it: with `--strict` (any subcommand) a run that
/// printed one exits 1 (main.cpp).
void warn_input(const std::vector<io::InputWarning>& warnings);
/// How many doubts warn_input() has printed in this run.
std::size_t input_warning_count();

}  // namespace offtrack::cli

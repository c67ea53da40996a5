// Locale-independent, shortest round-trip formatting of numbers for every text output (CSV, JSON,
// tables): the printed text parses back to exactly the same double, and the same double always
// prints the same text (byte-reproducible files).
#pragma once

#include <string>

namespace offtrack::io {

/// Shortest text that round-trips `x` ("0.1", "17.5", "1e-09", "-3"); -0 prints as "0".
/// Precondition: x is finite — callers must not produce nan or inf (asserted; in a release build
/// they would print as "nan"/"inf", which no reader of our files accepts).
std::string format_number(double x);

}  // namespace offtrack::io

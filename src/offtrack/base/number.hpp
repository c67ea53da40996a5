// Locale-independent, shortest round-trip formatting of numbers for every text output (CSV, JSON,
// tables): the printed text parses back to exactly the same double, and the same double always
// prints the same text (byte-reproducible files).
#pragma once

#include <stdexcept>
#include <string>

namespace offtrack {

/// Shortest text that round-trips `x` ("0.1", "17.5", "1e-09", "-3"); -0 prints as "0".
/// A nan or inf throws NonFiniteOutput (in every build): no output file ever holds "nan"/"inf",
/// which no reader of our files accepts. The CLI reports it as an internal error (exit 3) and the
/// atomic output leaves the old file in place. Where a quantity can be undefined, the writer
/// says so explicitly instead (JSON null with a reason) and never calls this with it.
std::string format_number(double x);

/// A nan or inf reached a writer: a bug in the code that computed it.
class NonFiniteOutput : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace offtrack

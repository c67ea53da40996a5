// A doubt about input that is not an error (a value that is legal but implausible: a sign that
// looks flipped, a metric file labelled feet; io/plausibility.hpp). The command prints it on
// stderr as "offtrack: warning: FILE:LINE:COL: key 'KEY': MESSAGE (hint: HINT)" and carries on;
// `--strict` turns any warning into exit code 1.
#pragma once

#include <string>

#include "offtrack/base/error.hpp"

namespace offtrack::io {

struct InputWarning {
  Location where;
  std::string key, message, hint;
  /// The text after "warning: " (format_error's layout).
  std::string text() const { return format_error(where, key, message, hint); }
};

}  // namespace offtrack::io

#include "offtrack/cli/diagnostics.hpp"

#include <fmt/format.h>

namespace offtrack::cli {

namespace {
std::size_t printed_input_warnings = 0;
}  // namespace

void warn(std::string_view message) {
  fmt::print(stderr, "offtrack: warning: {}\n", message);
}

void note(std::string_view message) {
  fmt::print(stderr, "offtrack: note: {}\n", message);
}

void warn_input(const std::vector<io::InputWarning>& warnings) {
  for (const io::InputWarning& w : warnings) {
    warn(w.text());
    ++printed_input_warnings;
  }
}

std::size_t input_warning_count() {
  return printed_input_warnings;
}

}  // namespace offtrack::cli

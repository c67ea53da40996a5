#include "io/error.hpp"

#include <fmt/format.h>

namespace offtrack::io {

InputError::InputError(Location where, std::string key, std::string message, std::string hint)
    : std::runtime_error(format_error(where, key, message, hint)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)),
      hint_(std::move(hint)) {}

std::string format_error(const Location& where, const std::string& key, const std::string& message,
                         const std::string& hint) {
  // Built with fmt::format_to: GCC 12's -Wrestrict misfires on std::string::operator+= here.
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  if (!where.file.empty()) {
    fmt::format_to(it, "{}", where.file);
    if (where.line > 0) {
      fmt::format_to(it, ":{}", where.line);
      if (where.column > 0) fmt::format_to(it, ":{}", where.column);
    }
    fmt::format_to(it, ": ");
  }
  if (!key.empty()) {
    // Command-line values are named as options ("--step"), file values as keys.
    fmt::format_to(it, "{} '{}': ", key.starts_with('-') ? "option" : "key", key);
  }
  fmt::format_to(it, "{}", message);
  if (!hint.empty()) fmt::format_to(it, " (hint: {})", hint);
  return fmt::to_string(out);
}

}  // namespace offtrack::io

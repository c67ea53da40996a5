#include "offtrack/base/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace offtrack {
namespace {

/// Optimal-string-alignment distance (insertions, deletions, substitutions, transpositions),
/// case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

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

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const std::size_t dist = edit_distance(word, candidate);
    if (dist < best_distance) {
      best_distance = dist;
      best = candidate;
    }
  }
  return best;
}

}  // namespace offtrack

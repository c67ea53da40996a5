// Errors about input (files and command-line values): everything a user needs to fix the input.
// The CLI maps InputError to exit code 2 and prints what() on stderr.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace offtrack {

struct Location {
  std::string file;  ///< path as given by the user ("" for command-line values)
  int line = 0;      ///< 1-based; 0 = unknown (e.g. missing file)
  int column = 0;    ///< 1-based; 0 = unknown
};

class InputError : public std::runtime_error {
 public:
  /// `key` is the dotted key path ("segment[2].arc.radius"; "" if none); `hint` may be empty.
  InputError(Location where, std::string key, std::string message, std::string hint = {});

  const Location& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }

 private:
  Location where_;
  std::string key_, message_, hint_;
};

/// Formats "FILE:LINE:COL: key 'KEY': MESSAGE (hint: HINT)" omitting what is unknown.
std::string format_error(const Location& where, const std::string& key, const std::string& message,
                         const std::string& hint);

/// The closest of `candidates` to `word` (edit distance <= max(2, |word|/3)), or "": the "did you
/// mean" of every message about a misspelt name.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace offtrack

// A tiny deterministic JSON writer, streaming: members appear in the order written, numbers in
// shortest round-trip form (number.hpp; finite only), strings escaped per RFC 8259 (UTF-8 passed
// through). Layout is fixed: one object member or array element per line, indented by two spaces,
// except containers begun `inline_` (and everything inside them), which stay on one line:
//   {
//     "columns": ["s", "lead_x"],
//     "rows": [
//       [0, 1.5],
//       [1, 2.5]
//     ]
//   }
// Misuse (a value where a key is due, unbalanced ends) is a programming error (asserted).
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace offtrack::io {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  void begin_object(bool inline_ = false);
  void end_object();
  void begin_array(bool inline_ = false);
  void end_array();
  /// The name of the next object member.
  void key(std::string_view name);

  void value(double x);
  void value(std::int64_t n);
  void value(std::size_t n) { value(static_cast<std::int64_t>(n)); }
  void value(int n) { value(static_cast<std::int64_t>(n)); }
  void value(bool b);
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  void value(const std::string& s) { value(std::string_view(s)); }
  void null();

  /// Inline arrays of numbers and strings.
  void array(std::span<const double> xs);
  void array(const std::vector<std::string>& strings);

  /// Ends the document with a newline; every container must be closed.
  void finish();

 private:
  struct Frame {
    bool object;
    bool inline_;
    bool empty = true;
    bool key_pending = false;
  };
  void before_value();
  void begin(bool object, bool inline_, char bracket);
  void end(bool object, char bracket);
  void newline(std::size_t depth);

  std::ostream& out_;
  std::vector<Frame> stack_;
};

/// `s` as a JSON string literal, quotes included.
std::string json_quote(std::string_view s);

}  // namespace offtrack::io

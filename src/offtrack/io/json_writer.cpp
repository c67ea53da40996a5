#include "offtrack/io/json_writer.hpp"

#include <fmt/format.h>

#include <cassert>

#include "offtrack/base/number.hpp"

namespace offtrack::io {

std::string json_quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  out += '"';
  return out;
}

void JsonWriter::newline(std::size_t depth) {
  out_ << '\n';
  for (std::size_t i = 0; i < depth; ++i) out_ << "  ";
}

void JsonWriter::before_value() {
  if (stack_.empty()) return;
  Frame& f = stack_.back();
  if (f.object) {
    assert(f.key_pending && "JsonWriter: a value inside an object needs a key first");
    f.key_pending = false;
    return;
  }
  if (!f.empty) out_ << ',';
  if (f.inline_) {
    if (!f.empty) out_ << ' ';
  } else {
    newline(stack_.size());
  }
  f.empty = false;
}

void JsonWriter::key(std::string_view name) {
  assert(!stack_.empty() && stack_.back().object && !stack_.back().key_pending);
  Frame& f = stack_.back();
  if (!f.empty) out_ << ',';
  if (f.inline_) {
    if (!f.empty) out_ << ' ';
  } else {
    newline(stack_.size());
  }
  f.empty = false;
  f.key_pending = true;
  out_ << json_quote(name) << ": ";
}

void JsonWriter::begin(bool object, bool inline_, char bracket) {
  before_value();
  const bool parent_inline = !stack_.empty() && stack_.back().inline_;
  stack_.push_back({object, inline_ || parent_inline});
  out_ << bracket;
}

void JsonWriter::end(bool object, char bracket) {
  assert(!stack_.empty() && stack_.back().object == object && !stack_.back().key_pending);
  (void)object;
  const Frame f = stack_.back();
  stack_.pop_back();
  if (!f.inline_ && !f.empty) newline(stack_.size());
  out_ << bracket;
}

void JsonWriter::begin_object(bool inline_) {
  begin(true, inline_, '{');
}
void JsonWriter::end_object() {
  end(true, '}');
}
void JsonWriter::begin_array(bool inline_) {
  begin(false, inline_, '[');
}
void JsonWriter::end_array() {
  end(false, ']');
}

void JsonWriter::value(double x) {
  before_value();
  out_ << format_number(x);
}

void JsonWriter::value(std::int64_t n) {
  before_value();
  out_ << n;
}

void JsonWriter::value(bool b) {
  before_value();
  out_ << (b ? "true" : "false");
}

void JsonWriter::value(std::string_view s) {
  before_value();
  out_ << json_quote(s);
}

void JsonWriter::null() {
  before_value();
  out_ << "null";
}

void JsonWriter::array(std::span<const double> xs) {
  begin_array(true);
  for (const double x : xs) value(x);
  end_array();
}

void JsonWriter::array(const std::vector<std::string>& strings) {
  begin_array(true);
  for (const auto& s : strings) value(s);
  end_array();
}

void JsonWriter::finish() {
  assert(stack_.empty() && "JsonWriter: unclosed container");
  out_ << '\n';
}

}  // namespace offtrack::io

// A minimal CSV writer (RFC 4180 subset): a header of names, then rows of finite numbers in
// shortest round-trip form, comma-separated, "\n" line ends. Numbers carry whatever unit the
// caller chose; the header names say which.
#pragma once

#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace offtrack::io {

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  /// Column names; must contain no comma, quote or newline (asserted).
  void header(const std::vector<std::string>& names);
  /// One row; every value finite (see number.hpp).
  void row(std::span<const double> values);

 private:
  std::ostream& out_;
};

}  // namespace offtrack::io

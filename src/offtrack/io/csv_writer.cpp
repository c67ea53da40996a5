#include "offtrack/io/csv_writer.hpp"

#include <cassert>

#include "offtrack/base/number.hpp"

namespace offtrack::io {

void CsvWriter::header(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    assert(names[i].find_first_of(",\"\n\r") == std::string::npos);
    out_ << (i ? "," : "") << names[i];
  }
  out_ << '\n';
}

void CsvWriter::row(std::span<const double> values) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += format_number(values[i]);
  }
  line += '\n';
  out_ << line;
}

}  // namespace offtrack::io

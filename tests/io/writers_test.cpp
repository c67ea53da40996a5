// io.number / io.csv / io.json: byte-stable text output.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "offtrack/base/number.hpp"
#include "offtrack/io/csv_writer.hpp"
#include "offtrack/io/json_writer.hpp"

using offtrack::format_number;

TEST_CASE("io.writers.number_shortest_round_trip") {
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(17.5) == "17.5");
  CHECK(format_number(-3.0) == "-3");
  CHECK(format_number(1e-9) == "1e-09");
  CHECK(format_number(-0.0) == "0");
  for (double x : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, 5e-324, -1.7976931348623157e308}) {
    const std::string s = format_number(x);
    CHECK(std::strtod(s.c_str(), nullptr) == x);
  }
}

TEST_CASE("io.writers.csv_header_and_rows") {
  std::ostringstream os;
  offtrack::io::CsvWriter csv(os);
  csv.header({"s", "x"});
  const std::vector<double> r{0.5, -0.0};
  csv.row(r);
  CHECK(os.str() == "s,x\n0.5,0\n");
}

TEST_CASE("io.writers.json_layout_and_escaping") {
  std::ostringstream os;
  offtrack::io::JsonWriter w(os);
  w.begin_object();
  w.key("name");
  w.value("a \"q\"\n\\");
  w.key("cols");
  w.array(std::vector<std::string>{"s", "x"});
  w.key("rows");
  w.begin_array();
  w.array(std::vector<double>{1, 2.5});
  w.end_array();
  w.key("ok");
  w.value(true);
  w.key("none");
  w.null();
  w.key("empty");
  w.begin_array();
  w.end_array();
  w.end_object();
  w.finish();
  CHECK(os.str() ==
        "{\n"
        "  \"name\": \"a \\\"q\\\"\\n\\\\\",\n"
        "  \"cols\": [\"s\", \"x\"],\n"
        "  \"rows\": [\n"
        "    [1, 2.5]\n"
        "  ],\n"
        "  \"ok\": true,\n"
        "  \"none\": null,\n"
        "  \"empty\": []\n"
        "}\n");
}

TEST_CASE("io.writers.json_control_characters_are_escaped") {
  CHECK(offtrack::io::json_quote(std::string("\x01", 1)) == "\"\\u0001\"");
}

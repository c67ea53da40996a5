// io.toml: the Table accessors and their error messages (file:line:col, key, did-you-mean).
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/io/toml_reader.hpp"

using offtrack::InputError;
using offtrack::io::parse_string;

namespace {
/// The what() of the InputError thrown by `f`, or "" if none.
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("io.toml_reader.reads_values_of_every_kind") {
  const auto t =
      parse_string("a = 1\nb = 2.5\nc = 'x'\nd = true\ne = [1, 2.5]\n[f]\ng = -3\n", "t.toml");
  CHECK(t.number("a") == 1.0);
  CHECK(t.number("b") == 2.5);
  CHECK(t.string("c") == "x");
  CHECK(t.boolean("d"));
  CHECK(t.numbers("e") == std::vector<double>{1.0, 2.5});
  CHECK(t.table("f").finite("g") == -3.0);
  CHECK_FALSE(t.optional_number("zz").has_value());
  CHECK_NOTHROW(t.finish());
}

TEST_CASE("io.toml_reader.syntax_error_has_parser_line_and_column") {
  const std::string m = message_of([] { parse_string("a = 1\nb = = 2\n", "bad.toml"); });
  CHECK_THAT(m, Catch::Contains("bad.toml:2:"));
  CHECK_THAT(m, Catch::Contains("TOML syntax error"));
}

TEST_CASE("io.toml_reader.missing_file_names_the_file_and_errno") {
  const std::string m = message_of([] { offtrack::io::parse_file("/nonexistent/x.toml"); });
  CHECK(m == "/nonexistent/x.toml: cannot open file (No such file or directory)");
}

TEST_CASE("io.toml_reader.wrong_type_points_at_the_value") {
  const auto t = parse_string("name = 'x'\nwheelbase = \"17.5\"\n", "w.toml");
  const std::string m = message_of([&] { t.number("wheelbase"); });
  CHECK(m == "w.toml:2:13: key 'wheelbase': expected a number, got a string");
}

TEST_CASE("io.toml_reader.missing_key_points_at_its_table") {
  const auto t = parse_string("x = 1\n[[unit]]\nname = 'a'\n", "m.toml");
  const auto units = t.array_of_tables("unit");
  REQUIRE(units.size() == 1);
  const std::string m = message_of([&] { units[0].number("wheelbase"); });
  CHECK_THAT(m, Catch::StartsWith("m.toml:2:"));
  CHECK_THAT(m, Catch::Contains("key 'unit[1].wheelbase': missing required key"));
}

TEST_CASE("io.toml_reader.positive_rejects_zero_negative_nan_inf") {
  const auto t = parse_string("a = 0\nb = -3\nc = nan\nd = inf\ne = 2\n", "p.toml");
  CHECK(message_of([&] { t.positive("a", "length"); }) ==
        "p.toml:1:5: key 'a': must be a positive, finite length (got 0)");
  CHECK_THAT(message_of([&] { t.positive("b"); }), Catch::Contains("(got -3)"));
  CHECK_THAT(message_of([&] { t.positive("c"); }), Catch::Contains("(got nan)"));
  CHECK_THAT(message_of([&] { t.positive("d"); }), Catch::Contains("(got inf)"));
  CHECK(t.positive("e") == 2.0);
}

TEST_CASE("io.toml_reader.unknown_key_suggests_the_closest") {
  const auto t = parse_string("name = 'x'\nwheelbse = 3\n", "u.toml");
  const std::string m = message_of([&] { t.only({"name", "wheelbase", "width"}); });
  CHECK(m == "u.toml:2:1: unknown key 'wheelbse' (did you mean 'wheelbase'?)");
}

TEST_CASE("io.toml_reader.unknown_key_without_a_close_match_lists_the_known_ones") {
  const auto t = parse_string("curve = 3\n", "u.toml");
  const std::string m = message_of([&] { t.only({"straight", "arc"}); });
  CHECK_THAT(m, Catch::Contains("unknown key 'curve'"));
  CHECK_THAT(m, Catch::Contains("known keys here: arc, straight"));
}

TEST_CASE("io.toml_reader.choice_lists_the_choices") {
  const auto t = parse_string("units = 'feet'\n", "c.toml");
  const std::string m = message_of([&] { t.choice("units", {"m", "ft"}); });
  CHECK_THAT(m, Catch::Contains("c.toml:1:9: key 'units': must be one of \"m\", \"ft\""));
}

TEST_CASE("io.toml_reader.array_element_errors_name_the_index") {
  const auto t = parse_string("axles = [1, 'b']\n", "a.toml");
  CHECK(message_of([&] { t.numbers("axles"); }) ==
        "a.toml:1:13: key 'axles[2]': expected a number, got a string");
}

TEST_CASE("io.toml_reader.closest_match_threshold") {
  using offtrack::closest_match;
  CHECK(closest_match("wheelbse", {"wheelbase", "width"}) == "wheelbase");
  CHECK(closest_match("spirl", {"straight", "arc", "spiral"}) == "spiral");
  CHECK(closest_match("Track", {"track"}) == "track");
  CHECK(closest_match("curve", {"straight", "arc", "spiral"}).empty());
}

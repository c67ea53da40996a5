// io.bicycle_params_file: the bicycle parameter reader (Wang 2016 Table 1 defaults, units,
// validation messages with file:line:column and key).
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/bicycle_params_file.hpp"

using offtrack::InputError;
using offtrack::io::read_bicycle_params_string;

namespace {

std::string params_error(const std::string& text) {
  try {
    read_bicycle_params_string(text, "b.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("io.bicycle_params_file.empty_file_is_table_1") {
  const auto f = read_bicycle_params_string("", "b.toml");
  const offtrack::geom::BicycleParams t1;
  CHECK(f.params.w == t1.w);
  CHECK(f.params.c == t1.c);
  CHECK(f.params.lambda == t1.lambda);
  CHECK(f.params.R_r == t1.R_r);
  CHECK(f.params.r_r == t1.r_r);
  CHECK(f.params.R_f == t1.R_f);
  CHECK(f.params.r_f == t1.r_f);
  CHECK(f.name.empty());
}

TEST_CASE("io.bicycle_params_file.reads_every_key") {
  const auto f = read_bicycle_params_string(
      "name = 'b'\nsource = 's'\nwheelbase = 1.1\ntrail = -0.01\ncaster_deg = 20\n"
      "rear_wheel_radius = 0.33\nrear_crown_radius = 0\nfront_wheel_radius = 0.34\n"
      "front_crown_radius = 0.025\n",
      "b.toml");
  CHECK(f.name == "b");
  CHECK(f.source == "s");
  CHECK(f.params.w == 1.1);
  CHECK(f.params.c == -0.01);
  CHECK(f.params.lambda == Approx(offtrack::geom::rad(20)).margin(1e-16));
  CHECK(f.params.R_r == 0.33);
  CHECK(f.params.r_r == 0);
  CHECK(f.params.R_f == 0.34);
  CHECK(f.params.r_f == 0.025);
}

TEST_CASE("io.bicycle_params_file.bad_values_name_file_line_column_and_key") {
  CHECK_THAT(params_error("wheelbase = 0\n"),
             Catch::Contains("b.toml:1:13") && Catch::Contains("wheelbase"));
  CHECK_THAT(params_error("\nrear_wheel_radius = -0.3\n"),
             Catch::Contains("b.toml:2:") && Catch::Contains("rear_wheel_radius"));
  CHECK_THAT(params_error("front_crown_radius = 0.35\n"),
             Catch::Contains("front_crown_radius") && Catch::Contains("smaller than"));
  CHECK_THAT(params_error("rear_crown_radius = -0.01\n"), Catch::Contains("rear_crown_radius"));
  CHECK_THAT(params_error("caster_deg = 90\n"),
             Catch::Contains("caster_deg") && Catch::Contains("(-90, 90)"));
  CHECK_THAT(params_error("trail = nan\n"), Catch::Contains("trail"));
  CHECK_THAT(params_error("front_wheel_radius = 0.01\n"), Catch::Contains("front_wheel_radius"));
  CHECK_THAT(params_error("wheelbase = 'long'\n"), Catch::Contains("wheelbase"));
}

TEST_CASE("io.bicycle_params_file.unknown_key_suggests_the_right_one") {
  CHECK_THAT(params_error("wheel_base = 1.0\n"),
             Catch::Contains("wheel_base") && Catch::Contains("wheelbase"));
}

TEST_CASE("io.bicycle_params_file.lengths_have_physical_ranges") {
  // The same post-conversion range checks as the other readers (io/limits.hpp): subnormals and
  // absurd magnitudes are refused at their key, not by the engine later.
  CHECK_THAT(
      params_error("wheelbase = 5e-324\n"),
      Catch::Contains("b.toml:1:13") && Catch::Contains("must be a length of 0.01 m to 10 m"));
  CHECK_THAT(params_error("wheelbase = 1e300\n"),
             Catch::Contains("must be a length of 0.01 m to 10 m"));
  CHECK_THAT(params_error("trail = 1e12\n"),
             Catch::Contains("key 'trail'") && Catch::Contains("at most 10 m either way"));
  CHECK_THAT(params_error("rear_wheel_radius = 1e-310\n"), Catch::Contains("rear_wheel_radius"));
  CHECK_THAT(
      params_error("rear_crown_radius = 5e-324\n"),
      Catch::Contains("key 'rear_crown_radius'") && Catch::Contains("must be 0 or a length"));
  CHECK(read_bicycle_params_string("rear_crown_radius = 0\n", "b.toml").params.r_r == 0);
  CHECK(read_bicycle_params_string("trail = -0.01\n", "b.toml").params.c == -0.01);
}

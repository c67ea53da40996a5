// io.vehicle: the vehicle file reader (keys, SI conversion, validation messages).
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/vehicle_file.hpp"

using offtrack::InputError;
using offtrack::io::read_vehicle_string;

namespace {

const std::string header = "name = 'test'\nunits = 'ft'\nsource = 'unit test'\n";
const std::string tractor =
    "[[unit]]\nname = 'tractor'\nwheelbase = 17.5\nhitch = 2.1\nwidth = 8.0\n"
    "front_overhang = 3.0\nlength = 24.0\ntrack = 8.0\n";
const std::string trailer =
    "[[unit]]\nname = 'trailer'\nwheelbase = 40.0\nwidth = 8.5\nfront_overhang = 6.4\n"
    "length = 48.0\ntrack = 8.5\n";

std::string vehicle_error(const std::string& text) {
  try {
    read_vehicle_string(text, "v.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// `text` with the first occurrence of `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto i = text.find(from);
  REQUIRE(i != std::string::npos);
  return text.replace(i, from.size(), to);
}

}  // namespace

TEST_CASE("io.vehicle_file.reads_and_converts_feet_exactly") {
  const auto vf = read_vehicle_string(header + "notes = 'n'\n" + tractor + trailer, "v.toml");
  CHECK(vf.units == offtrack::Units::ft);
  CHECK(vf.notes == "n");
  REQUIRE(vf.vehicle.size() == 2);
  const auto& u = vf.vehicle.units[0];
  CHECK(u.name == "tractor");
  CHECK(u.wheelbase == 17.5 * 0.3048);
  CHECK(u.hitch == 2.1 * 0.3048);
  CHECK(u.front_overhang == 3.0 * 0.3048);
  CHECK(vf.vehicle.units[1].hitch == 0.0);
  CHECK_FALSE(u.max_steer.has_value());
  CHECK(vf.vehicle.source == "unit test");
}

TEST_CASE("io.vehicle_file.angles_in_degrees_become_radians") {
  const auto vf = read_vehicle_string(
      header +
          with(tractor, "track = 8.0\n",
               "track = 8.0\nmax_steer_deg = 45\nmax_articulation_deg = 90\naxles = [0, 17.5]\n") +
          trailer,
      "v.toml");
  const auto& u = vf.vehicle.units[0];
  CHECK(*u.max_steer == Approx(offtrack::geom::pi / 4));
  CHECK(*u.max_articulation == Approx(offtrack::geom::pi / 2));
  CHECK(u.axles == std::vector<double>{0.0, 17.5 * 0.3048});
}

TEST_CASE("io.vehicle_file.unit_name_defaults") {
  const auto vf = read_vehicle_string(header + with(tractor, "name = 'tractor'\n", ""), "v.toml");
  CHECK(vf.vehicle.units[0].name == "unit 1");
}

TEST_CASE("io.vehicle_file.non_positive_or_non_finite_dimensions") {
  CHECK_THAT(vehicle_error(header + with(tractor, "wheelbase = 17.5", "wheelbase = -3")),
             Catch::StartsWith("v.toml:6:13: key 'unit[1].wheelbase': must be a length of 0.1 m "
                               "to 100 m (got -3 ft = -0.914"));
  CHECK_THAT(vehicle_error(header + with(tractor, "width = 8.0", "width = 0")),
             Catch::Contains("v.toml:8:9: key 'unit[1].width': must be a length of 0.1 m"));
  CHECK_THAT(vehicle_error(header + with(tractor, "length = 24.0", "length = nan")),
             Catch::Contains("key 'unit[1].length'"));
  CHECK_THAT(vehicle_error(header + with(tractor, "track = 8.0", "track = inf")),
             Catch::Contains("key 'unit[1].track'"));
  CHECK_THAT(vehicle_error(header + with(tractor, "hitch = 2.1", "hitch = -inf")),
             Catch::Contains("key 'unit[1].hitch': must be a finite length"));
  CHECK_THAT(vehicle_error(header + tractor + with(trailer, "wheelbase = 40.0", "wheelbase = 0.0")),
             Catch::Contains("v.toml:14:13: key 'unit[2].wheelbase'"));
}

TEST_CASE("io.vehicle_file.angle_ranges") {
  CHECK_THAT(
      vehicle_error(header + with(tractor, "track = 8.0", "track = 8.0\nmax_steer_deg = 90") +
                    trailer),
      Catch::Contains("v.toml:12:17: key 'unit[1].max_steer_deg': must be an angle"));
  CHECK_THAT(vehicle_error(header + tractor +
                           with(trailer, "track = 8.5", "track = 8.5\nmax_steer_deg = 30")),
             Catch::Contains("key 'unit[2].max_steer_deg': allowed only on the first"));
  CHECK_THAT(vehicle_error(header + tractor +
                           with(trailer, "track = 8.5", "track = 8.5\nmax_articulation_deg = 90")),
             Catch::Contains("key 'unit[2].max_articulation_deg': not allowed on the last unit"));
  CHECK_THAT(
      vehicle_error(header +
                    with(tractor, "track = 8.0", "track = 8.0\nmax_articulation_deg = 181") +
                    trailer),
      Catch::Contains("key 'unit[1].max_articulation_deg': must be an angle in degrees with 0 < x "
                      "<= 180 (got 181)"));
  CHECK_THAT(vehicle_error(header + with(tractor, "track = 8.0", "track = 8.0\naxles = [0, -1]")),
             Catch::Contains("key 'unit[1].axles[2]': must be a length of 0 m to 200 m"));
}

TEST_CASE("io.vehicle_file.unknown_key_beats_missing_key") {
  CHECK(vehicle_error(header + with(tractor, "wheelbase", "wheelbse")) ==
        "v.toml:6:1: unknown key 'unit[1].wheelbse' (did you mean 'wheelbase'?)");
  CHECK_THAT(vehicle_error(header + "colour = 'red'\n" + tractor),
             Catch::Contains("v.toml:4:1: unknown key 'colour'"));
}

TEST_CASE("io.vehicle_file.missing_keys") {
  CHECK_THAT(vehicle_error(header + with(tractor, "track = 8.0\n", "")),
             Catch::Contains("v.toml:4:1: key 'unit[1].track': missing required key"));
  CHECK_THAT(vehicle_error(header),
             Catch::Contains("key 'unit': a vehicle needs at least one [[unit]]"));
  CHECK_THAT(vehicle_error("units = 'ft'\nsource = 'x'\n" + tractor),
             Catch::Contains("v.toml:1:1: key 'name': missing required key"));
  CHECK_THAT(vehicle_error(with(header, "'ft'", "'feet'") + tractor),
             Catch::Contains("v.toml:2:9: key 'units': must be one of \"m\", \"ft\""));
}

TEST_CASE("io.vehicle_file.wrong_types") {
  CHECK(vehicle_error(header + with(tractor, "wheelbase = 17.5", "wheelbase = '17.5'")) ==
        "v.toml:6:13: key 'unit[1].wheelbase': expected a number, got a string");
  CHECK_THAT(vehicle_error(header + "[unit]\nwheelbase = 1\n"),
             Catch::Contains("key 'unit': expected an array of tables ([[unit]]), got a table"));
}

TEST_CASE("io.vehicle_file.steered_axles_and_provenance") {
  using offtrack::geom::SteerMode;
  const auto vf = read_vehicle_string(
      header + "edition = 'e'\ntable = 't'\nclass = 'checking'\nassumptions = 'a'\n" +
          with(tractor, "track = 8.0\n", "track = 8.0\nsteer = { mode = 'rear', ratio = 0.3 }\n") +
          with(trailer, "track = 8.5\n",
               "track = 8.5\nsteer = { mode = 'self', at = 44.0, lock_deg = 12 }\n"),
      "v.toml");
  CHECK(vf.provenance.edition == "e");
  CHECK(vf.provenance.table == "t");
  CHECK(vf.provenance.vehicle_class == "checking");
  CHECK(vf.provenance.assumptions == "a");
  CHECK(vf.vehicle.units[0].steer.mode == SteerMode::rear);
  CHECK(vf.vehicle.units[0].steer.gain == 0.3);
  CHECK_FALSE(vf.vehicle.units[0].steer.lock.has_value());
  CHECK(vf.vehicle.units[1].steer.mode == SteerMode::self);
  CHECK(vf.vehicle.units[1].steer.at == 44.0 * 0.3048);
  CHECK(*vf.vehicle.units[1].steer.lock == offtrack::geom::rad(12));
  const auto cmd = read_vehicle_string(
      header + tractor +
          with(trailer, "track = 8.5\n",
               "track = 8.5\nsteer = { mode = 'command', gain = 0.8, lock_deg = 30 }\n"),
      "v.toml");
  CHECK(cmd.vehicle.units[1].steer.mode == SteerMode::command);
  CHECK(cmd.vehicle.units[1].steer.gain == 0.8);
}

TEST_CASE("io.vehicle_file.bad_steered_axles_name_their_key") {
  auto on_trailer = [](const std::string& steer) {
    return vehicle_error(header + tractor +
                         with(trailer, "track = 8.5\n", "track = 8.5\nsteer = " + steer + "\n"));
  };
  auto on_tractor = [](const std::string& steer) {
    return vehicle_error(
        header + with(tractor, "track = 8.0\n", "track = 8.0\nsteer = " + steer + "\n") + trailer);
  };
  CHECK_THAT(on_tractor("{ mode = 'command', gain = 0.3 }"),
             Catch::Contains("v.toml:") && Catch::Contains("unit[1].steer.mode") &&
                 Catch::Contains("first unit has none"));
  CHECK_THAT(on_tractor("{ mode = 'self', at = 0, lock_deg = 10 }"),
             Catch::Contains("unit[1].steer.at") && Catch::Contains("already steered"));
  CHECK_THAT(on_trailer("{ mode = 'rear', ratio = 0.3 }"), Catch::Contains("first unit only"));
  CHECK_THAT(on_trailer("{ mode = 'command', gain = 0.7 }"),
             Catch::Contains("unit[2].steer.gain") && Catch::Contains("singular") &&
                 Catch::Contains("lock_deg"));
  CHECK_THAT(on_trailer("{ mode = 'self', at = 44.0 }"), Catch::Contains("needs lock_deg"));
  CHECK_THAT(on_trailer("{ mode = 'command', gain = 0.3, lock_deg = 95 }"),
             Catch::Contains("steer.lock_deg"));
  CHECK_THAT(on_trailer("{ mode = 'castor' }"), Catch::Contains("steer.mode"));
  CHECK_THAT(on_trailer("{ mode = 'command', ratio = 0.3 }"), Catch::Contains("ratio"));
  CHECK_THAT(on_trailer("{ mode = 'self', at = 40.0, lock_deg = 10 }"),
             Catch::Contains("effective rear axle"));
  CHECK_THAT(vehicle_error(header + "class = 'maybe'\n" + tractor), Catch::Contains("class"));
}

// io.plausibility: doubts about valid input (the mistakes users make), read through the vehicle
// reader, each at its key; and no shipped vehicle draws one.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <utility>

#include "offtrack/io/plausibility.hpp"
#include "offtrack/io/vehicle_file.hpp"

using offtrack::io::read_vehicle_string;

namespace {

/// A tractor-semitrailer (metres) with `tractor` and `trailer` lines added to the two units.
std::string semi(const std::string& units, const std::string& tractor, const std::string& trailer) {
  return "name = 'v'\nunits = '" + units + "'\nsource = 's'\n" +
         "[[unit]]\nwheelbase = 5.3\nwidth = 2.4\nfront_overhang = 0.9\nlength = 7.3\n" + tractor +
         "\n[[unit]]\nwheelbase = 12.2\nwidth = 2.6\nlength = 14.6\ntrack = 2.6\n" + trailer + "\n";
}

std::string all_warnings(const std::string& text) {
  std::string out;
  for (const auto& w : read_vehicle_string(text, "v.toml").warnings) out += w.text() + "\n";
  return out;
}

}  // namespace

TEST_CASE("io.plausibility.ordinary_semitrailer_has_no_doubt") {
  CHECK(all_warnings(semi("m", "track = 2.4\nhitch = 0.6", "front_overhang = 0.9")).empty());
}

TEST_CASE("io.plausibility.fifth_wheel_behind_the_axle_looks_flipped") {
  // The trailer's body reaches 1.5 m ahead of its kingpin, so 0.9 m ahead of the tractor's rear
  // axle: only a semitrailer over a fifth wheel does that, and a fifth wheel sits over or ahead
  // of the axle (+ in this convention). -0.6 m is the sign flipped.
  const std::string w =
      all_warnings(semi("m", "track = 2.4\nhitch = -0.6", "front_overhang = 1.5"));
  CHECK_THAT(w, Catch::Contains("v.toml:10:9: key 'unit[1].hitch': is -0.6 m") &&
                    Catch::Contains("fifth wheel") && Catch::Contains("is the sign flipped?"));
  // Within 0.3 m of the axle a coupling has no side; a trailer whose front stays behind the
  // axle may be on a drawbar.
  CHECK(all_warnings(semi("m", "track = 2.4\nhitch = -0.3", "front_overhang = 1.5")).empty());
  CHECK(all_warnings(semi("m", "track = 2.4\nhitch = -1", "front_overhang = 1")).empty());
}

TEST_CASE("io.plausibility.drawbar_ahead_of_the_axle_looks_flipped") {
  // The trailer starts 1 m behind its coupling (a ball or pintle hook behind the bumper).
  const std::string w = all_warnings(semi("m", "track = 2.4\nhitch = 1.5", "front_overhang = -1"));
  CHECK_THAT(w, Catch::Contains("key 'unit[1].hitch': is 1.5 m") &&
                    Catch::Contains("pintle hook") && Catch::Contains("is the sign flipped?"));
  CHECK(all_warnings(semi("m", "track = 2.4\nhitch = -1.5", "front_overhang = -1")).empty());
}

TEST_CASE("io.plausibility.coupling_far_from_its_axle") {
  const std::string w = all_warnings(semi("m", "track = 2.4\nhitch = 50", "front_overhang = 0.9"));
  CHECK_THAT(w,
             Catch::Contains("key 'unit[1].hitch': the coupling is 50 m ahead of the rear axle") &&
                 Catch::Contains("rarely more than 10 m"));
}

TEST_CASE("io.plausibility.metric_file_labelled_feet") {
  // A 2.6 m wide semitrailer written in metres under units = "ft" is 0.79 m wide: the widest
  // unit is named, once per file.
  const std::string w =
      all_warnings(semi("ft", "track = 2.4\nhitch = 0.6", "front_overhang = 0.9"));
  CHECK_THAT(w, Catch::Contains("v.toml:13:9: key 'unit[2].width': 2.6 ft in a feet file") &&
                    Catch::Contains("look like metres"));
  CHECK(w.find("look like metres") == w.rfind("look like metres"));
  // A converter dolly's 4 ft frame is not a metric width; a 2 ft wheelbase is.
  const std::string dolly =
      "name = 'v'\nunits = 'ft'\nsource = 's'\n[[unit]]\nwheelbase = 6\nwidth = 4\n"
      "front_overhang = 0\nlength = 7\ntrack = 4\n";
  CHECK(all_warnings(dolly).empty());
  const std::string short_wheelbase =
      "name = 'v'\nunits = 'ft'\nsource = 's'\n[[unit]]\nwheelbase = 2\nwidth = 7\n"
      "front_overhang = 1\nlength = 4\ntrack = 6\n";
  CHECK_THAT(all_warnings(short_wheelbase),
             Catch::Contains("key 'unit[1].wheelbase': 2 ft in a feet file"));
}

TEST_CASE("io.plausibility.feet_file_labelled_metres") {
  const std::string text =
      "name = 'v'\nunits = 'm'\nsource = 's'\n[[unit]]\nwheelbase = 20\nwidth = 8.5\n"
      "front_overhang = 4\nlength = 30\ntrack = 8.5\n";
  CHECK_THAT(all_warnings(text), Catch::Contains("key 'unit[1].width': 8.5 m in a metre file") &&
                                     Catch::Contains("look like feet"));
}

TEST_CASE("io.plausibility.track_wider_than_the_body") {
  const std::string w = all_warnings(semi("m", "track = 2.5", "front_overhang = 0.9"));
  CHECK_THAT(w, Catch::Contains("v.toml:9:9: key 'unit[1].track': is 2.5 m, wider than the body "
                                "(width = 2.4 m)"));
}

TEST_CASE("io.plausibility.path_shorter_than_the_vehicle") {
  const auto v =
      read_vehicle_string(semi("m", "track = 2.4\nhitch = 0.6", "front_overhang = 0.9"), "v.toml");
  // Laid out straight: the tractor's front (0.9 m ahead of the lead point) to the trailer's rear.
  const double length = 0.9 + (5.3 - 0.6) + (14.6 - 0.9);
  CHECK(offtrack::io::laid_out_length(v.vehicle) == Approx(length).epsilon(1e-14));
  const auto d = offtrack::io::path_length_doubt(10.0, v.vehicle, offtrack::Units::m, "p.toml");
  REQUIRE(d);
  CHECK_THAT(d->text(), Catch::StartsWith("p.toml: the path is 10 m long, shorter than the "
                                          "vehicle 'v' (19.3 m)"));
  CHECK_FALSE(offtrack::io::path_length_doubt(length, v.vehicle, offtrack::Units::m, "p.toml"));
}

TEST_CASE("io.plausibility.no_shipped_vehicle_draws_a_doubt") {
  namespace fs = std::filesystem;
  int files = 0;
  // (directory, file-name ending) of every vehicle file the project ships or tests with.
  const std::pair<const char*, std::string> sets[] = {
      {"templates/vehicles", ".toml"},
      {"tests/data/reference/cases", ".vehicle.toml"},
      {"tests/bad/files", "vehicle.toml"}};
  for (const auto& [dir, ending] : sets) {
    for (const auto& e : fs::directory_iterator(fs::path(OFFTRACK_SOURCE_DIR) / dir)) {
      const std::string name = e.path().filename().string();
      if (!name.ends_with(ending)) continue;
      const auto v = offtrack::io::read_vehicle(e.path().string());
      INFO(e.path().string());
      for (const auto& w : v.warnings) FAIL_CHECK(w.text());
      ++files;
    }
  }
  CHECK(files >= 20);
}

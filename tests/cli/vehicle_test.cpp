// cli.vehicle: `offtrack vehicle list` and `offtrack vehicle show` over the shipped library.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "offtrack/geom/theory/steady.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "run.hpp"

using offtrack::test::ft;
using offtrack::test::run;
using offtrack::test::source_file;
using offtrack::test::TempDir;

using json = nlohmann::json;

TEST_CASE("cli.vehicle.list_has_every_library_file_with_its_class") {
  TempDir tmp;
  const auto r = run(tmp, {"vehicle", "list", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(source_file("templates/vehicles")))
    files += e.path().extension() == ".toml";
  REQUIRE(j.size() == files);
  bool found = false;
  for (const auto& v : j) {
    CHECK((v["class"] == "design" || v["class"] == "checking"));
    CHECK_FALSE(v["source"].get<std::string>().empty());
    if (v["name"] == "wb-67") {
      found = true;
      CHECK(v["units"] == "ft");
      CHECK(v["length"].get<double>() == Approx(73.5).margin(1e-9));  // 2018 Table 2-4a
      CHECK(v["class"] == "design");
    }
  }
  CHECK(found);
  const auto table = run(tmp, {"vehicle", "list"});
  REQUIRE(table.code == 0);
  CHECK_THAT(table.out, Catch::Contains("wb-67") && Catch::Contains("sayers-table1"));
}

TEST_CASE("cli.vehicle.show_gives_the_lock_and_the_steady_radii_at_it") {
  TempDir tmp;
  // SU-30: a single unit, lock asin(20 / CTR) derived from the published radii.
  const auto r = run(tmp, {"vehicle", "show", "su-30", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  const auto vf = offtrack::io::read_vehicle(source_file("templates/vehicles/su-30.toml"));
  const double lock = *vf.vehicle.units[0].max_steer;
  CHECK(j["max_steer_deg"].get<double>() == Approx(lock * 180 / 3.14159265358979323846));
  const double R = 20.0 / std::sin(lock);  // ft
  CHECK(j["radius_at_lock"].get<double>() == Approx(R).epsilon(1e-12));
  REQUIRE(j["steady_axle_radii"].size() == 1);
  CHECK(j["steady_axle_radii"][0].get<double>() == Approx(std::sqrt(R * R - 400)).epsilon(1e-12));
  CHECK(j["class"] == "design");
  // WB-67 at full lock: the semitrailer has no steady circle (Sayers' eq. (3) goes negative).
  const auto text = run(tmp, {"vehicle", "show", "wb-67", "--units", "m"});
  REQUIRE(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("steering lock: 28.40 deg") && Catch::Contains("edition:") &&
                           Catch::Contains("class: design") &&
                           Catch::Contains("no steady state at full lock"));
}

TEST_CASE("cli.vehicle.unknown_name_is_bad_input_with_the_closest_name") {
  TempDir tmp;
  const auto r = run(tmp, {"vehicle", "show", "wb-76"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("no vehicle 'wb-76'") && Catch::Contains("wb-67"));
}

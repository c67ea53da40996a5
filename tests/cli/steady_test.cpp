// cli.steady: `offtrack steady` output and exit codes.
#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>

#include "offtrack/geom/theory/steady.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "run.hpp"

using offtrack::test::ft;
using offtrack::test::run;
using offtrack::test::source_file;
using offtrack::test::table1;
using offtrack::test::TempDir;

using json = nlohmann::json;

namespace {
const std::string table2 = source_file("templates/vehicles/sayers-table2.toml");
}  // namespace

TEST_CASE("cli.steady.json_keys") {
  TempDir tmp;
  const auto r = run(tmp, {"steady", "--vehicle", table2, "--radius", "41", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["radius"].get<double>() == 41.0);
  CHECK(j["feasible"] == true);
  CHECK(!j.contains("reason"));
  // The library's steady state for the same vehicle, in feet: JSON numbers round-trip, so 1e-12
  // relative covers the unit conversion.
  const auto vf = offtrack::io::read_vehicle(table2);
  const auto st = offtrack::geom::steady_state(vf.vehicle, 41 * ft);
  REQUIRE(j["axle_radii"].size() == st.axle_radii.size());
  for (std::size_t k = 0; k < st.axle_radii.size(); ++k)
    CHECK(j["axle_radii"][k].get<double>() == Approx(st.axle_radii[k] / ft).epsilon(1e-12));
  REQUIRE(j["hitch_radii"].size() == st.hitch_radii.size());
  for (std::size_t k = 0; k < st.hitch_radii.size(); ++k)
    CHECK(j["hitch_radii"][k].get<double>() == Approx(st.hitch_radii[k] / ft).epsilon(1e-12));
  CHECK(j["offtracking"].get<double>() == Approx(st.offtracking / ft).epsilon(1e-12));
  // Sayers eqs. (1)-(3): each axle radius squared drops by L^2 and each hitch adds lambda^2.
  const double r1 = std::sqrt(41.0 * 41.0 - 11.0 * 11.0);
  CHECK(j["axle_radii"][0].get<double>() == Approx(r1).epsilon(1e-12));
}

TEST_CASE("cli.steady.infeasible_is_a_result_unless_strict") {
  // Table 1 at R = 41 ft: R2^2 = 41^2 - 17.5^2 + 2.1^2 - 40^2 < 0 (Sayers: forced backward).
  TempDir tmp;
  const auto r = run(tmp, {"steady", "--vehicle", table1, "--radius", "41", "--json"});
  CHECK(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["feasible"] == false);
  CHECK(j["reason"].is_string());
  CHECK(j["offtracking"].is_null());
  CHECK_THAT(r.err, Catch::Contains("offtrack: warning: "));
  // In the file's units: the trailer's front point (the fifth wheel) runs on
  // sqrt(41^2 - 17.5^2 + 2.1^2) = 37.137 ft, shorter than its 40-ft wheelbase.
  CHECK_THAT(r.err, Catch::Contains("radius of 37.137 ft, shorter than its wheelbase 40.000 ft"));
  const auto strict = run(tmp, {"steady", "--vehicle", table1, "--radius", "41", "--strict"});
  CHECK(strict.code == 1);
}

TEST_CASE("cli.steady.units_and_table") {
  TempDir tmp;
  const auto r = run(tmp, {"steady", "--vehicle", table2, "--radius", "12.4968", "--units", "m"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("lead-point radius: 12.497 m"));
  CHECK_THAT(r.out, Catch::Contains("offtracking: "));
}

// cli.vehicle_test: `offtrack vehicle test NAME --test T` (cli/vehicle_test.hpp) over library
// vehicles: the EU annulus and § 32d StVZO from the tangent with the swing-out, the PBS
// low-speed turn, SAE J695 circles against the single unit's closed form, the sheet, bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "offtrack/io/vehicle_file.hpp"
#include "run.hpp"

using offtrack::test::run;
using offtrack::test::slurp;
using offtrack::test::source_file;
using offtrack::test::TempDir;

using json = nlohmann::json;

TEST_CASE("cli.vehicle_test.eu_annulus_16_5_m_semitrailer_passes_and_swings_out") {
  TempDir tmp;
  const auto r =
      run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "eu-annulus", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["test"] == "eu-annulus");
  CHECK(j["pass"] == true);
  CHECK(j["outer_radius"].get<double>() == Approx(12.5).margin(1e-6));
  CHECK(j["outer_limit"].get<double>() == 12.5);
  CHECK(j["inner_limit"].get<double>() == 5.3);
  // the limits of 96/53/EC are set so that it just fits: the steady margin is 0.105 m, the
  // second lap's inner radius at least that
  const double margin = j["inner_margin"].get<double>();
  CHECK(margin > 0.1);
  CHECK(margin < 0.2);
  CHECK(j["inner_radius"].get<double>() >= j["steady_inner_radius"].get<double>() - 1e-9);
  CHECK(j["swing_out"].get<double>() > 0);
  CHECK(j["swing_out"].get<double>() < 0.8);
  CHECK(j["swing_out_limit"].is_null());
  CHECK(j["guide_error"].get<double>() < 1e-6);
  CHECK(j["path"]["lead_points"].size() > 100);
  CHECK_THAT(j["source"].get<std::string>(), Catch::Contains("96/53/EC"));
  // Sayers' US semitrailer (40-ft trailer wheelbase) cannot circle inside 12.50 m.
  const auto us = run(tmp, {"vehicle", "test", "sayers-table1", "--strict"});
  CHECK(us.code == 1);
  CHECK_THAT(us.out, Catch::Contains("FAIL"));
}

TEST_CASE("cli.vehicle_test.bo_kraft_ring_width_and_swing_out_against_32d_stvzo") {
  TempDir tmp;
  const auto r =
      run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "bo-kraft", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["ring_width_limit"].get<double>() == 7.2);
  CHECK(j["ring_width"].get<double>() ==
        Approx(j["outer_radius"].get<double>() - j["inner_radius"].get<double>()).margin(1e-12));
  CHECK(j["swing_out_limit"].get<double>() == 0.8);
  CHECK(j["swing_out_limit_bus"].get<double>() == 0.6);
  CHECK(j["pass"] == true);
  const auto text = run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "bo-kraft"});
  REQUIRE(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("32d StVZO") && Catch::Contains("swing-out") &&
                           Catch::Contains("PASS"));
}

TEST_CASE("cli.vehicle_test.pbs_low_speed_swept_width") {
  TempDir tmp;
  const auto r =
      run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "pbs-low-speed", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  const double w = j["swept_width"].get<double>();
  CHECK(w == Approx(j["outer_offset"].get<double>() - j["inner_offset"].get<double>()));
  CHECK(w > 2.55);
  CHECK(j["swept_width_limit"].get<double>() == 7.0);
  CHECK(j["pass"] == (w <= 7.0));
  CHECK(j["pbs_level"].is_null());
  CHECK(j["tail_swing_limit"].is_null());
}

TEST_CASE("cli.vehicle_test.sae_turning_circle_single_unit_closed_form") {
  TempDir tmp;
  const auto r = run(
      tmp, {"vehicle", "test", "su-30", "--test", "sae-turning-circle", "--units", "ft", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  const auto vf = offtrack::io::read_vehicle(source_file("templates/vehicles/su-30.toml"));
  const auto& u = vf.vehicle.units[0];
  const double ft = 0.3048, lock = *u.max_steer, L = u.wheelbase / ft;
  const double r_rear = L / std::tan(lock);  // rear axle centre's radius, ft
  CHECK(j["kerb_to_kerb"].get<double>() ==
        Approx(2 * std::hypot(L, r_rear + 0.5 * u.track / ft)).epsilon(1e-12));
  const double X = std::max(std::abs(u.body_front_x()), std::abs(u.body_rear_x())) / ft;
  CHECK(j["wall_to_wall"].get<double>() ==
        Approx(2 * std::hypot(X, r_rear + 0.5 * u.width / ft)).epsilon(1e-12));
  CHECK(j["pass"].is_null());
  // the sheet drives it with the outer front tyre on the kerb-to-kerb circle
  const auto png = tmp.dir() / "sae.png";
  const auto sheet = run(tmp, {"vehicle", "test", "su-30", "--test", "sae-turning-circle",
                               "--sheet", png.string(), "--dpi", "50"});
  INFO("stderr: " << sheet.err);
  CHECK(sheet.code == 0);
  CHECK(std::filesystem::exists(png));
}

TEST_CASE("cli.vehicle_test.bad_input_unknown_test_and_missing_lock") {
  TempDir tmp;
  const auto typo = run(tmp, {"vehicle", "test", "su-30", "--test", "eu-anulus"});
  CHECK(typo.code == 2);
  CHECK_THAT(typo.err, Catch::Contains("unknown test 'eu-anulus'") &&
                           Catch::Contains("did you mean 'eu-annulus'"));
  const auto lock =
      run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "sae-turning-circle"});
  CHECK(lock.code == 2);
  CHECK_THAT(lock.err, Catch::Contains("eu-semitrailer-16-5.toml:") &&
                           Catch::Contains("max_steer_deg") && Catch::Contains("no"));
  const auto sheet = run(tmp, {"vehicle", "test", "su-30", "--test", "eu-annulus", "--sheet",
                               (tmp.dir() / "x.txt").string()});
  CHECK(sheet.code == 2);
  CHECK_THAT(sheet.err, Catch::Contains("--sheet"));
  CHECK_FALSE(std::filesystem::exists(tmp.dir() / "x.txt"));
}

TEST_CASE("cli.vehicle_test.sheet_is_written_whole") {
  TempDir tmp;
  const auto svg = tmp.dir() / "annulus.svg";
  const auto r = run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "eu-annulus",
                           "--sheet", svg.string()});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  REQUIRE(std::filesystem::exists(svg));
  CHECK(std::filesystem::file_size(svg) > 10000);
  const auto again = tmp.dir() / "again.svg";
  REQUIRE(run(tmp, {"vehicle", "test", "eu-semitrailer-16-5", "--test", "eu-annulus", "--sheet",
                    again.string()})
              .code == 0);
  CHECK(slurp(svg) == slurp(again));  // same input, same bytes
}

TEST_CASE("cli.vehicle_test.bo_kraft_long_rear_overhang_fails_the_swing_out") {
  TempDir tmp;
  // A rigid unit (test data) with 6.5 m behind its rear axle: the tail swings out over 0.8 m.
  const std::string file = tmp.write("tail.toml", R"(name = "long tail"
units = "m"
source = "test data"
[[unit]]
wheelbase = 4.5
width = 2.55
front_overhang = 1.0
length = 12.0
track = 2.55
)");
  const auto r = run(tmp, {"vehicle", "test", file, "--test", "bo-kraft", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["pass"] == false);
  CHECK(j["swing_out"].get<double>() > 0.8);
  CHECK(j["swing_out_margin"].get<double>() ==
        Approx(0.8 - j["swing_out"].get<double>()).margin(1e-12));
  CHECK(j["ring_width_margin"].get<double>() > 0);
  const auto strict = run(tmp, {"vehicle", "test", file, "--test", "bo-kraft", "--strict"});
  CHECK(strict.code == 1);
  CHECK_THAT(strict.out, Catch::Contains("FAIL"));
}

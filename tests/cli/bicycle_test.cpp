// cli.bicycle: `offtrack bicycle pitch` and `offtrack bicycle constraints` output and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "run.hpp"

using offtrack::test::run;
using offtrack::test::TempDir;

TEST_CASE("cli.bicycle.pitch_json") {
  TempDir tmp;
  const auto r = run(tmp, {"bicycle", "pitch", "--roll-deg", "0", "--steer-deg", "0", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  for (const char* key :
       {"\"pitch_rad\": 0.0049", "\"pitch_deg\": 0.280", "\"x6\": ",
        "\"rear_contact\": {\"x9_rad\": ", "\"front_contact\": {\"x3_rad\": ", "\"phi_rad\": 0"})
    CHECK_THAT(r.out, Catch::Contains(key));
}

TEST_CASE("cli.bicycle.pitch_table_and_params_file") {
  TempDir tmp;
  const std::string f = tmp.write("b.toml", "name = 'equal crowns'\nrear_crown_radius = 0.015\n");
  const auto r =
      run(tmp, {"bicycle", "pitch", "--roll-deg", "0", "--steer-deg", "0", "--params", f});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("bicycle: equal crowns"));
  // Equal crowns: upright pitch 0 up to the solver's rounding (1e-14 rad bound).
  const auto at = r.out.find("pitch x1:");
  REQUIRE(at != std::string::npos);
  CHECK(std::abs(std::stod(r.out.substr(at + 9))) <= 1e-14);
}

TEST_CASE("cli.bicycle.symmetric_output") {
  TempDir tmp;
  const auto a = run(tmp, {"bicycle", "pitch", "--roll-deg", "20", "--steer-deg", "35", "--json"});
  const auto b =
      run(tmp, {"bicycle", "pitch", "--roll-deg", "-20", "--steer-deg", "-35", "--json"});
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  const auto pitch = [](const std::string& s) {
    const auto i = s.find("\"pitch_rad\": ");
    return s.substr(i, s.find(',', i) - i);
  };
  CHECK(pitch(a.out) == pitch(b.out));
}

TEST_CASE("cli.bicycle.constraints_json") {
  TempDir tmp;
  const auto r =
      run(tmp, {"bicycle", "constraints", "--roll-deg", "10", "--steer-deg", "20", "--json"});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("\"columns\": [\"x1\", \"x2\", \"x3\", \"x4\", \"x5\", \"x6\", "
                                    "\"x7\", \"x8\", \"x9\"]"));
  CHECK_THAT(r.out, Catch::Contains("\"A\": ["));
  // Six rows of nine numbers; eq. (9) row: a51, 0, 0, 0, 0, 1, a57, 0, 0.
  std::size_t rows = 0;
  for (std::size_t i = r.out.find("\"A\": [");
       (i = r.out.find("\n    [", i + 1)) != std::string::npos;)
    ++rows;
  CHECK(rows == 6);
  CHECK_THAT(r.out, Catch::Contains(", 0, 0, 0, 0, 1, "));
  const auto t = run(tmp, {"bicycle", "constraints", "--roll-deg", "10", "--steer-deg", "20"});
  REQUIRE(t.code == 0);
  CHECK_THAT(t.out, Catch::Contains("A(x), rows eqs. (5)-(10)"));
}

TEST_CASE("cli.bicycle.strict_after_the_subcommand") {
  // --strict (every command's: exit 1 on a warning about the input) is `bicycle`'s option; it is
  // accepted after `pitch` or `constraints` too, where users write it. Nothing here warns: exit 0
  // and the same output as without it.
  TempDir tmp;
  for (const char* sub : {"pitch", "constraints"}) {
    INFO(sub);
    const auto plain = run(tmp, {"bicycle", sub, "--roll-deg", "5", "--steer-deg", "10"});
    REQUIRE(plain.code == 0);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"bicycle", sub, "--roll-deg", "5", "--steer-deg", "10",
                                   "--strict"},
          std::vector<std::string>{"bicycle", sub, "--strict", "--roll-deg", "5", "--steer-deg",
                                   "10"},
          std::vector<std::string>{"bicycle", "--strict", sub, "--roll-deg", "5", "--steer-deg",
                                   "10"}}) {
      const auto r = run(tmp, args);
      INFO("stderr: " << r.err);
      CHECK(r.code == 0);
      CHECK(r.out == plain.out);
    }
  }
  // An option neither knows is still a usage error.
  const auto bogus =
      run(tmp, {"bicycle", "pitch", "--roll-deg", "0", "--steer-deg", "0", "--strictly"});
  CHECK(bogus.code == 2);
  CHECK_THAT(bogus.err, Catch::Contains("--strictly"));
}

TEST_CASE("cli.bicycle.bad_input_exits_2") {
  TempDir tmp;
  const auto flat = run(tmp, {"bicycle", "pitch", "--roll-deg", "90", "--steer-deg", "0"});
  CHECK(flat.code == 2);
  CHECK_THAT(flat.err, Catch::Contains("--roll-deg") && Catch::Contains("no contact solution"));
  const auto nan = run(tmp, {"bicycle", "pitch", "--roll-deg", "nan", "--steer-deg", "0"});
  CHECK(nan.code == 2);
  CHECK_THAT(nan.err, Catch::Contains("--roll-deg"));
  const auto steer = run(tmp, {"bicycle", "constraints", "--roll-deg", "0", "--steer-deg", "200"});
  CHECK(steer.code == 2);
  CHECK_THAT(steer.err, Catch::Contains("--steer-deg"));
  const std::string bad =
      tmp.write("bad.toml", "front_wheel_radius = 0.35\nfront_crown_radius = 0.4\n");
  const auto file =
      run(tmp, {"bicycle", "pitch", "--roll-deg", "0", "--steer-deg", "0", "--params", bad});
  CHECK(file.code == 2);
  CHECK_THAT(file.err, Catch::Contains("bad.toml:2:") && Catch::Contains("front_crown_radius"));
  const auto radius = run(tmp, {"bicycle", "pitch", "--roll-deg", "0", "--steer-deg", "0",
                                "--params", tmp.write("r.toml", "rear_wheel_radius = -1\n")});
  CHECK(radius.code == 2);
  CHECK_THAT(radius.err, Catch::Contains("r.toml:1:") && Catch::Contains("rear_wheel_radius"));
  const auto missing = run(tmp, {"bicycle", "pitch", "--steer-deg", "0"});
  CHECK(missing.code == 2);
  const auto none = run(tmp, {"bicycle"});
  CHECK(none.code == 2);
}

TEST_CASE("cli.bicycle.yaw_reduced_modulo_360") {
  // Issue 25: --yaw-deg 1e20 was converted to radians unreduced, and its matrix differed from
  // that of its residue (1e20 mod 360 = 280, exactly) by up to 1.34. Reduced first (exactly, by
  // fmod), both give the same configuration x and the same matrix A, to the last digit.
  TempDir tmp;
  const auto big = run(tmp, {"bicycle", "constraints", "--roll-deg", "5", "--steer-deg", "10",
                             "--yaw-deg", "1e20", "--json"});
  const auto residue = run(tmp, {"bicycle", "constraints", "--roll-deg", "5", "--steer-deg", "10",
                                 "--yaw-deg", "280", "--json"});
  REQUIRE(big.code == 0);
  REQUIRE(residue.code == 0);
  REQUIRE(std::fmod(1e20, 360.0) == 280.0);
  const auto from_x = [](const std::string& s) { return s.substr(s.find("\"x\":")); };
  REQUIRE(big.out.find("\"x\":") != std::string::npos);
  CHECK(from_x(big.out) == from_x(residue.out));
}

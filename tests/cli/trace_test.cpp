// cli.trace: good runs of `offtrack trace`.
#include <catch2/catch.hpp>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run.hpp"

using offtrack::test::run;
using offtrack::test::source_file;
using offtrack::test::table1;
using offtrack::test::TempDir;
using offtrack::test::turn90;

using json = nlohmann::json;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("cli.trace.sayers_table1_90_degree_turn_to_csv") {
  TempDir tmp;
  const auto r = run(tmp, {"trace", "--vehicle", table1, "--path", turn90});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const auto l = lines(r.out);
  REQUIRE(!l.empty());
  CHECK(l[0] ==
        "s,lead_x,lead_y,lead_heading,axle1_x,axle1_y,heading1,axle2_x,axle2_y,heading2,"
        "articulation1");
  // 60 ft straight + 41 ft * pi/2 = 124.40 ft: s = 0, 1, ..., 124 and the end.
  CHECK(l.size() == 1 + 125 + 1);
  CHECK_THAT(l[1], Catch::StartsWith("0,0,-60,90,"));
  CHECK_THAT(l.back(), Catch::StartsWith("124.40264939859075,"));
}

TEST_CASE("cli.trace.step_and_units") {
  TempDir tmp;
  const auto r = run(tmp, {"trace", "--vehicle", table1, "--path", turn90, "--step", "10",
                           "--units", "m", "--method", "sayers"});
  REQUIRE(r.code == 0);
  const auto l = lines(r.out);
  // 124.40 ft = 37.918 m: s = 0, 10, 20, 30 and the end.
  CHECK(l.size() == 1 + 4 + 1);
  CHECK_THAT(l[2], Catch::StartsWith("10,"));
  CHECK_THAT(l[1], Catch::StartsWith("0,0,-18.288,90,"));
}

TEST_CASE("cli.trace.json_form") {
  TempDir tmp;
  const auto r = run(
      tmp, {"trace", "--vehicle", table1, "--path", turn90, "--format", "json", "--step", "50"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);  // throws (fails) on malformed JSON, NaN or inf
  CHECK(j["method"] == "adaptive");
  CHECK(j["units"] == "ft");
  const json& columns = j["columns"];
  REQUIRE(columns.size() >= 4);
  CHECK(columns[0] == "s");
  CHECK(columns[1] == "lead_x");
  CHECK(columns[2] == "lead_y");
  CHECK(columns[3] == "lead_heading");
  // Every row has one value per column; the first is the path's start (0, -60) heading north,
  // exactly as the path file gives it; s steps by 50 ft.
  const json& rows = j["rows"];
  REQUIRE(rows.size() >= 2);
  for (const json& row : rows) CHECK(row.size() == columns.size());
  CHECK(rows[0][0].get<double>() == 0.0);
  CHECK(rows[0][1].get<double>() == 0.0);
  CHECK(rows[0][2].get<double>() == -60.0);
  CHECK(rows[0][3].get<double>() == 90.0);
  CHECK(rows[1][0].get<double>() == 50.0);
  CHECK(j["events"].is_array());
  CHECK(j["notes"].is_array());
}

TEST_CASE("cli.trace.output_file_is_written_atomically") {
  TempDir tmp;
  const auto out = tmp.path("trace.csv");
  const auto r = run(tmp, {"trace", "--vehicle", table1, "--path", turn90, "-o", out});
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  CHECK_THAT(offtrack::test::slurp(out), Catch::StartsWith("s,lead_x,"));
  CHECK(tmp.entries() == 1);  // the output, no temporary
  // Run again over it: replaced whole.
  const auto again = run(tmp, {"trace", "--vehicle", table1, "--path", turn90, "-o", out});
  CHECK(again.code == 0);
  CHECK(tmp.entries() == 1);
}

TEST_CASE("cli.trace.refuses_to_overwrite_an_input") {
  TempDir tmp;
  const auto v = tmp.write("v.toml", offtrack::test::slurp(table1));
  const auto p = tmp.write("p.toml", offtrack::test::slurp(turn90));
  const auto before = offtrack::test::slurp(p);
  const auto r = run(tmp, {"trace", "--vehicle", v, "--path", p, "-o", p});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("option '-o': refusing to overwrite input file"));
  CHECK(offtrack::test::slurp(p) == before);
  CHECK(tmp.entries() == 2);
}

TEST_CASE("cli.trace.lock_exceeded_is_traced_with_a_warning") {
  // Steering 17.5 ft round 41 ft needs about 25 degrees; a 20-degree lock is exceeded.
  TempDir tmp;
  std::string vehicle = offtrack::test::slurp(table1);
  const std::string anchor = "track = 8.0\n";
  vehicle.replace(vehicle.find(anchor), anchor.size(), anchor + "max_steer_deg = 20\n");
  const auto v = tmp.write("v.toml", vehicle);
  const auto r = run(tmp, {"trace", "--vehicle", v, "--path", turn90, "--format", "json"});
  INFO("stderr: " << r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("offtrack: warning: steering lock exceeded"));
  CHECK_THAT(r.out, Catch::Contains("\"kind\": \"steering_lock\""));
  CHECK_THAT(r.out, Catch::Contains("\"limit_deg\": 20"));
}

TEST_CASE("cli.trace.every_template_maneuver_runs") {
  TempDir tmp;
  for (const char* m : {"sayers-fig11-90", "sayers-fig11-180", "sayers-fig11-270",
                        "sayers-fig11-360", "sayers-fig13-1080"}) {
    for (const char* v : {"sayers-table1", "sayers-table2"}) {
      INFO(m << " " << v);
      const auto r = run(
          tmp, {"trace", "--vehicle", source_file(std::string("templates/vehicles/") + v + ".toml"),
                "--path", source_file(std::string("templates/maneuvers/") + m + ".toml"), "--step",
                "10"});
      CHECK(r.code == 0);
    }
  }
}

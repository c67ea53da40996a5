// The plan as input, end to end (issue "the vehicle in the plan"): the test intersection of
// tests/data/plan (drawn with ezdxf by make_intersection.py), a path from its centreline, WB-67
// and SU-30 with 0.5 m clearance; conflicts checked against shapely (check_conflicts.py: the
// greatest intrusion agrees within 3 mm = 1 mm search bound + 1 mm Clipper arc tolerance + 0.5 mm
// flattening + shapely's buffer, and the entities are the same), none
// with the 50 m returns; backing a semitrailer into the bay guided by its rear axle; bad input.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "run.hpp"

using namespace offtrack::test;

namespace {

/// A python3 with ezdxf and shapely: the one on PATH, else Debian's.
std::string shapely_python() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c 'import ezdxf, shapely' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

std::vector<std::string> plan_args(const std::string& vehicle, const std::string& dxf) {
  return {"--vehicle",   source_file("templates/vehicles/" + vehicle + ".toml"),
          "--path",      source_file("tests/data/plan/turn-right.toml"),
          "--plan",      source_file("tests/data/plan/" + dxf),
          "--obstacles", "KERB,ISLAND",
          "--clearance", "0.5"};
}

/// Runs analyze and envelope on one case and the shapely check; returns analyze's JSON.
std::string check_case(const std::string& vehicle, const std::string& dxf) {
  TempDir tmp;
  const std::string py = shapely_python();
  INFO("the plan tests need python3-ezdxf and python3-shapely");
  REQUIRE(!py.empty());
  std::vector<std::string> a = {"analyze", "--json", "-o", tmp.path("a.json")};
  std::vector<std::string> e = {"envelope", "-o", tmp.path("e.geojson")};
  for (const auto& x : plan_args(vehicle, dxf)) a.push_back(x), e.push_back(x);
  REQUIRE(run(tmp, a).code == 0);
  REQUIRE(run(tmp, e).code == 0);
  const std::string cmd =
      py + " " + shell_quote(source_file("tests/data/plan/check_conflicts.py")) + " " +
      shell_quote(tmp.path("e.geojson")) + " " + shell_quote(tmp.path("a.json")) + " " +
      shell_quote(source_file("tests/data/plan/" + dxf)) + " KERB,ISLAND 0.5 0.003 > " +
      shell_quote(tmp.path("check.txt"));
  const int status = std::system(cmd.c_str());
  INFO(slurp(tmp.path("check.txt")));
  CHECK(status == 0);
  return slurp(tmp.path("a.json"));
}

}  // namespace

TEST_CASE("cli.plan.wb67_crosses_the_12m_return", "[cli]") {
  const std::string report = check_case("wb-67", "intersection-r12.dxf");
  CHECK(report.find("\"handle\": \"38\"") != std::string::npos);  // the south-west return
  CHECK(report.find("\"layer\": \"KERB\"") != std::string::npos);
}

TEST_CASE("cli.plan.su30_crosses_the_12m_return", "[cli]") {
  const std::string report = check_case("su-30", "intersection-r12.dxf");
  CHECK(report.find("\"handle\": \"38\"") != std::string::npos);
}

TEST_CASE("cli.plan.both_fit_the_50m_returns", "[cli]") {
  for (const char* v : {"wb-67", "su-30"}) {
    const std::string report = check_case(v, "intersection-r50.dxf");
    CHECK(report.find("\"conflicts\": []") != std::string::npos);
  }
}

TEST_CASE("cli.plan.strict_exits_1_on_a_conflict", "[cli]") {
  TempDir tmp;
  std::vector<std::string> a = {"analyze", "--strict"};
  for (const auto& x : plan_args("wb-67", "intersection-r12.dxf")) a.push_back(x);
  const RunResult r = run(tmp, a);
  CHECK(r.code == 1);
  CHECK(r.out.find("1 conflict") != std::string::npos);
  std::vector<std::string> b = {"analyze", "--strict"};
  for (const auto& x : plan_args("wb-67", "intersection-r50.dxf")) b.push_back(x);
  const RunResult ok = run(tmp, b);
  CHECK(ok.code == 0);
  CHECK(ok.out.find("fits") != std::string::npos);
}

TEST_CASE("cli.plan.semitrailer_backs_into_the_bay", "[cli]") {
  TempDir tmp;
  const RunResult r =
      run(tmp, {"analyze", "--json", "--vehicle", source_file("tests/data/plan/wb-67-steer.toml"),
                "--path", source_file("tests/data/plan/back-in.toml")});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("guide = rear") != std::string::npos);
  // The oracle note: the solved lead path, driven, keeps the rear axle on the drawn path.
  const auto at = r.out.find("within ");
  REQUIRE(at != std::string::npos);
  CHECK(std::strtod(r.out.c_str() + at + 7, nullptr) < 1e-6);
}

TEST_CASE("cli.plan.bad_input", "[cli]") {
  TempDir tmp;
  const std::string v = source_file("templates/vehicles/su-30.toml");
  auto path_to = [&](const std::string& follow) {
    return tmp.write("p.toml", "units = \"m\"\n[[segment]]\nfollow = " + follow + "\n");
  };
  auto analyze = [&](const std::string& path) {
    return run(tmp, {"analyze", "--vehicle", v, "--path", path});
  };
  const std::string dxf = source_file("tests/data/plan/intersection-r12.dxf");
  tmp.write("plan.dxf", slurp(dxf));
  // A layer that does not exist: the layers that do are listed.
  RunResult r = analyze(path_to("{ file = \"plan.dxf\", layer = \"CL\" }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("no shapes on layer 'CL'") != std::string::npos);
  CHECK(r.err.find("BAY, BAY_PATH, CENTRELINE, ISLAND, KERB") != std::string::npos);
  CHECK(r.err.find("p.toml:3:10") != std::string::npos);
  // Not a DXF.
  tmp.write("junk.dxf", "hello\n");
  r = analyze(path_to("{ file = \"junk.dxf\", layer = \"X\" }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("neither an ASCII DXF") != std::string::npos);
  // An empty plan.
  tmp.write("empty.geojson", R"({"type": "FeatureCollection", "units": "m", "features": []})");
  r = analyze(path_to("{ file = \"empty.geojson\", layer = \"0\" }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("is empty") != std::string::npos);
  // Units unknown: GeoJSON without a "units" member.
  tmp.write(
      "nounits.geojson",
      R"({"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[0, 0], [9, 0]]}})");
  r = analyze(path_to("{ file = \"nounits.geojson\", layer = \"0\" }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("does not say its length unit") != std::string::npos);
  // A broken chain: the two vertices are named.
  tmp.write("gap.geojson", R"({"type": "FeatureCollection", "units": "m", "features": [
    {"type": "Feature", "properties": {"layer": "CL"},
     "geometry": {"type": "LineString", "coordinates": [[0, 0], [10, 0]]}},
    {"type": "Feature", "properties": {"layer": "CL"},
     "geometry": {"type": "LineString", "coordinates": [[10.01, 0], [20, 0]]}}]})");
  r = analyze(path_to("{ file = \"gap.geojson\", layer = \"CL\" }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("gap of 0.0100 m between vertex 2 of LineString feature 0") !=
        std::string::npos);
  CHECK(r.err.find("vertex 1 of LineString feature 1") != std::string::npos);
  // A kink: corners = "error" names the vertex and its plan coordinates.
  r = analyze(path_to("{ points = [[0, 0], [10, 0], [10, 10]] }"));
  CHECK(r.code == 2);
  CHECK(r.err.find("vertex 2 of the inline points at (10.000, 0.000) m") != std::string::npos);
  CHECK(r.err.find("turns 90.000 deg") != std::string::npos);
  // --strict output nothing half written on bad input.
  r = run(tmp, {"analyze", "--vehicle", v, "--path", source_file("tests/data/plan/turn-right.toml"),
                "--plan", tmp.path("junk.dxf"), "--obstacles", "KERB", "-o", tmp.path("out.txt")});
  CHECK(r.code == 2);
  CHECK(!fs::exists(tmp.path("out.txt")));
}

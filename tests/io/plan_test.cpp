// Plan readers (io/plan.hpp): the test intersection (DXF, drawn by ezdxf) and GeoJSON.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "offtrack/io/plan.hpp"

using namespace offtrack;

namespace {
std::string data(const std::string& name) {
  return std::string(OFFTRACK_SOURCE_DIR) + "/tests/data/plan/" + name;
}
}  // namespace

TEST_CASE("io.plan.dxf_layers_handles_units_origin", "[io]") {
  const io::Plan p = io::read_plan(data("intersection-r12.dxf"));
  CHECK(p.units == "m");
  CHECK(p.layers == std::vector<std::string>{"BAY", "BAY_PATH", "CENTRELINE", "ISLAND", "KERB"});
  // Local origin: the extent's lower-left corner rounded down to 1000 units.
  CHECK(p.origin.x() == 611000.0);
  CHECK(p.origin.y() == 4809000.0);
  const auto kerb = p.on_layer("KERB", {}, "layer");
  REQUIRE(kerb.size() == 10);  // the LWPOLYLINE and 3 x (2 LINE + ARC)
  CHECK(kerb[0]->handle == "38");
  CHECK(kerb[0]->entity == "LWPOLYLINE");
  REQUIRE(kerb[0]->points.size() == 4);
  // (612000 - 16, 4810000 - 4) exactly: millimetres kept at state-plane coordinates.
  CHECK(kerb[0]->points[1].x() + p.origin.x() == 612000.0 - 16.0);
  CHECK(kerb[0]->points[1].y() + p.origin.y() == 4810000.0 - 4.0);
  CHECK(kerb[0]->bulges[1] == Approx(-std::tan(3.141592653589793 / 8)));
  // An ARC becomes two vertices and one bulge; the island is closed.
  const auto centre = p.on_layer("CENTRELINE", {}, "layer");
  REQUIRE(centre.size() == 3);
  CHECK(centre[2]->entity == "ARC");
  CHECK(centre[2]->bulges[0] == Approx(std::tan(3.141592653589793 / 8)));
  CHECK(p.on_layer("ISLAND", {}, "layer")[0]->closed);
}

TEST_CASE("io.plan.missing_layer_lists_the_layers", "[io]") {
  const io::Plan p = io::read_plan(data("intersection-r12.dxf"));
  try {
    (void)p.on_layer("KERBS", {"t.toml", 3, 7}, "follow.layer");
    FAIL("no error");
  } catch (const offtrack::InputError& e) {
    const std::string w = e.what();
    CHECK(w.find("t.toml:3:7") != std::string::npos);
    CHECK(w.find("BAY, BAY_PATH, CENTRELINE, ISLAND, KERB") != std::string::npos);
  }
}

TEST_CASE("io.plan.geojson", "[io]") {
  const auto file = std::filesystem::temp_directory_path() / "offtrack-io-plan.geojson";
  std::ofstream(file) << R"({"type": "FeatureCollection", "units": "ft", "features": [
    {"type": "Feature", "properties": {"layer": "KERB"},
     "geometry": {"type": "MultiLineString", "coordinates": [[[2000000.5, 1], [2000010, 1]], [[0, 0], [1, 1]]]}},
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [4, 0], [4, 4], [0, 0]]]}}]})";
  const io::Plan p = io::read_plan(file.string());
  CHECK(p.units == "ft");
  CHECK(p.metres_per_unit == 0.3048);
  REQUIRE(p.shapes.size() == 3);
  CHECK(p.shapes[0].handle == "feature 0");
  CHECK(p.shapes[2].layer == "0");
  CHECK(p.shapes[2].closed);
  CHECK(p.shapes[2].points.size() == 3);  // the repeated closing position dropped
  CHECK(p.shapes[0].points[0].x() + p.origin.x() == Approx(2000000.5 * 0.3048).epsilon(1e-15));
  // Unknown units given explicitly: an error naming the choices.
  CHECK_THROWS_WITH(io::read_plan(file.string(), std::string("yd")),
                    Catch::Contains("use m, mm, cm, ft, in or us_ft"));
  std::filesystem::remove(file);
}

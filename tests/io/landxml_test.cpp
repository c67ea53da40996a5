// LandXML alignments (io/landxml_reader.hpp) against the files' own coordinates: the test files
// (tests/data/landxml/make_alignments.py) hold each element's Start, End, Center and PI computed
// independently in 40-digit arithmetic (clothoids by quadrature). The path Offtrack builds from
// the lengths, radii and rotations alone must pass through every one of them to 1e-6 m.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "offtrack/io/follow_path.hpp"
#include "offtrack/io/landxml_reader.hpp"
#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

using namespace offtrack;
using geom::Vec2;

namespace {

std::string data(const std::string& name) {
  return std::string(OFFTRACK_SOURCE_DIR) + "/tests/data/landxml/" + name;
}

io::Alignment read(const std::string& file, const std::string& name,
                   std::optional<double> from = {}, std::optional<double> to = {}) {
  return io::read_landxml_alignment({data(file), name, from, to, {}, "segment[1].follow"});
}

/// Every element's start and end on the path, to `tol` metres.
void check_elements(const io::Alignment& a, double tol) {
  REQUIRE(a.elements.size() == a.path.size());
  for (std::size_t i = 0; i < a.elements.size(); ++i) {
    const io::AlignmentElement& e = a.elements[i];
    INFO("element " << i + 1 << " (" << e.kind << ")");
    CHECK(a.path.segment_start(i) == Approx(e.s).margin(1e-9));
    const Vec2 p0 = a.origin + a.path.at(e.s).position;
    const Vec2 p1 = a.origin + a.path.at(a.path.segment_start(i + 1)).position;
    CHECK((p0 - e.start).norm() < tol);
    CHECK((p1 - e.end).norm() < tol);
  }
}

}  // namespace

TEST_CASE("io.landxml.metric_line_clothoid_curve_clothoid_line", "[io]") {
  const io::Alignment a = read("metric.xml", "Main St");
  CHECK(a.metres_per_unit == 1.0);
  REQUIRE(a.path.size() == 5);
  // Northing first in the file: "4810123.456 612345.678" is easting 612345.678.
  CHECK(a.origin.x() == 612345.678);
  CHECK(a.origin.y() == 4810123.456);
  CHECK(a.path.start().heading == Approx(geom::rad(60)).margin(1e-12));
  // Right-hand (cw) curve of 250 m: facing curvature -1/250; the clothoids ramp to and from it.
  CHECK(a.path.segment(2).kind == geom::SegmentKind::arc);
  CHECK(a.path.segment(2).kappa_from == Approx(-1.0 / 250).margin(1e-15));
  CHECK(a.path.segment(1).kind == geom::SegmentKind::spiral);
  CHECK(a.path.segment(1).kappa_from == 0.0);
  CHECK(a.path.segment(1).kappa_to == Approx(-1.0 / 250).margin(1e-15));
  CHECK(a.path.segment(3).kappa_to == 0.0);
  CHECK(a.length == Approx(490).margin(1e-9));  // the file's Alignment length
  CHECK(a.start_station == 0.0);
  check_elements(a, 1e-6);
}

TEST_CASE("io.landxml.ccw_curve_and_station_start", "[io]") {
  const io::Alignment a = read("metric.xml", "Side Rd");
  REQUIRE(a.path.size() == 3);
  CHECK(a.path.segment(1).kappa_from == Approx(1.0 / 35).margin(1e-15));  // ccw: left
  CHECK(a.start_station == 1000.0);
  check_elements(a, 1e-6);
}

TEST_CASE("io.landxml.us_survey_feet", "[io]") {
  const io::Alignment a = read("imperial.xml", "Route 9");
  CHECK(a.metres_per_unit == 1200.0 / 3937.0);
  // Route 9 starts at N 600000, E 2000000 US survey feet.
  CHECK(a.origin.x() == Approx(2000000 * 1200.0 / 3937.0).margin(1e-9));
  CHECK(a.origin.y() == Approx(600000 * 1200.0 / 3937.0).margin(1e-9));
  CHECK(a.length == Approx(260).margin(1e-9));
  CHECK(a.path.segment(2).kappa_from == Approx(1.0 / 180).margin(1e-15));
  check_elements(a, 1e-6);
}

TEST_CASE("io.landxml.station_range_cuts_the_path", "[io]") {
  const io::Alignment whole = read("metric.xml", "Main St");
  // From inside the first clothoid (station 150) to inside the curve (station 250).
  const io::Alignment a = read("metric.xml", "Main St", 150.0, 250.0);
  CHECK(a.start_station == 150.0);
  CHECK(a.path.length() == Approx(100).margin(1e-12));
  REQUIRE(a.path.size() == 2);
  CHECK(a.path.segment(0).kappa_from == Approx(-30.0 / 60 / 250).margin(1e-15));
  CHECK(a.path.segment(0).kappa_to == Approx(-1.0 / 250).margin(1e-15));
  for (double s : {0.0, 15.0, 30.0, 64.0, 100.0}) {
    const Vec2 p = a.origin + a.path.at(s).position;
    const Vec2 q = whole.origin + whole.path.at(150 + s).position;
    CHECK((p - q).norm() < 1e-9);
    CHECK(a.path.at(s).heading == Approx(whole.path.at(150 + s).heading).margin(1e-12));
  }
  // The curve's end point is still where the file says.
  const io::Alignment tail = read("metric.xml", "Main St", 180.0, 330.0);
  CHECK((tail.origin + tail.path.at(150).position - whole.elements[2].end).norm() < 1e-6);
}

TEST_CASE("io.landxml.errors_name_what_is_wrong", "[io]") {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.message() + " | " + e.hint();
    }
    return std::string("no error");
  };
  const std::string missing = message([] { read("metric.xml", "Main Street"); });
  CHECK(missing.find("no alignment 'Main Street'") != std::string::npos);
  CHECK(missing.find("'Main St', 'Side Rd'") != std::string::npos);
  CHECK(message([] {
          read("metric.xml", "Main St", 0.0, 600.0);
        }).find("station 600.000 is outside alignment 'Main St' (stations 0.000 to 490.000)") !=
        std::string::npos);
  CHECK(message([] { read("metric.xml", "Side Rd", 10.0); }).find("station 10.000 is outside") !=
        std::string::npos);
  CHECK(message([] { read("metric.xml", "Main St", 200.0, 100.0); }).find("is empty") !=
        std::string::npos);
}

TEST_CASE("io.landxml.path_file_follows_an_alignment", "[io]") {
  // A path file naming the alignment (relative to itself) gives the alignment's exact path.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "offtrack-landxml-follow";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(data("metric.xml"), dir / "road.xml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string p = (dir / "p.toml").string();
  std::ofstream(p) << "units = \"m\"\n[[segment]]\nfollow = { file = \"road.xml\", alignment = "
                      "\"Main St\", from_station = 100, to_station = 400 }\n";
  io::PathFile pf = io::read_path(p);
  const io::VehicleFile v =
      io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/su-30.toml");
  io::resolve(pf, v, p);
  const io::Alignment a = read("metric.xml", "Main St", 100.0, 400.0);
  CHECK(pf.path.length() == Approx(300).margin(1e-9));
  CHECK((pf.origin + pf.path.at(0).position - (a.origin + a.path.at(0).position)).norm() < 1e-9);
  CHECK((pf.origin + pf.path.at(300).position - (a.origin + a.path.at(300).position)).norm() <
        1e-9);
  // reverse = true: backing along it (as for a plan polyline): the same ground track, the
  // vehicle facing against the travel, so the facing heading is turned by pi and each facing
  // curvature changes sign.
  std::ofstream(p) << "units = \"m\"\n[[segment]]\nfollow = { file = \"road.xml\", alignment = "
                      "\"Main St\" }\nreverse = true\n";
  io::PathFile back = io::read_path(p);
  io::resolve(back, v, p);
  const io::Alignment whole = read("metric.xml", "Main St");
  CHECK(back.path.segment(2).direction == -1);
  CHECK(back.path.segment(2).kappa_from == Approx(1.0 / 250).margin(1e-15));
  CHECK(back.path.start().heading == Approx(geom::rad(60) + geom::pi).margin(1e-12));
  for (std::size_t i = 0; i < whole.elements.size(); ++i) {
    const double s_end = whole.path.segment_start(i + 1);
    CHECK((back.origin + back.path.at(s_end).position - whole.elements[i].end).norm() < 1e-6);
  }
  std::filesystem::remove_all(dir);
}

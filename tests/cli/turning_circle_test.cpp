// cli.turning_circle: design turns given by a turning circle or a cramp angle
// ([design_turn] turning_circle / cramp_angle_deg): the CTR solved and printed back, bad circles.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/io/vehicle_file.hpp"
#include "run.hpp"

using offtrack::test::ft;
using offtrack::test::run;
using offtrack::test::source_file;
using offtrack::test::TempDir;

namespace {

std::string su30_turn(const std::string& spec) {
  return "title = 't'\nunits = 'ft'\nvehicle = '" + source_file("templates/vehicles/su-30.toml") +
         "'\n[design_turn]\n" + spec + "\nangle_deg = 90\n";
}

}  // namespace

TEST_CASE("cli.turning_circle.kerb_to_kerb_solves_back_the_ctr") {
  // The kerb-to-kerb circle of the SU-30 on CTR 38.0 ft (its outer front wheel, design_turn.hpp):
  // given as a diameter, the CTR comes back and is printed.
  const auto vf = offtrack::io::read_vehicle(source_file("templates/vehicles/su-30.toml"));
  const double rw = offtrack::geom::outer_wheel_radius_for_ctr(vf.vehicle.units[0], 38.0 * ft);
  TempDir tmp;
  char d[64];
  std::snprintf(d, sizeof d, "%.17g", 2 * rw / ft);
  const auto t =
      tmp.write("t.toml", su30_turn(std::string("turning_circle = { kerb_to_kerb = ") + d + " }"));
  const auto r = run(tmp, {"analyze", t});
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("CTR 38.000 ft solved from the kerb-to-kerb turning circle"));
  CHECK_THAT(r.out, Catch::Contains("centreline turning radius      38.000 ft"));
}

TEST_CASE("cli.turning_circle.too_small_a_circle_is_bad_input_in_the_file_s_units") {
  TempDir tmp;
  const auto t = tmp.write("t.toml", su30_turn("turning_circle = { wall_to_wall = 40 }"));
  const auto r = run(tmp, {"analyze", t});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("t.toml:5:") &&
                        Catch::Contains("design_turn.turning_circle.wall_to_wall") &&
                        Catch::Contains("40.000 ft is smaller than the vehicle allows"));
  const auto both = tmp.write("b.toml", su30_turn("ctr = 38.0\ncramp_angle_deg = 35"));
  CHECK_THAT(run(tmp, {"analyze", both}).err, Catch::Contains("give one radius specification"));
}

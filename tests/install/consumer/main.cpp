// Links the installed offtrack::geom and offtrack::io: a path of a straight and a quarter circle,
// and a one-unit vehicle read from TOML text. Exit 0 when the path length is 10 + 15 pi/2 m to
// 1e-12 m and the vehicle has one unit.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/io/vehicle_file.hpp"

int main() {
  using namespace offtrack;
  const geom::Path path(
      {}, {geom::make_straight(10.0), geom::make_arc(15.0, std::numbers::pi / 2, true)});
  const double expected = 10.0 + 15.0 * std::numbers::pi / 2;
  std::printf("path length %.12f m (expected %.12f m)\n", path.length(), expected);
  if (std::abs(path.length() - expected) > 1e-12) return 1;

  const io::VehicleFile car = io::read_vehicle_string(R"(name = "car"
units = "m"
source = "consumer test"
[[unit]]
wheelbase = 2.7
width = 1.8
length = 4.5
track = 1.6
front_overhang = 0.9
)",
                                                      "car.toml");
  std::printf("vehicle %s: %zu unit(s)\n", car.vehicle.name.c_str(), car.vehicle.size());
  return car.vehicle.size() == 1 ? 0 : 1;
}

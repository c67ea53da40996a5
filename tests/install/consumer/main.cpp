// Links only the installed offtrack::geom, with the headers spelt as a library user spells them:
// a path of a straight and a quarter circle, and the steady state of a one-unit vehicle on a
// circle. Exit 0 when the path length is 10 + 15 pi/2 m to 1e-12 m and the rear axle's steady
// radius is sqrt(R^2 - L^2) (Sayers 1986 eq. 1) to 1e-12 m.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <offtrack/geom/path/path.hpp>
#include <offtrack/geom/theory/steady.hpp>
#include <offtrack/geom/vehicle/vehicle.hpp>
#include <offtrack/version.hpp>

int main() {
  using namespace offtrack;
  std::printf("offtrack %s (%d)\n", OFFTRACK_VERSION, offtrack::version_number);
  const geom::Path path(
      {}, {geom::make_straight(10.0), geom::make_arc(15.0, std::numbers::pi / 2, true)});
  const double expected = 10.0 + 15.0 * std::numbers::pi / 2;
  std::printf("path length %.12f m (expected %.12f m)\n", path.length(), expected);
  if (std::abs(path.length() - expected) > 1e-12) return 1;

  geom::Vehicle car;
  car.name = "car";
  geom::Unit body;
  body.wheelbase = 2.7;
  body.width = 1.8;
  body.length = 4.5;
  body.track = 1.6;
  body.front_overhang = 0.9;
  car.units.push_back(body);
  const geom::SteadyState s = geom::steady_state(car, 15.0);
  const double rear = std::sqrt(15.0 * 15.0 - 2.7 * 2.7);
  std::printf("rear axle steady radius %.12f m (expected %.12f m)\n", s.axle_radii.at(0), rear);
  return std::abs(s.axle_radii.at(0) - rear) <= 1e-12 ? 0 : 1;
}

// Benchmark (not a test): the swept path (geom::sweep) of Sayers' Table 1 tractor-semitrailer on a
// 60-ft approach and a 41-ft 180-degree right turn (Sayers 1986 Fig. 11 geometry) at the default
// 5 mm tolerance. Prints samples, polygons, area, and the median and minimum of 7 runs.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/vehicle_file.hpp"

using namespace offtrack;

int main() {
  constexpr double ft = 0.3048;
  const geom::Vehicle v =
      io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/sayers-table1.toml")
          .vehicle;
  const geom::Path path({{0, -60 * ft}, geom::pi / 2},
                        {geom::make_straight(60 * ft), geom::make_arc(41 * ft, geom::pi, false)});
  geom::SolveOptions o;
  o.tolerance = 1e-9;
  const geom::Trajectory t = geom::solve(v, path, o);
  geom::SweptPath sw;
  std::vector<double> ms;
  for (int i = 0; i < 7; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    sw = geom::sweep(t);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  fmt::print("sweep: Sayers Table 1, 60 ft approach + 41 ft 180 deg, tolerance 5 mm\n");
  fmt::print("{:>8} {:>9} {:>12} {:>11} {:>8}\n", "samples", "polygons", "area (m^2)", "median ms",
             "min ms");
  fmt::print("{:>8} {:>9} {:>12.3f} {:>11.2f} {:>8.2f}\n", sw.samples.size(), sw.envelope.size(),
             sw.area, ms[3], ms[0]);
}

// Benchmark (not a test): the swept path (geom::sweep) of Sayers' Table 1 tractor-semitrailer on a
// 60-ft approach and a 41-ft 180-degree right turn (Sayers 1986 Fig. 11 geometry) at tolerances
// from the default 5 mm down to 0.1 mm. Prints samples, polygons, area, the median, min and max
// of 7 runs, and the exponent p of time ~ samples^p between neighbouring tolerances.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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
  fmt::print("sweep: Sayers Table 1, 60 ft approach + 41 ft 180 deg\n");
  fmt::print("{:>10} {:>8} {:>9} {:>12} {:>11} {:>8} {:>8} {:>9}\n", "tolerance", "samples",
             "polygons", "area (m^2)", "median ms", "min ms", "max ms", "exponent");
  double last_n = 0, last_ms = 0;
  for (const double tol : {5e-3, 1e-3, 3e-4, 1e-4}) {
    geom::SweptPath sw;
    std::vector<double> ms;
    for (int i = 0; i < 7; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      sw = geom::sweep(t, {tol});
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    const double n = static_cast<double>(sw.samples.size());
    const std::string p =
        last_n > 0 ? fmt::format("{:.2f}", std::log(ms[3] / last_ms) / std::log(n / last_n)) : "-";
    fmt::print("{:>10g} {:>8} {:>9} {:>12.3f} {:>11.2f} {:>8.2f} {:>8.2f} {:>9}\n", tol,
               sw.samples.size(), sw.envelope.size(), sw.area, ms[3], ms[0], ms[6], p);
    last_n = n, last_ms = ms[3];
  }
}

// Conflicts against a plan: n obstacle segments against the WB-67 180-degree design-turn
// envelope (offset by 0.5 m clearance), found through the edge grid of geom/swept/clearance.hpp.
// Prints a table: segments, conflicts found, time per call (median of 7 runs, with min and
// max), median / (n log n).
// Obstacles are kerb-like polylines of 1 m segments on a jittered grid covering the turn and its
// surroundings, so a share of them crosses the envelope. Target: < 100 ms at 10 000 segments.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "offtrack/geom/path/design_turn.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/clearance.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/vehicle_file.hpp"

using namespace offtrack;

int main() {
  const io::VehicleFile vf =
      io::read_vehicle(std::string(OFFTRACK_SOURCE_DIR) + "/templates/vehicles/wb-67.toml");
  geom::DesignTurnSpec spec;
  spec.ctr = 41.0 * 0.3048;  // AASHTO 2011 Table 2-2a
  spec.angle = geom::pi;
  spec.left = true;
  spec.approach = 25.0;
  spec.exit = 25.0;
  const geom::Path path = geom::design_turn_path(geom::resolve_design_turn(vf.vehicle, spec));
  const geom::Trajectory traj = geom::solve(vf.vehicle, path);
  const geom::SweptPath swept = geom::sweep(traj);
  const auto region = geom::offset_envelope(swept.envelope, 0.5);
  geom::Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  std::size_t edges = 0;
  for (const auto& p : region) {
    for (const auto& q : p.outer) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    edges += p.outer.size();
  }
  fmt::print(
      "WB-67 180-degree design turn: envelope + 0.5 m clearance, {} edges, box {:.0f} x "
      "{:.0f} m\n\n",
      edges, hi.x() - lo.x(), hi.y() - lo.y());
  fmt::print("{:>10} {:>10} {:>12} {:>8} {:>8} {:>22}\n", "segments", "conflicts", "median (ms)",
             "min", "max", "median / (n log2 n) (ns)");
  for (int n : {100, 1000, 10000}) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(lo.x() - 20, hi.x() + 20),
        uy(lo.y() - 20, hi.y() + 20), ua(0, 2 * geom::pi);
    std::vector<geom::Obstacle> obstacles;
    int made = 0;
    while (made < n) {
      geom::Obstacle o;
      geom::Vec2 p(ux(rng), uy(rng));
      double a = ua(rng);
      o.points.push_back(p);
      for (int k = 0; k < 10 && made < n; ++k, ++made) {
        a += 0.2 * (ua(rng) / geom::pi - 1);
        p += geom::unit(a);
        o.points.push_back(p);
      }
      o.bulges.assign(o.points.size(), 0.0);
      obstacles.push_back(std::move(o));
    }
    std::vector<double> times;
    std::size_t found = 0;
    for (int rep = 0; rep < 7; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      auto c = geom::find_conflicts(region, obstacles);
      const auto t1 = std::chrono::steady_clock::now();
      times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      found = c.size();
    }
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];
    fmt::print("{:>10} {:>10} {:>12.2f} {:>8.2f} {:>8.2f} {:>22.1f}\n", n, found, median,
               times.front(), times.back(), median * 1e6 / (n * std::log2(static_cast<double>(n))));
  }
}

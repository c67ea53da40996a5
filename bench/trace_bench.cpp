// Benchmark (not a test): Sayers' Table 1 tractor-semitrailer on a 41-ft 180-degree turn, sampled
// every 0.1 ft — wall time and maximum axle-position error against the 40-digit reference
// (tests/data/reference/bench_table1_180.csv) for Sayers' method at 1, 0.1, 0.01 ft and the
// adaptive method at 1e-6 and 1e-9 m. Prints one table; run from anywhere.
#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

using namespace offtrack;

namespace {

const std::string kRef = std::string(OFFTRACK_SOURCE_DIR) + "/tests/data/reference/";
constexpr double ft = 0.3048;

struct Row {
  double s;
  std::vector<geom::Vec2> axle;
};

std::vector<Row> read_reference(const std::string& path, std::size_t units) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: s,lead_x,lead_y,lead_heading,axle1_x,axle1_y,heading1,...
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
    Row r{v[0], {}};
    for (std::size_t j = 0; j < units; ++j) r.axle.emplace_back(v[4 + 3 * j], v[5 + 3 * j]);
    rows.push_back(r);
  }
  return rows;
}

struct Result {
  double seconds, error;
};

// Solve + sample every 0.1 ft (what `offtrack trace --step 0.1` does, minus formatting).
Result run(const geom::Vehicle& v, const geom::Path& p, const geom::SolveOptions& o,
           const std::vector<Row>& ref) {
  using clock = std::chrono::steady_clock;
  std::vector<double> times;
  double checksum = 0;
  geom::Trajectory last = geom::solve(v, p, o);
  const auto t_end = clock::now() + std::chrono::milliseconds(400);
  while (times.size() < 5 || (clock::now() < t_end && times.size() < 1000)) {
    const auto t0 = clock::now();
    geom::Trajectory t = geom::solve(v, p, o);
    const double step = 0.1 * ft;
    const auto n = static_cast<std::size_t>(std::floor(p.length() / step));
    geom::VehicleState st;
    for (std::size_t k = 0; k <= n; ++k) {
      t.at(k * step, st);
      checksum += st.rear.back().x();
    }
    checksum += t.at(p.length()).rear.back().x();
    times.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    last = std::move(t);
  }
  std::sort(times.begin(), times.end());
  double err = 0;
  for (const Row& r : ref) {
    const geom::VehicleState st = last.at(r.s);
    for (std::size_t j = 0; j < r.axle.size(); ++j)
      err = std::max(err, (st.rear[j] - r.axle[j]).norm());
  }
  if (checksum == 12345.678) fmt::print(" ");  // keep the sampling loop alive
  return {times[times.size() / 2], err};
}

}  // namespace

int main() {
  const auto vf = io::read_vehicle(kRef + "cases/sayers_tractor_semi.vehicle.toml");
  const auto pf = io::read_path(kRef + "cases/sayers_180.path.toml");
  const auto ref = read_reference(kRef + "bench_table1_180.csv", vf.vehicle.size());

  struct Config {
    std::string label;
    geom::SolveOptions options;
  };
  std::vector<Config> configs;
  for (double step_ft : {1.0, 0.1, 0.01}) {
    geom::SolveOptions o;
    o.method = geom::Method::sayers;
    o.step = step_ft * ft;
    o.detect_events = false;
    configs.push_back({fmt::format("sayers, step {} ft", step_ft), o});
  }
  for (double tol : {1e-6, 1e-9}) {
    geom::SolveOptions o;
    o.method = geom::Method::adaptive;
    o.tolerance = tol;
    o.detect_events = false;
    configs.push_back({fmt::format("adaptive, tolerance {:g} m", tol), o});
  }

  fmt::print(
      "Sayers Table 1 tractor-semitrailer, 60 ft straight + 41-ft-radius 180 deg turn "
      "({:.2f} m of path), sampled every 0.1 ft;\nerror = max axle-position error vs the "
      "40-digit reference at {} points; time = median of repeated solve + sample.\n\n",
      pf.path.length(), ref.size());
  fmt::print("{:<28} {:>12} {:>14}\n", "method", "time [ms]", "max error [m]");
  std::vector<Result> results;
  for (const Config& c : configs) {
    results.push_back(run(vf.vehicle, pf.path, c.options, ref));
    fmt::print("{:<28} {:>12.3f} {:>14.3e}\n", c.label, 1e3 * results.back().seconds,
               results.back().error);
  }
  const Result& sayers001 = results[2];
  const Result& adaptive9 = results[4];
  fmt::print("\nadaptive 1e-9 m vs sayers 0.01 ft: {:.1f}x faster, {:.3g}x more accurate\n",
             sayers001.seconds / adaptive9.seconds, sayers001.error / adaptive9.error);
  return 0;
}

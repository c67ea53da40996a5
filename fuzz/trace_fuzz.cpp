// libFuzzer target, structure-aware: a valid vehicle file and path file whose numbers the fuzzer
// chooses (numbers.hpp), read by the ordinary readers and — when accepted — solved by a method the
// fuzzer picks, swept and analysed, as `trace` and `analyze` do. Every result must be finite, and a
// job is refused by its work estimate before computing, never by running away. The work caps are
// tightened for fuzzing (kFuzzWork) so that each input runs in milliseconds.
#include <algorithm>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "numbers.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

namespace {

using offtrack::fuzz::number;
using offtrack::fuzz::toml;

constexpr double kFuzzWork = 2e4;

std::string vehicle_text(FuzzedDataProvider& in) {
  const bool feet = in.ConsumeBool();
  std::string t = fmt::format("name = 'f'\nunits = '{}'\nsource = 'fuzz'\n", feet ? "ft" : "m");
  const int units = in.ConsumeIntegralInRange<int>(1, 4);
  for (int j = 0; j < units; ++j) {
    t += fmt::format(
        "[[unit]]\nwheelbase = {}\nwidth = {}\nfront_overhang = {}\nlength = {}\n"
        "track = {}\n",
        toml(number(in, 6)), toml(number(in, 2.5)), toml(number(in, 1)), toml(number(in, 9)),
        toml(number(in, 2.4)));
    if (j + 1 < units) t += fmt::format("hitch = {}\n", toml(number(in, -1)));
    if (j == 0 && in.ConsumeBool()) t += fmt::format("max_steer_deg = {}\n", toml(number(in, 35)));
    if (j + 1 < units && in.ConsumeBool())
      t += fmt::format("max_articulation_deg = {}\n", toml(number(in, 70)));
  }
  return t;
}

std::string path_text(FuzzedDataProvider& in) {
  std::string t = fmt::format("units = '{}'\nstart = {{ x = {}, y = {}, heading_deg = {} }}\n",
                              in.ConsumeBool() ? "ft" : "m", toml(number(in, 100)),
                              toml(number(in, 100)), toml(number(in, 90)));
  const int segments = in.ConsumeIntegralInRange<int>(1, 6);
  for (int i = 0; i < segments; ++i) {
    const char* turn = in.ConsumeBool() ? "left" : "right";
    t += "[[segment]]\n";
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
      case 0:
        t += fmt::format("straight = {}\n", toml(number(in, 20)));
        break;
      case 1:
        t += fmt::format("arc = {{ radius = {}, angle_deg = {}, turn = '{}' }}\n",
                         toml(number(in, 15)), toml(number(in, 90)), turn);
        break;
      default:
        t += fmt::format(
            "spiral = {{ length = {}, radius_from = {}, radius_to = {}, turn = '{}' }}\n",
            toml(number(in, 20)), in.ConsumeBool() ? "inf" : toml(number(in, 30)),
            toml(number(in, 15)), turn);
    }
    if (in.ConsumeIntegralInRange<int>(0, 3) == 0) t += "reverse = true\n";
  }
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace geom = offtrack::geom;
  namespace io = offtrack::io;
  using offtrack::fuzz::require_finite;
  FuzzedDataProvider in(data, size);
  const std::string vt = vehicle_text(in), pt = path_text(in);
  try {
    const io::VehicleFile vf = io::read_vehicle_string(vt, "v.toml");
    const io::PathFile pf = io::read_path_string(pt, "p.toml");
    io::check_against(pf, vf.vehicle);
    geom::SolveOptions so;
    const int method = in.ConsumeIntegralInRange<int>(0, 2);
    so.method = method == 0   ? geom::Method::adaptive
                : method == 1 ? geom::Method::exact
                              : geom::Method::sayers;
    so.tolerance = std::clamp(std::abs(number(in, 1e-6)), 1e-10, 1.0);
    so.step = std::clamp(std::abs(number(in, 0.3)), 1e-3, 1e5);
    if (so.method == geom::Method::sayers && pf.path.length() / so.step > kFuzzWork) return 0;
    if (geom::estimate_integration_work(vf.vehicle, pf.path, so.tolerance) > kFuzzWork) return 0;
    so.initial_headings = pf.unit_headings;
    const geom::Trajectory traj = geom::solve(vf.vehicle, pf.path, so);
    const double length = pf.path.length();
    for (int k = 0; k <= 16; ++k) {
      const geom::VehicleState st = traj.at(length * k / 16);
      for (double th : st.theta) require_finite(th, "heading");
      for (const auto& r : st.rear) {
        require_finite(r.x(), "axle x");
        require_finite(r.y(), "axle y");
      }
    }
    const double tol = std::clamp(std::abs(number(in, 0.005)), 1e-5, 1.0);
    if (geom::estimate_sweep_work(vf.vehicle, pf.path, tol) > kFuzzWork) return 0;
    const geom::SweptPath swept = geom::sweep(traj, {tol});
    require_finite(swept.area, "swept area");
    if (length / 0.05 > kFuzzWork) return 0;
    const geom::Metrics m = geom::analyze(traj, swept);
    require_finite(m.max_swept_width, "max swept width");
    require_finite(m.max_steer, "max steer");
    for (double x : m.max_offtracking) require_finite(x, "offtracking");
    for (double x : m.max_articulation) require_finite(x, "articulation");
  } catch (const offtrack::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

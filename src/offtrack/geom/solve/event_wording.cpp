// The one wording of each event (see events.hpp): the diagnostic sentence (stderr, JSON) and the
// short line of a drawing's notes.
#include <fmt/format.h>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/solve/events.hpp"

namespace offtrack::geom {

std::string_view kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::steering_lock:
      return "steering_lock";
    case EventKind::articulation_limit:
      return "articulation_limit";
    case EventKind::pushed_backwards:
      return "pushed_backwards";
  }
  return "unknown";
}

std::string describe(const Event& event, const Vehicle& vehicle, double metres_per_unit,
                     std::string_view unit) {
  const std::string& name = vehicle.units.at(event.unit).name;
  const double a = event.s_begin / metres_per_unit, b = event.s_end / metres_per_unit;
  switch (event.kind) {
    case EventKind::steering_lock:
      return fmt::format(
          "steering lock exceeded from s = {:.3f} {} to {:.3f} {}: needs {:.2f} deg, lock is "
          "{:.2f} deg ({})",
          a, unit, b, unit, deg(event.peak), deg(event.limit), name);
    case EventKind::articulation_limit:
      return fmt::format(
          "articulation limit exceeded (jackknife) between unit {} ({}) and unit {} from s = "
          "{:.3f} {} to {:.3f} {}: reaches {:.2f} deg, limit {:.2f} deg",
          event.unit + 1, name, event.unit + 2, a, unit, b, unit, deg(event.peak),
          deg(event.limit));
    case EventKind::pushed_backwards:
      return fmt::format(
          "unit {} ({}) is pushed backwards (its rear axle moves against the driving direction) "
          "from s = {:.3f} {} to {:.3f} {}",
          event.unit + 1, name, a, unit, b, unit);
  }
  return "unknown event";
}

namespace {
std::string angle(double radians) {
  return fmt::format("{:.1f}°", deg(radians));
}
}  // namespace

std::string headline(const Event& event, const Vehicle& vehicle,
                     const std::function<std::string(double metres)>& length) {
  const std::string span = fmt::format("s = {} to {}", length(event.s_begin), length(event.s_end));
  switch (event.kind) {
    case EventKind::steering_lock:
      return fmt::format("Steering lock exceeded: needs {}, lock {} ({})", angle(event.peak),
                         angle(event.limit), span);
    case EventKind::articulation_limit:
      return fmt::format("Jackknife: articulation {} between units {} and {} exceeds {} ({})",
                         angle(event.peak), event.unit + 1, event.unit + 2, angle(event.limit),
                         span);
    case EventKind::pushed_backwards:
      return fmt::format("Unit {} ({}) is pushed backwards ({})", event.unit + 1,
                         vehicle.units.at(event.unit).name, span);
  }
  return {};
}

std::string format_xy(const Vec2& p) {
  return fmt::format("({:.3f}, {:.3f})", p.x(), p.y());
}

}  // namespace offtrack::geom

// Event detection on a solved trajectory. See events.hpp (detect_events).
//
// Each condition is a function g(s) that is positive while the event holds:
//   steering lock       |steer(s)| - max_steer
//   articulation limit  |articulation_j(s)| - max_articulation_j
//   pushed backwards    -sigma(s) w_j(s)   (w_j: rear-axle speed along the unit's heading)
// g is sampled on a grid of at most 0.1 m (and at most a fiftieth of the shortest wheelbase); the
// ends of every positive run are then located to `resolution` by TOMS 748 (geom/core/roots.hpp). An
// event shorter than one grid step can be missed; the grid is fine enough that none of practical
// size is.
#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "offtrack/geom/core/roots.hpp"
#include "offtrack/geom/solve/events.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/vehicle/kinematics.hpp"

namespace offtrack::geom {
namespace {

struct Condition {
  EventKind kind;
  std::size_t unit;
  double limit;
  std::function<double(const VehicleState&)> g;      // > 0 while the event holds
  std::function<double(const VehicleState&)> value;  // what `peak` records
};

double rear_speed(const Vehicle& vehicle, const VehicleState& st, std::size_t j) {
  std::vector<double> dtheta(vehicle.size()), w(vehicle.size());
  unit_rates(vehicle, st.lead, st.theta, dtheta, w);
  return w[j];
}

}  // namespace

std::vector<Event> detect_events(const Trajectory& trajectory, double resolution) {
  const Vehicle& vehicle = trajectory.vehicle();
  std::vector<Condition> conditions;
  const Unit& first = vehicle.units.front();
  if (first.max_steer) {
    conditions.push_back(
        {EventKind::steering_lock, 0, *first.max_steer,
         [lim = *first.max_steer](const VehicleState& st) { return std::abs(st.steer()) - lim; },
         [](const VehicleState& st) { return std::abs(st.steer()); }});
  }
  for (std::size_t j = 0; j + 1 < vehicle.size(); ++j) {
    if (const auto& lim = vehicle.units[j].max_articulation) {
      conditions.push_back(
          {EventKind::articulation_limit, j, *lim,
           [j, l = *lim](const VehicleState& st) { return std::abs(st.articulation(j)) - l; },
           [j](const VehicleState& st) { return std::abs(st.articulation(j)); }});
    }
  }
  for (std::size_t j = 0; j < vehicle.size(); ++j) {
    auto pushed = [&vehicle, j](const VehicleState& st) {
      // A tolerance of 1e-12 keeps a rear axle that is momentarily at rest (the classical
      // tractrix starts with w = 0) from counting.
      return -st.lead.direction * rear_speed(vehicle, st, j) - 1e-12;
    };
    conditions.push_back({EventKind::pushed_backwards, j, 0.0, pushed, pushed});
  }

  double shortest = first.wheelbase;
  for (const Unit& u : vehicle.units) shortest = std::min(shortest, u.wheelbase);
  const double total = trajectory.length();
  const double h_max = std::min(0.1, shortest / 50);
  if (estimate_event_work(vehicle, trajectory.path()) > kMaxEventWork)
    throw WorkLimitError(fmt::format(
        "the event scan needs {:.3g} states x units over the {:.6g} m path, over the cap of {:.3g}",
        estimate_event_work(vehicle, trajectory.path()), total, kMaxEventWork));
  const auto steps = static_cast<std::size_t>(std::ceil(total / h_max));
  const double h = total / static_cast<double>(steps);

  std::vector<VehicleState> grid;
  grid.reserve(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) grid.push_back(trajectory.at(k * h));

  std::vector<Event> events;
  for (const Condition& c : conditions) {
    // The sign change of g between two grid points, to `resolution` (geom/core/roots.hpp).
    auto edge = [&](double a, double b) {
      return bracketed_root([&](double s) { return c.g(trajectory.at(s)); }, a, b, resolution);
    };
    std::size_t k = 0;
    while (k <= steps) {
      if (c.g(grid[k]) <= 0) {
        ++k;
        continue;
      }
      Event e{c.kind, c.unit, k == 0 ? 0.0 : edge((k - 1) * h, k * h), 0.0, 0.0, c.limit};
      double peak = 0.0;
      while (k <= steps && c.g(grid[k]) > 0) peak = std::max(peak, c.value(grid[k++]));
      e.s_end = k > steps ? total : edge((k - 1) * h, k * h);
      e.peak = peak;
      events.push_back(e);
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.s_begin < b.s_begin; });
  return events;
}

}  // namespace offtrack::geom

// A solved maneuver: the pose of every unit of a vehicle as a dense function of the lead point's
// path arc length s.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/solve/events.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

/// Everything about the vehicle at one s. Vectors have one entry per unit.
struct VehicleState {
  PathPoint lead;             ///< the lead point and the path state there
  std::vector<double> theta;  ///< unit headings theta_j, radians (continuous, not wrapped): the
                              ///< direction from R_j to F_j
  std::vector<Vec2> front;    ///< front points F_j, metres (F_1 = lead point)
  std::vector<Vec2> rear;     ///< effective rear axles R_j, metres

  /// Steering angle of unit 1: the lead path's facing heading relative to unit 1's axis, radians
  /// in (-pi, pi], + = steered left.
  double steer() const;
  /// Articulation of coupling j (0-based: between unit j and unit j+1): theta_j - theta_{j+1}
  /// wrapped to (-pi, pi].
  double articulation(std::size_t j) const;
};

namespace detail {
/// How a trajectory represents itself; implemented by each solver.
class TrajectoryModel {
 public:
  virtual ~TrajectoryModel() = default;
  /// Unit headings (radians) at s in [0, length]; theta has one entry per unit.
  virtual void headings(double s, std::span<double> theta) const = 0;
  /// Rear-axle positions, when the model stores them (Sayers' stepping drifts from the rigid
  /// chain, so his stored positions are reported as he computed them). Default: none.
  virtual bool rear_positions(double /*s*/, std::span<Vec2> /*rear*/) const { return false; }
};
}  // namespace detail

class Trajectory {
 public:
  Trajectory(const Vehicle& vehicle, const Path& path,
             std::shared_ptr<const detail::TrajectoryModel> model);

  const Vehicle& vehicle() const { return vehicle_; }
  const Path& path() const { return path_; }
  double length() const { return path_.length(); }

  /// State at s (metres), clamped to [0, length()].
  VehicleState at(double s) const;
  /// The same, reusing `out`'s storage (for dense sampling loops).
  void at(double s, VehicleState& out) const;

  /// Conditions met along the way (filled by solve()).
  std::vector<Event> events;
  /// Human-readable notes from the solver (e.g. "exact: spiral segment 2 integrated adaptively").
  std::vector<std::string> notes;

 private:
  Vehicle vehicle_;
  Path path_;
  std::shared_ptr<const detail::TrajectoryModel> model_;
};

}  // namespace offtrack::geom

// Trajectory evaluation. See trajectory.hpp.
#include "offtrack/geom/solve/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "offtrack/geom/vehicle/kinematics.hpp"

namespace offtrack::geom {

double VehicleState::steer() const {
  return wrap_pi(lead.heading - theta.front());
}

double VehicleState::articulation(std::size_t j) const {
  return wrap_pi(theta[j] - theta[j + 1]);
}

Trajectory::Trajectory(const Vehicle& vehicle, const Path& path,
                       std::shared_ptr<const detail::TrajectoryModel> model)
    : vehicle_(vehicle), path_(path), model_(std::move(model)) {}

VehicleState Trajectory::at(double s) const {
  VehicleState st;
  at(s, st);
  return st;
}

void Trajectory::at(double s, VehicleState& st) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t n = vehicle_.size();
  st.lead = path_.at(s);
  st.theta.resize(n);
  st.front.resize(n);
  st.rear.resize(n);
  model_->headings(s, st.theta);
  if (model_->rear_positions(s, st.rear)) {
    st.front[0] = st.lead.position;
    for (std::size_t j = 1; j < n; ++j)
      st.front[j] = st.rear[j - 1] + vehicle_.units[j - 1].hitch * unit(st.theta[j - 1]);
  } else {
    unit_positions(vehicle_, st.lead.position, st.theta, st.front, st.rear);
  }
}

}  // namespace offtrack::geom

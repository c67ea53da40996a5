// Adaptive Dormand–Prince integration of the heading equations. See adaptive.hpp.
#include "offtrack/geom/solve/adaptive.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/vehicle/kinematics.hpp"

namespace offtrack::geom::detail {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

double heading_tolerance_for(const Vehicle& vehicle, double tolerance) {
  double reach = 0.0;
  for (const Unit& u : vehicle.units) reach += u.wheelbase + std::abs(u.hitch);
  // A further factor 1/30: the step controller bounds the local error, and a few steps' errors
  // add up before the tractrix contracts them (forward motion is contracting).
  return 0.03 * tolerance / reach;
}

std::vector<double> integrate_segment(const Vehicle& vehicle, const Path& path, std::size_t segment,
                                      std::vector<double> theta, double heading_tolerance,
                                      PiecewiseModel& model, double& work, double max_work) {
  const std::size_t n = vehicle.size();
  const double s0 = path.segment_start(segment);
  const double s1 = path.segment_start(segment + 1);
  // The segment vanishes against the running arc length: nothing to integrate (and the stepper
  // must not be asked for a state it never computed).
  if (!(s1 > s0)) return theta;
  std::vector<double> w(n);
  auto rhs = [&](const State& x, State& dxds, double s) {
    dxds.resize(n);
    unit_rates(vehicle, path.tangent_at(s, segment), x, dxds, w);
  };

  double shortest = vehicle.units.front().wheelbase;
  for (const Unit& u : vehicle.units) shortest = std::min(shortest, u.wheelbase);
  const double first_step = std::min(s1 - s0, 0.05 * shortest);
  // Reversing is unstable: an error made early in a reverse segment grows like
  // exp(distance / wheelbase) by its end, so tighten the target by that factor (capped).
  if (path.segment(segment).direction < 0)
    heading_tolerance *= std::exp(-std::min((s1 - s0) / shortest, 20.0));

  auto stepper =
      odeint::make_dense_output(heading_tolerance, 0.0, odeint::runge_kutta_dopri5<State>());
  stepper.initialize(theta, s0, first_step);
  State x(n);
  bool stepped = false;
  while (stepper.current_time() < s1) {
    if (work + static_cast<double>(n) > max_work)
      throw WorkLimitError(fmt::format(
          "the maneuver needs more than {:.0f} integration steps x units (the cap) by s = {:.6g} m "
          "of {:.6g} m",
          max_work, stepper.current_time(), path.length()));
    const auto [a, b_raw] = stepper.do_step(rhs);
    const double b = std::min(b_raw, s1);
    if (b <= a) break;  // the step fell below the resolution of s
    stepped = true;
    work += static_cast<double>(n);
    DensePiece piece;
    piece.s0 = a;
    piece.s1 = b;
    piece.theta.resize(DensePiece::kNodes * n);
    for (int k = 0; k < DensePiece::kNodes; ++k) {
      stepper.calc_state(dense_node(a, b, k), x);
      std::copy(x.begin(), x.end(), piece.theta.begin() + k * n);
    }
    model.add(std::move(piece));
  }
  if (!stepped) return theta;
  stepper.calc_state(s1, x);
  return x;
}

}  // namespace offtrack::geom::detail

// Sayers 1986 stepping method. See sayers.hpp.
//
// Glossary (Sayers 1986): theta_j heading of unit j; rho_j curvature of its rear-axle path;
// lambda_i hitch offset of the unit ahead; (X_j, Y_j) rear-axle position; s_j the arc its rear axle
// travels in one step; delta the unit chord direction of that arc (eqs. 16-17); Delta the vector
// from the new hitch to the old rear axle (eqs. 22-23).
#include "offtrack/geom/solve/sayers.hpp"

#include <algorithm>
#include <cmath>

namespace offtrack::geom::detail {
namespace {

// States at the steps, linearly interpolated between them (as his plots joined the dots).
class SampledModel final : public TrajectoryModel {
 public:
  explicit SampledModel(std::size_t units) : n_(units) {}
  void push(double s, const std::vector<double>& theta, const std::vector<Vec2>& rear) {
    s_.push_back(s);
    theta_.insert(theta_.end(), theta.begin(), theta.end());
    rear_.insert(rear_.end(), rear.begin(), rear.end());
  }
  void headings(double s, std::span<double> theta) const override {
    const auto [k, f] = locate(s);
    for (std::size_t j = 0; j < n_; ++j)
      theta[j] = (1 - f) * theta_[k * n_ + j] + f * theta_[(k + 1) * n_ + j];
  }
  bool rear_positions(double s, std::span<Vec2> rear) const override {
    const auto [k, f] = locate(s);
    for (std::size_t j = 0; j < n_; ++j)
      rear[j] = (1 - f) * rear_[k * n_ + j] + f * rear_[(k + 1) * n_ + j];
    return true;
  }

 private:
  std::pair<std::size_t, double> locate(double s) const {
    if (s_.size() < 2) return {0, 0.0};
    auto it = std::upper_bound(s_.begin(), s_.end(), s);
    std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0));
    k = std::min(k, s_.size() - 2);
    const double f = std::clamp((s - s_[k]) / (s_[k + 1] - s_[k]), 0.0, 1.0);
    return {k, f};
  }
  std::size_t n_;
  std::vector<double> s_, theta_;
  std::vector<Vec2> rear_;
};

// The root of a s^2 + 2 b s + c = 0 closest to `guess` (Sayers' eq. (21) with the sign that
// keeps the rear axle moving continuously).
double closest_root(double a, double b, double c, double guess) {
  const double disc = std::max(b * b - a * c, 0.0);
  const double q = -(b + std::copysign(std::sqrt(disc), b));  // stable quadratic formula
  const double r1 = q / a;
  const double r2 = (q != 0.0) ? c / q : r1;
  return std::abs(r1 - guess) < std::abs(r2 - guess) ? r1 : r2;
}

}  // namespace

std::shared_ptr<const TrajectoryModel> solve_sayers(const Vehicle& vehicle, const Path& path,
                                                    std::vector<double> theta, double step) {
  const std::size_t n = vehicle.size();
  auto model = std::make_shared<SampledModel>(n);

  // Step a: initial rear-axle positions from the front points (eqs. 4-5 with Px = -L).
  std::vector<Vec2> rear(n), front(n);
  {
    Vec2 f = path.start().position;
    for (std::size_t j = 0; j < n; ++j) {
      rear[j] = f - vehicle.units[j].wheelbase * unit(theta[j]);
      f = rear[j] + vehicle.units[j].hitch * unit(theta[j]);
    }
  }
  model->push(0.0, theta, rear);

  // Break points: every multiple of the step, plus each change of driving direction and the end.
  std::vector<double> breaks;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path.segment(i).direction != path.segment(i - 1).direction)
      breaks.push_back(path.segment_start(i));
  breaks.push_back(path.length());

  int sigma = path.segment(0).direction;
  std::vector<double> sj(n, sigma * step);  // first step: all units move as the lead (aligned)
  std::vector<double> rho(n);
  double s = 0.0;
  std::size_t next_break = 0;
  PathPoint lead = path.at(0.0);
  while (s < path.length()) {
    double s_new = std::min(s + step, breaks[next_break]);
    if (breaks[next_break] - s_new < 1e-9 * step) s_new = breaks[next_break];
    // Step c: rear-axle curvatures, eq. (13), from the lead path (j = 1: lambda_0 = 0).
    {
      double theta_i = lead.heading, rho_i = lead.curvature, lambda_i = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        const double t = std::tan(theta_i - theta[j]);
        rho[j] = (t + lambda_i * rho_i) / (vehicle.units[j].wheelbase * (1 - lambda_i * rho_i * t));
        theta_i = theta[j];
        rho_i = rho[j];
        lambda_i = vehicle.units[j].hitch;
      }
    }
    // Step b: advance the lead point along the path (exactly).
    const PathPoint next = path.at(s_new, path.segment_index(0.5 * (s + s_new)));
    if (next.direction != sigma) {
      sigma = next.direction;
      std::fill(sj.begin(), sj.end(), sigma * step);
    }
    // Steps d-f: each unit's new rear axle a wheelbase from its new front point.
    Vec2 f = next.position;
    for (std::size_t j = 0; j < n; ++j) {
      const double L = vehicle.units[j].wheelbase;
      const double half = 0.5 * sj[j] * rho[j];
      const double c0 = std::cos(theta[j]), s0 = std::sin(theta[j]);
      const Vec2 delta(sinc(2 * half) * c0 - sinc(half) * s0 * std::sin(half),   // eq. (16)
                       std::sin(half) * sinc(half) * c0 + sinc(2 * half) * s0);  // eq. (17)
      const Vec2 Delta = rear[j] - f;                                            // eqs. (22)-(23)
      // |Delta + s delta|^2 = L^2 (eq. 20), solved for s (eq. 21).
      sj[j] =
          closest_root(delta.squaredNorm(), Delta.dot(delta), Delta.squaredNorm() - L * L, sj[j]);
      rear[j] += sj[j] * delta;  // eqs. (14)-(15)
      // Heading: the direction from the new rear axle to its front point, which eq. (20) has
      // just put a wheelbase away -- not eq. (6)'s theta += s_j rho_j. Where the axle stops and
      // reverses (a unit pushed backwards), the denominator of eq. (13) passes through zero:
      // rho_j -> infinity while s_j -> 0, and the product s_j rho_j, with rho_j from the step
      // start and s_j from its end, is off by O(1) in one step. The heading then leaves the
      // chord, and reversing amplifies the difference (Table 1, 1080-degree turn, 1-ft step:
      // trailer axle 0.30 ft off at s = 386 ft, 66 ft at 500 ft; see sayers.hpp).
      const Vec2 chord = f - rear[j];
      theta[j] += wrap_pi(std::atan2(chord.y(), chord.x()) - theta[j]);
      f = rear[j] + vehicle.units[j].hitch * unit(theta[j]);  // eqs. (18)-(19)
    }
    s = s_new;
    lead = next;
    if (s >= breaks[next_break] && next_break + 1 < breaks.size()) ++next_break;
    model->push(s, theta, rear);
  }
  return model;
}

}  // namespace offtrack::geom::detail

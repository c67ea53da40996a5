#include "offtrack/geom/bicycle/pitch.hpp"

#include <fmt/format.h>

#include <boost/math/tools/roots.hpp>
#include <cstdint>
#include <limits>
#include <tuple>
#include <utility>

#include "offtrack/geom/core/jet.hpp"

namespace offtrack::geom::bicycle {

namespace {

constexpr double stop_step = 1e-15;    // rad: Newton correction treated as converged
constexpr double accept_step = 1e-14;  // rad: the accuracy bound, checked on the result

// Eqs. (2)-(3) at a fixed roll and steer: F(x1) = H_r - H_f, the same expression as
// pitch_residual() with the trigonometry of x7, x8 and lambda done once per solve.
struct PitchEquation {
  double w, d, sl, cl, dR, R_r, R_f, dr, c7, s7, c8, s8;

  PitchEquation(const BicycleParams& p, double roll, double steer)
      : w(p.w),
        d(p.d()),
        sl(std::sin(p.lambda)),
        cl(std::cos(p.lambda)),
        dR(p.R_r - p.R_f),
        R_r(p.R_r),
        R_f(p.R_f),
        dr(p.r_f - p.r_r),
        c7(std::cos(roll)),
        s7(std::sin(roll)),
        c8(std::cos(steer)),
        s8(std::sin(steer)) {}

  template <class S>
  S operator()(const S& x1) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S s1 = sin(x1), c1 = cos(x1);
    const S rear = w * s1 - d * (s1 * cl - c1 * c7 * sl) + dR * c1 * c7 -
                   R_r * sqrt(c1 * c1 * c7 * c7 + s1 * s1);
    const S a1 = -s1 * sl - c1 * c7 * cl;
    const S a2 = -cl * s1 * c8 + c1 * s7 * s8 + sl * c1 * c7 * c8;
    return rear - (d * a2 - R_f * sqrt(a1 * a1 + a2 * a2)) + dr;  // -r_r - (-r_f)
  }

  std::pair<double, double> value_and_slope(double x1) const {
    using J = Jet<double, 1>;
    const J f = (*this)(J::variable(x1));
    return {f[0], f[1]};
  }
};

// Contact angles (spin, phi) of the closed form in bicycle_chain.hpp from the third row (X, Y, Z)
// of the wheel's rotation at spin 0.
std::pair<double, double> contact_angles(double X, double Y, double Z) {
  return {std::atan2(Z, -X), std::atan2(Y, std::hypot(X, Z))};
}

}  // namespace

double upright_pitch(const BicycleParams& p) {
  const double dR = p.R_r - p.R_f, K = dR + p.r_r - p.r_f;
  return std::asin(K / std::hypot(p.w, dR)) - std::atan2(dR, p.w);
}

PitchSolution solve_pitch(const BicycleParams& p, double roll, double steer,
                          std::optional<double> guess) {
  validate(p);
  if (!std::isfinite(roll) || !std::isfinite(steer))
    throw NoContactSolution("roll and steer must be finite numbers");
  if (!(std::abs(roll) < 0.5 * std::numbers::pi))
    throw NoContactSolution(
        fmt::format("no contact solution at roll {} rad: the roll must lie in (-90, 90) degrees "
                    "(at 90 degrees the rear wheel lies flat on the road)",
                    roll));
  if (!(std::abs(steer) <= std::numbers::pi))
    throw NoContactSolution(fmt::format("steer {} rad is outside [-180, 180] degrees", steer));
  double lo = -pitch_limit, hi = pitch_limit;
  const PitchEquation F(p, roll, steer);
  const double f_lo = F(lo), f_hi = F(hi);
  if (!(f_lo < 0 && f_hi > 0))
    throw NoContactSolution(fmt::format(
        "no contact solution at roll {} rad, steer {} rad: the height difference of the two "
        "contacts does not change sign for pitch in (-90, 90) degrees",
        roll, steer));
  double x0 = guess.value_or(upright_pitch(p));
  if (!(x0 > lo && x0 < hi)) x0 = 0;
  int calls = 0;
  auto f = [&](double x1) {
    ++calls;
    auto [v, s] = F.value_and_slope(x1);
    // Boost stops on an exact zero; a Newton correction below rounding counts as one.
    if (std::abs(v) <= stop_step * std::abs(s)) v = 0;
    return std::make_pair(v, s);
  };
  std::uintmax_t max_iter = 100;
  double x1;
  try {
    x1 = boost::math::tools::newton_raphson_iterate(f, x0, lo, hi,
                                                    std::numeric_limits<double>::digits, max_iter);
  } catch (const std::exception& e) {
    throw NoContactSolution(
        fmt::format("pitch solver failed at roll {} rad, steer {} rad: {}", roll, steer, e.what()));
  }
  auto [v, s] = F.value_and_slope(x1);
  if (std::abs(v) <= accept_step * std::abs(s)) {  // one last correction: error ~ rounding
    x1 -= v / s;
    std::tie(v, s) = F.value_and_slope(x1);
    calls += 2;
  }
  if (!(std::abs(v) <= accept_step * std::abs(s)))
    throw NoContactSolution(
        fmt::format("pitch solver did not converge at roll {} rad, steer {} rad (|F/F'| = {} rad)",
                    roll, steer, std::abs(v / s)));
  PitchSolution out;
  out.pitch = x1;
  out.height = -rear_height_eq2(p, x1, roll, 0.0);
  out.iterations = calls;
  // Contacts: rear wheel frame at spin 0 = body rotation, third row (-s1, c1 s7, c1 c7); front
  // wheel frame at spin 0 = body * Ry(-lambda) Rz(x8) Ry(lambda) (bicycle_chain.hpp).
  const double s1 = std::sin(x1), c1 = std::cos(x1);
  const Vec3<double> b{-s1, c1 * F.s7, c1 * F.c7};
  std::tie(out.rear_spin, out.rear_phi) = contact_angles(b[0], b[1], b[2]);
  const Mat3<double> M = rot_y(-p.lambda) * rot_z(steer) * rot_y(p.lambda);
  double row[3];
  for (int k = 0; k < 3; ++k) row[k] = b[0] * M[0][k] + b[1] * M[1][k] + b[2] * M[2][k];
  std::tie(out.front_spin, out.front_phi) = contact_angles(row[0], row[1], row[2]);
  return out;
}

Coords<double> configuration(const BicycleParams& p, double roll, double steer, double yaw,
                             double x, double y, double front_spin_angle, double rear_spin_angle) {
  const PitchSolution s = solve_pitch(p, roll, steer);
  Coords<double> q{};
  q[ix::pitch] = s.pitch;
  q[ix::yaw] = yaw;
  q[ix::front_spin] = front_spin_angle;
  q[ix::ob_x] = x;
  q[ix::ob_y] = y;
  q[ix::ob_z] = s.height;
  q[ix::roll] = roll;
  q[ix::steer] = steer;
  q[ix::rear_spin] = rear_spin_angle;
  return q;
}

}  // namespace offtrack::geom::bicycle

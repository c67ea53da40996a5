// geom.bicycle_chain: the rigid-body chain (T_b, T_r, T_h, T_f) derived for Wang 2016 against
// what the paper prints: the rear-tyre height before eq. (2) term by term, and eqs. (2)-(3)
// against DIRECT numerical minimisation of the torus height (a grid scan then Brent's method in
// each surface parameter: shares nothing with the closed-form contact).
#include <boost/math/tools/minima.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <utility>

#include "offtrack/geom/bicycle/chain.hpp"
#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/jet.hpp"
#include "offtrack/geom/core/vec.hpp"

// The cases live in the namespace under test (no file-scope using-directive: in a unity build it
// would reach the next file).
namespace offtrack::geom::bicycle {

namespace {

// The height before eq. (2) exactly as printed in Wang 2016.
double printed_rear_height(const BicycleParams& p, const Coords<double>& x, double phi) {
  const double s1 = std::sin(x[0]), c1 = std::cos(x[0]), s7 = std::sin(x[6]), c7 = std::cos(x[6]);
  const double sl = std::sin(p.lambda), cl = std::cos(p.lambda), d = p.d();
  const double a = p.R_r + p.r_r * std::cos(phi);
  return p.w * s1 + d * (c1 * c7 * sl - s1 * cl) - s1 * a * std::cos(x[8]) -
         p.r_r * c1 * s7 * std::sin(phi) + (p.R_r - p.R_f) * c1 * c7 -
         a * c1 * c7 * std::sin(x[8]) + x[5];
}

// Minimum over one angle in (-pi, pi]: 360-point scan, then Brent on the best cell.
template <class F>
std::pair<double, double> minimise_angle(F f) {
  constexpr int n = 360;
  int best = 0;
  double fb = INFINITY;
  for (int i = 0; i < n; ++i) {
    const double v = f(-pi + 2 * pi * i / n);
    if (v < fb) fb = v, best = i;
  }
  const double h = 2 * pi / n, t = -pi + h * best;
  const auto r = boost::math::tools::brent_find_minima(f, t - h, t + h, 52);
  return {r.first, r.second};
}

// Lowest point of a torus carried by `base` (its frame at spin 0), by numerical minimisation.
struct NumericContact {
  double spin, phi, height;
};
NumericContact minimise_torus(const Pose<double>& base, double R, double r) {
  auto height = [&](double spin, double phi) {
    return transform_point(base * rotation(rot_y(spin)), torus_point(R, r, phi))[2];
  };
  double spin_at = 0;
  auto over_phi = [&](double phi) {
    const auto in = minimise_angle([&](double s) { return height(s, phi); });
    spin_at = in.first;
    return in.second;
  };
  const auto out = minimise_angle(over_phi);
  over_phi(out.first);
  return {spin_at, out.first, out.second};
}

Coords<double> sample(double x1, double x2, double x6, double x7, double x8, double x9 = 0.3) {
  return {x1, x2, 0.7, 1.5, -2.0, x6, x7, x8, x9};
}

const double angles[][3] = {  // x1, x7, x8 (rad)
    {0.0, 0.0, 0.0},    {0.02, 0.3, 0.5}, {-0.05, -0.6, 1.2}, {0.1, 1.0, -0.4},
    {-0.2, 0.45, -1.5}, {0.3, -1.2, 2.5}, {0.01, 0.05, 3.0},  {-0.4, -0.2, -2.9}};

}  // namespace

TEST_CASE("geom.bicycle_chain.rear_height_before_eq_2_is_the_chain_s_tyre_surface") {
  const BicycleParams p;
  for (const auto& a : angles)
    for (const double phi : {0.0, 0.7, -1.9, 3.0})
      for (const double x9 : {0.0, 1.1, -2.4}) {
        const Coords<double> x = sample(a[0], 0.8, 0.4, a[1], a[2], x9);
        const double chain =
            transform_point(rear_wheel_pose(p, x), torus_point(p.R_r, p.r_r, phi))[2];
        CHECK(chain == Approx(printed_rear_height(p, x, phi)).margin(1e-15));
      }
}

TEST_CASE("geom.bicycle_chain.eq_2_is_the_minimum_of_the_rear_torus_height") {
  const BicycleParams p;
  for (const auto& a : angles) {
    const Coords<double> x = sample(a[0], -0.3, 0.5, a[1], a[2]);
    const Contact<double> c = rear_contact(p, x);
    const NumericContact n = minimise_torus(rear_wheel_base(p, x), p.R_r, p.r_r);
    const double eq2 = rear_height_eq2(p, x[0], x[6], x[5]);
    CHECK(n.height == Approx(eq2).margin(1e-14));
    CHECK(c.height == Approx(eq2).margin(1e-15));
    CHECK(c.point[2] == Approx(eq2).margin(1e-15));
    CHECK(std::remainder(c.spin - n.spin, 2 * pi) == Approx(0).margin(1e-6));
    CHECK(c.phi == Approx(n.phi).margin(1e-6));
  }
}

TEST_CASE("geom.bicycle_chain.eq_3_is_the_minimum_of_the_front_torus_height") {
  const BicycleParams p;
  for (const auto& a : angles) {
    const Coords<double> x = sample(a[0], 1.2, 0.45, a[1], a[2]);
    const Contact<double> c = front_contact(p, x);
    const NumericContact n = minimise_torus(front_wheel_base(p, x), p.R_f, p.r_f);
    const double eq3 = front_height_eq3(p, x[0], x[6], x[7], x[5]);
    CHECK(n.height == Approx(eq3).margin(1e-14));
    CHECK(c.height == Approx(eq3).margin(1e-15));
    CHECK(c.point[2] == Approx(eq3).margin(1e-15));
    CHECK(std::remainder(c.spin - n.spin, 2 * pi) == Approx(0).margin(1e-6));
    CHECK(c.phi == Approx(n.phi).margin(1e-6));
  }
}

TEST_CASE("geom.bicycle_chain.the_contact_is_a_stationary_point_of_the_surface_height") {
  // dH/dspin = dH/dphi = 0 at the closed-form contact (Wang 2016 after eq. 1), by jets.
  using J = Jet<double, 1>;
  const BicycleParams p;
  for (const auto& a : angles) {
    const Coords<double> x = sample(a[0], 0.1, 0.5, a[1], a[2]);
    for (const bool rear : {true, false}) {
      const Pose<double> b = rear ? rear_wheel_base(p, x) : front_wheel_base(p, x);
      const Contact<double> c = torus_contact(b, rear ? p.R_r : p.R_f, rear ? p.r_r : p.r_f);
      Pose<J> bj;
      for (int i = 0; i < 3; ++i) {
        bj.p[i] = b.p[i];
        for (int k = 0; k < 3; ++k) bj.R[i][k] = b.R[i][k];
      }
      const double R = rear ? p.R_r : p.R_f, r = rear ? p.r_r : p.r_f;
      const J dspin = transform_point(bj * rotation(rot_y(J::variable(c.spin))),
                                      torus_point(R, r, J(c.phi)))[2];
      const J dphi = transform_point(bj * rotation(rot_y(J(c.spin))),
                                     torus_point(R, r, J::variable(c.phi)))[2];
      CHECK(dspin[1] == Approx(0).margin(1e-15));
      CHECK(dphi[1] == Approx(0).margin(1e-15));
    }
  }
}

TEST_CASE("geom.bicycle_chain.upright_geometry_wheel_centres_offset_d_and_the_steering_axis") {
  const BicycleParams p;
  Coords<double> x{};
  const auto rc = rear_wheel_base(p, x).p, fc = front_wheel_base(p, x).p;
  CHECK(fc[0] - rc[0] == Approx(p.w).margin(1e-15));            // wheelbase between the centres
  CHECK(rc[2] - fc[2] == Approx(p.R_r - p.R_f).margin(1e-15));  // knife-edge body
  // O_b is on the steering axis, the front centre d from it along the axis normal.
  const auto h = handlebar_pose(p, x);
  const double ax = h.R[0][2], az = h.R[2][2];  // steering axis (up)
  CHECK(ax == Approx(-std::sin(p.lambda)).margin(1e-15));
  CHECK(az == Approx(std::cos(p.lambda)).margin(1e-15));
  CHECK(std::hypot(fc[0], fc[2]) == Approx(p.d()).margin(1e-15));
  CHECK(fc[0] * ax + fc[2] * az == Approx(0).margin(1e-15));
  // The trail: the steering axis meets the road c ahead of the front contact (upright, knife-
  // edge crown geometry of the paper: the front centre R_f + r_f above its contact).
  const double front_ground = fc[2] - (p.R_f + p.r_f);  // road level if the front crown touches
  const double axis_x = (front_ground - 0) / az * ax;   // axis point at that level
  CHECK(axis_x - fc[0] == Approx(p.c).margin(1e-15));
}

}  // namespace offtrack::geom::bicycle

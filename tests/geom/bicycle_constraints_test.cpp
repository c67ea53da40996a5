// geom.bicycle_constraints: the 6 x 9 constraint matrix A(x) of Wang 2016 eqs. (5)-(10) by jets.
// Oracles: the paper's pattern of zeros and ones; rank 6 (three degrees of freedom, x7 x8 x9);
// central finite differences of the contact material points along the consistent rates (all
// three velocity components vanish: x, y are rows 0-3, z is an independent check of rows 4-5);
// finite differences of the pitch solver along a roll/steer motion (rows 4-5); straight upright
// rolling in closed form (v = (R + r) * wheel rate).
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/geom/bicycle/constraints.hpp"
#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/jet.hpp"
#include "offtrack/geom/core/vec.hpp"

// The cases live in the namespace under test (no file-scope using-directive: in a unity build it
// would reach the next file).
namespace offtrack::geom::bicycle {

namespace {

struct Case {
  double roll, steer, yaw;  // degrees
};
const Case cases[] = {{0, 0, 0}, {10, 20, 30}, {-25, 45, -100}, {40, -70, 170}, {-5, 120, 60}};

Coords<double> config(const BicycleParams& p, const Case& c) {
  return configuration(p, rad(c.roll), rad(c.steer), rad(c.yaw), 1.2, -0.4, 0.9, 2.1);
}

Coords<double> moved(const Coords<double>& x, const Rates& xd, double h) {
  Coords<double> y = x;
  for (int k = 0; k < 9; ++k) y[k] += h * xd(k);
  return y;
}

}  // namespace

TEST_CASE("geom.bicycle_constraints.pattern_of_zeros_and_ones_is_the_paper_s_eqs_5_10") {
  const BicycleParams p;
  // 1 = unit entry, 0 = structural zero, 2 = a general entry a_ij.
  const int pattern[6][9] = {{2, 2, 0, 1, 0, 0, 2, 0, 2}, {2, 2, 0, 0, 1, 0, 2, 0, 2},
                             {2, 2, 2, 1, 0, 0, 2, 2, 0}, {2, 2, 2, 0, 1, 0, 2, 2, 0},
                             {2, 0, 0, 0, 0, 1, 2, 0, 0}, {2, 0, 0, 0, 0, 1, 2, 2, 0}};
  for (const Case& c : cases) {
    const ConstraintMatrix A = constraint_matrix(p, config(p, c));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 9; ++j) {
        if (pattern[i][j] == 0) CHECK(A(i, j) == Approx(0).margin(1e-15));
        if (pattern[i][j] == 1) CHECK(A(i, j) == Approx(1).margin(1e-15));
      }
  }
}

TEST_CASE("geom.bicycle_constraints.rank_6_three_independent_rates") {
  const BicycleParams p;
  for (const Case& c : cases) {
    const ConstraintMatrix A = constraint_matrix(p, config(p, c));
    const Eigen::MatrixXd N = null_space(A);
    CHECK(N.cols() == 3);
    CHECK((A * N).norm() <= 1e-14);
  }
}

TEST_CASE("geom.bicycle_constraints.contact_material_points_do_not_move_finite_differences") {
  const BicycleParams p;
  const double h = 1e-5;
  for (const Case& c : cases) {
    const Coords<double> x = config(p, c);
    const ConstraintMatrix A = constraint_matrix(p, x);
    for (const auto& q : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                          Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.7, 2.0)}) {
      const Rates xd = consistent_rates(A, q(0), q(1), q(2));
      CHECK((A * xd).norm() <= 1e-14);
      const Coords<double> a = moved(x, xd, h), b = moved(x, xd, -h);
      const auto ra = rear_contact_material_point(p, x, a),
                 rb = rear_contact_material_point(p, x, b);
      const auto fa = front_contact_material_point(p, x, a),
                 fb = front_contact_material_point(p, x, b);
      for (int k = 0; k < 3; ++k) {
        CHECK((ra[k] - rb[k]) / (2 * h) == Approx(0).margin(1e-9));
        CHECK((fa[k] - fb[k]) / (2 * h) == Approx(0).margin(1e-9));
      }
    }
  }
}

TEST_CASE("geom.bicycle_constraints.rows_5_6_are_the_z_velocity_of_the_contact_material_points") {
  // Envelope theorem: d(min height)/dx_j = d(height of the frozen material point)/dx_j.
  using J = Jet<double, 1>;
  const BicycleParams p;
  for (const Case& c : cases) {
    Coords<double> x = config(p, c);
    x[ix::ob_z] += 0.01;  // also off the constraint surface
    const ConstraintMatrix A = constraint_matrix(p, x);
    for (int j = 0; j < 9; ++j) {
      Coords<J> y;
      for (int k = 0; k < 9; ++k) y[k] = J(x[k]);
      y[j] = J::variable(x[j]);
      CHECK(rear_contact_material_point(p, x, y)[2][1] == Approx(A(4, j)).margin(1e-15));
      CHECK(front_contact_material_point(p, x, y)[2][1] == Approx(A(5, j)).margin(1e-15));
    }
  }
}

TEST_CASE("geom.bicycle_constraints.pitch_and_height_rates_match_the_pitch_solver") {
  const BicycleParams p;
  const double h = 1e-5;
  for (const Case& c : cases) {
    const Coords<double> x = config(p, c);
    const ConstraintMatrix A = constraint_matrix(p, x);
    const double r7 = 0.8, r8 = -1.3;
    const Rates xd = consistent_rates(A, r7, r8, 0.5);
    const PitchSolution a = solve_pitch(p, x[ix::roll] + h * r7, x[ix::steer] + h * r8);
    const PitchSolution b = solve_pitch(p, x[ix::roll] - h * r7, x[ix::steer] - h * r8);
    CHECK(xd(ix::pitch) == Approx((a.pitch - b.pitch) / (2 * h)).margin(1e-9));
    CHECK(xd(ix::ob_z) == Approx((a.height - b.height) / (2 * h)).margin(1e-9));
  }
}

TEST_CASE("geom.bicycle_constraints.straight_upright_rolling_in_closed_form") {
  const BicycleParams p;
  for (const double yaw : {0.0, 0.6, -2.0}) {
    const Coords<double> x = configuration(p, 0, 0, yaw, 3, 4, 0.2, 1.0);
    const Rates xd = consistent_rates(constraint_matrix(p, x), 0, 0, 1.0);
    const double v = p.R_r + p.r_r;  // contact R + r below the axle
    CHECK(xd(ix::ob_x) == Approx(v * std::cos(yaw)).margin(1e-15));
    CHECK(xd(ix::ob_y) == Approx(v * std::sin(yaw)).margin(1e-15));
    CHECK(xd(ix::front_spin) == Approx(v / (p.R_f + p.r_f)).margin(1e-15));
    CHECK(xd(ix::pitch) == Approx(0).margin(1e-15));
    CHECK(xd(ix::yaw) == Approx(0).margin(1e-15));
    CHECK(xd(ix::ob_z) == Approx(0).margin(1e-15));
  }
}

}  // namespace offtrack::geom::bicycle

#include "offtrack/geom/bicycle/constraints.hpp"

#include <stdexcept>

#include "offtrack/geom/bicycle/pitch.hpp"
#include "offtrack/geom/core/jet.hpp"

namespace offtrack::geom::bicycle {

ConstraintMatrix constraint_matrix(const BicycleParams& p, const Coords<double>& x) {
  using J = Jet<double, 1>;
  ConstraintMatrix A;
  for (int j = 0; j < 9; ++j) {
    Coords<J> y;
    for (int k = 0; k < 9; ++k) y[k] = J(x[k]);
    y[j] = J::variable(x[j]);
    const Vec3<J> r = rear_contact_material_point(p, x, y);
    const Vec3<J> f = front_contact_material_point(p, x, y);
    const J hr = rear_height_eq2(p, y[ix::pitch], y[ix::roll], y[ix::ob_z]);
    const J hf = front_height_eq3(p, y[ix::pitch], y[ix::roll], y[ix::steer], y[ix::ob_z]);
    A(0, j) = r[0][1];
    A(1, j) = r[1][1];
    A(2, j) = f[0][1];
    A(3, j) = f[1][1];
    A(4, j) = hr[1];
    A(5, j) = hf[1];
  }
  return A;
}

Rates consistent_rates(const ConstraintMatrix& A, double roll_rate, double steer_rate,
                       double rear_spin_rate) {
  const Eigen::Matrix<double, 6, 6> Ad = A.leftCols<6>();
  const Eigen::Vector3d qi(roll_rate, steer_rate, rear_spin_rate);
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(Ad);
  if (lu.rank() < 6 || std::abs(lu.determinant()) < 1e-12 * std::pow(Ad.norm(), 6))
    throw std::invalid_argument("consistent_rates: the dependent 6 x 6 block of A is singular");
  Rates xd;
  xd.head<6>() = lu.solve(-A.rightCols<3>() * qi);
  xd.tail<3>() = qi;
  return xd;
}

Eigen::MatrixXd null_space(const ConstraintMatrix& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s(i) > 1e-12 * s(0)) ++rank;
  return svd.matrixV().rightCols(9 - rank);
}

}  // namespace offtrack::geom::bicycle

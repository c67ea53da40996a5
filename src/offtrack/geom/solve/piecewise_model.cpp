// Piecewise trajectory models. See piecewise_model.hpp.
#include "offtrack/geom/solve/piecewise_model.hpp"

#include <algorithm>
#include <cmath>

#include "offtrack/geom/solve/exact_tractrix.hpp"

namespace offtrack::geom::detail {

namespace {
// -cos(pi k / 6), k = 0..6: the Chebyshev–Lobatto nodes on [-1, 1], increasing.
constexpr double kLobatto[DensePiece::kNodes] = {-1.0, -0.86602540378443864676, -0.5, 0.0,
                                                 0.5,  0.86602540378443864676,  1.0};
static_assert(DensePiece::kNodes == 7);
}  // namespace

double dense_node(double s0, double s1, int k) {
  if (k == 0) return s0;
  if (k == DensePiece::kNodes - 1) return s1;
  return 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * kLobatto[k];
}

namespace {

double piece_start(const Piece& p) {
  return std::visit([](const auto& q) { return q.s0; }, p);
}

// Barycentric interpolation on Chebyshev–Lobatto nodes: weights (-1)^k, halved at the ends.
void interpolate(const DensePiece& p, double s, std::span<double> theta) {
  const std::size_t n = theta.size();
  constexpr int K = DensePiece::kNodes;
  double den = 0.0;
  std::fill(theta.begin(), theta.end(), 0.0);
  for (int k = 0; k < K; ++k) {
    const double xk = dense_node(p.s0, p.s1, k);
    const double d = s - xk;
    if (d == 0.0) {
      std::copy_n(p.theta.begin() + k * n, n, theta.begin());
      return;
    }
    double wk = (k % 2 == 0) ? 1.0 : -1.0;
    if (k == 0 || k == K - 1) wk *= 0.5;
    const double c = wk / d;
    den += c;
    for (std::size_t j = 0; j < n; ++j) theta[j] += c * p.theta[k * n + j];
  }
  for (double& t : theta) t /= den;
}

}  // namespace

void PiecewiseModel::add(Piece piece) {
  starts_.push_back(piece_start(piece));
  pieces_.push_back(std::move(piece));
}

void PiecewiseModel::headings(double s, std::span<double> theta) const {
  // The last piece whose start is <= s.
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  const std::size_t k =
      it == starts_.begin() ? 0 : static_cast<std::size_t>(it - starts_.begin()) - 1;
  const Piece& piece = pieces_[k];
  if (const auto* d = std::get_if<DensePiece>(&piece)) {
    interpolate(*d, std::clamp(s, d->s0, d->s1), theta);
  } else {
    const auto& t = std::get<TractrixPiece>(piece);
    const double sc = std::clamp(s, t.s0, t.s1);
    const PathPoint lead = path_.at(sc, t.segment);
    const double tau = lead.direction * (sc - t.s0);
    theta[0] = lead.heading - tractrix_steer(t.u0, lead.curvature, t.wheelbase, tau);
  }
}

}  // namespace offtrack::geom::detail

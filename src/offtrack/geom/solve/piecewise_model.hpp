// Internal: a trajectory model made of pieces over s, each with its own representation.
#pragma once

#include <span>
#include <variant>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/solve/trajectory.hpp"

namespace offtrack::geom::detail {

/// Headings sampled at the Chebyshev–Lobatto nodes of [s0, s1] and interpolated barycentrically.
/// The Dormand–Prince continuous extension is a quartic in s, so kNodes >= 5 reproduces it exactly.
struct DensePiece {
  static constexpr int kNodes = 7;
  double s0 = 0, s1 = 0;
  std::vector<double> theta;  ///< kNodes x units, node-major
};

/// A single unit whose front point runs on a straight or an arc (constant facing curvature):
/// closed form, see exact_tractrix.hpp.
struct TractrixPiece {
  double s0 = 0, s1 = 0;
  std::size_t segment = 0;  ///< path segment index (for the lead heading h(s))
  double u0 = 0;            ///< steer angle h - theta at s0, radians
  double wheelbase = 0;
};

using Piece = std::variant<DensePiece, TractrixPiece>;

class PiecewiseModel final : public TrajectoryModel {
 public:
  PiecewiseModel(Path path, std::size_t units) : path_(std::move(path)), units_(units) {}
  void add(Piece piece);
  void headings(double s, std::span<double> theta) const override;
  std::size_t units() const { return units_; }
  const Path& path() const { return path_; }

 private:
  Path path_;
  std::size_t units_;
  std::vector<Piece> pieces_;
  std::vector<double> starts_;  ///< s0 of each piece, for the lookup
};

/// Chebyshev–Lobatto node k of DensePiece on [s0, s1] (k = 0 is s0, kNodes-1 is s1).
double dense_node(double s0, double s1, int k);

}  // namespace offtrack::geom::detail

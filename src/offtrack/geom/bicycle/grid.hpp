// The pitch surface x1(x7, x8) of the toroidal-wheel bicycle on a regular grid (the data of
// Wang 2016 Fig. 2), each point by solve_pitch() warm-started from its neighbour (the previous
// point of the row, or the first point of the previous row). Same accuracy as solve_pitch():
// 1e-14 rad at every node.
#pragma once

#include <vector>

#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::geom::bicycle {

struct PitchGrid {
  std::vector<double> steer;  ///< x8 of each column, rad, increasing
  std::vector<double> roll;   ///< x7 of each row, rad, increasing
  std::vector<double> pitch;  ///< x1 at (steer[i], roll[j]) is pitch[j * steer.size() + i], rad
  long newton_steps = 0;      ///< total residual evaluations of the Newton iterations
};

/// n_steer x n_roll nodes (each >= 2) spanning [steer0, steer1] x [roll0, roll1] (rad, increasing).
/// Throws NoContactSolution (bicycle_pitch.hpp) if any node has none.
PitchGrid pitch_grid(const BicycleParams& p, double steer0, double steer1, int n_steer,
                     double roll0, double roll1, int n_roll);

}  // namespace offtrack::geom::bicycle

#include "offtrack/geom/bicycle/grid.hpp"

#include <cmath>
#include <stdexcept>

#include "offtrack/geom/bicycle/pitch.hpp"

namespace offtrack::geom::bicycle {

PitchGrid pitch_grid(const BicycleParams& p, double steer0, double steer1, int n_steer,
                     double roll0, double roll1, int n_roll) {
  if (n_steer < 2 || n_roll < 2 || !(steer1 > steer0) || !(roll1 > roll0))
    throw std::invalid_argument("pitch_grid: needs >= 2 nodes each way over increasing ranges");
  PitchGrid g;
  for (int i = 0; i < n_steer; ++i)
    g.steer.push_back(steer0 + (steer1 - steer0) * i / (n_steer - 1));
  for (int j = 0; j < n_roll; ++j) g.roll.push_back(roll0 + (roll1 - roll0) * j / (n_roll - 1));
  g.pitch.resize(g.steer.size() * g.roll.size());
  double row_start = upright_pitch(p);
  for (std::size_t j = 0; j < g.roll.size(); ++j) {
    double guess = row_start;
    for (std::size_t i = 0; i < g.steer.size(); ++i) {
      const PitchSolution s = solve_pitch(p, g.roll[j], g.steer[i], guess);
      g.pitch[j * g.steer.size() + i] = s.pitch;
      g.newton_steps += s.iterations;
      guess = s.pitch;
      if (i == 0) row_start = s.pitch;
    }
  }
  return g;
}

}  // namespace offtrack::geom::bicycle

// Geometric parameters of the Whipple–Carvallo benchmark bicycle with toroidal tyres
// (Wang 2016, "Symbolic derivation of bicycle kinematics with toroidal wheels", Table 1, after
// Meijaard & Schwab 2006).
//
// Units: lengths in metres, the caster (head) angle lambda in radians, measured from the vertical
// backwards (the steering axis leans back by lambda). A tyre is a torus: the wheel (major) radius
// R is from the wheel centre to the centre of the crown circle, the crown (minor) radius r is the
// radius of that circle; r = 0 is the knife-edge wheel of the original benchmark.
#pragma once

#include <numbers>

namespace offtrack::geom {

struct BicycleParams {
  double w = 1.02;                         ///< wheelbase, m (> 0)
  double c = 0.08;                         ///< trail, m (finite, any sign)
  double lambda = 0.1 * std::numbers::pi;  ///< caster angle, rad, in (-pi/2, pi/2)
  double R_r = 0.3;                        ///< rear wheel radius, m (> 0)
  double r_r = 0.02;                       ///< rear crown radius, m (0 <= r_r < R_r)
  double R_f = 0.35;                       ///< front wheel radius, m (> 0)
  double r_f = 0.015;                      ///< front crown radius, m (0 <= r_f < R_f)

  /// Front wheel centre offset from the steering axis (fork offset), Wang 2016 after Table 1
  /// (citing Frosali & Ricci 2012): d = (R_f + r_f) sin(lambda) - c cos(lambda), m.
  double d() const;
};

/// Table 1 of Wang 2016 (the defaults above).
inline BicycleParams wang2016_table1() {
  return {};
}

/// Throws std::invalid_argument naming the first bad parameter: non-finite values, w <= 0,
/// R <= 0, r < 0, r >= R, |lambda| >= pi/2.
void validate(const BicycleParams& p);

}  // namespace offtrack::geom

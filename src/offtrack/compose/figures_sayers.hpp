// Figures of Sayers 1986 (Vehicle offtracking models, TRR 1052; catalogue entries:
// sayers_figures() in figures.hpp), drawn from the solver (geom/solve/solve.hpp) on his Table 1
// tractor-semitrailer (templates/vehicles/sayers-table1.toml, given as a value):
//   sayers-2   Fig. 2: the two linked bicycle models (L_1, lambda_1, L_2) on the vehicle's plan;
//   sayers-3   Fig. 3: the Pythagoras diagram of eq. (1) for the tractor alone in a steady turn;
//   sayers-4   Fig. 4: eqs. (1)-(3) for the tractor-semitrailer in a steady turn;
//   sayers-11  Fig. 11: the 41-ft right turns of 90, 180, 270 and 360 degrees overlaid;
//   sayers-13  Fig. 13: the plan view of the 1080-degree turn's traces (front axle, semitrailer
//              axle centre, its inner and outer wheels), each trace's pushed stretch marked;
//   sayers-13-offtracking  the same turn as radial offtracking against distance, the interval in
//              which the semitrailer axle is pushed backwards marked (geom/solve/events.hpp).
// The data functions below are what the figures draw, so tests can hold them against the solver
// and the paper. Units: metres and radians in, the figures draw in feet (as the paper does).
#pragma once

#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/solve/events.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::compose {

/// Sayers' input path (Figs. 11-13): from (0, -approach) heading north (+y), a straight of
/// `approach`, a RIGHT arc of `radius` through `turn` radians, then a straight of `exit` (0: none).
/// The turn centre is (radius, 0). Metres, radians.
geom::Path sayers_turn_path(double approach, double radius, double turn, double exit);

/// The traces of Fig. 11 for one turn (metres): the input path (front-axle centre), the path 4 ft
/// (1.2192 m) to its left, the left front corner of the tractor (unit 1's front-left body corner)
/// and the midpoint between the right outside wheels of the last unit (its rear axle, y =
/// -track/2), sampled at `samples` + 1 equal steps of the lead path's arc length; adaptive solver,
/// tolerance 1e-8 m.
struct SayersTurnTraces {
  double turn = 0;        ///< radians
  std::vector<double> s;  ///< lead-path arc length of each sample, metres
  std::vector<geom::Vec2> lead, left_path, front_corner, rear_wheels;
};
SayersTurnTraces sayers_turn_traces(const geom::Vehicle& vehicle, double approach, double radius,
                                    double turn, double exit, int samples);

/// Fig. 13: offtracking of the last unit's rear axle, radius - |R_N - centre| (metres, + inboard),
/// against the distance travelled by the front axle from the start of the arc (metres), at
/// `samples` + 1 points of the arc; and the pushed-backwards intervals of any unit (geom events,
/// s converted to that distance).
struct SayersOfftracking {
  std::vector<double> distance, offtracking;
  std::vector<geom::Event> pushed;  ///< s_begin, s_end: distance from the start of the arc
};
SayersOfftracking sayers_offtracking(const geom::Vehicle& vehicle, double approach, double radius,
                                     double turn, int samples);

/// Fig. 13 as a plan view (metres): at `samples` + 1 equal steps of the arc (from its start), the
/// front-axle centre, the last unit's axle centre and its inner (right, y = -track/2) and outer
/// (left) wheels; and for each of the three rear points the intervals in which it runs backwards
/// (its velocity along the unit's heading negative), located to 1e-6 m of lead travel by
/// bisection on central differences of the solved positions. Distances from the start of the arc.
struct SayersPushedStretch {
  double begin = 0, end = 0;  ///< front-axle travel from the start of the arc, metres
};
struct SayersFig13Traces {
  std::vector<double> distance;  ///< front-axle travel from the start of the arc, metres
  std::vector<geom::Vec2> lead, axle, inner, outer;
  std::vector<SayersPushedStretch> axle_pushed, inner_pushed, outer_pushed;
};
SayersFig13Traces sayers_fig13_traces(const geom::Vehicle& vehicle, double approach, double radius,
                                      double turn, int samples);

/// Figs. 3-4: the vehicle after `laps` counter-clockwise laps with its front point on the circle
/// of `radius` about the origin (starting aligned at (radius, 0) heading north): the settled,
/// steady configuration of eqs. (1)-(3) when it exists. Adaptive solver, tolerance 1e-10 m.
geom::VehicleState sayers_steady_configuration(const geom::Vehicle& vehicle, double radius,
                                               int laps);

}  // namespace offtrack::compose

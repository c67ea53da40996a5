// Solving a vehicle along a path: the three methods.
#pragma once

#include <optional>
#include <vector>

#include "offtrack/geom/path/path.hpp"
#include "offtrack/geom/solve/events.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/solve/work.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"

namespace offtrack::geom {

enum class Method {
  adaptive,  ///< Dormand–Prince 5(4) with error control and dense output (Boost.Odeint), restarted
             ///< at every segment boundary. Global position error ~ tolerance on forward motion.
  exact,   ///< closed forms for a single unit on straights and arcs (Möbius / Riccati form of
           ///< Alexander–Maddocks (5.3), (5.5), (5.7)); elsewhere falls back to adaptive, noted.
  sayers,  ///< Sayers 1986 eqs. (10)-(23) at a fixed step, as his program did.
};

struct SolveOptions {
  Method method = Method::adaptive;
  double tolerance = 1e-8;  ///< adaptive: position error target, metres (> 0)
  double step = 0.3048;     ///< sayers: lead-point step Delta s, metres (> 0; his default is 1 ft)
  /// Initial unit headings (radians), one per unit; empty: all aligned with the path start.
  std::vector<double> initial_headings;
  bool detect_events = true;
  /// adaptive: the work cap (integration steps x units, work.hpp); WorkLimitError past it.
  double max_work = kMaxIntegrationWork;
};

/// Solves `vehicle` along `path`. Throws std::invalid_argument on invalid options (non-positive or
/// non-finite tolerance/step, wrong number of initial headings). A vehicle that exceeds its
/// steering lock or articulation limit is still solved; see Trajectory::events.
Trajectory solve(const Vehicle& vehicle, const Path& path, const SolveOptions& options = {});

}  // namespace offtrack::geom

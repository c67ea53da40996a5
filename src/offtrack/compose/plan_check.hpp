// A maneuver checked against a base plan: the request (which plan, which obstacle layers, the
// clearance, where the maneuver lies on the plan) and the conflicts found
// (geom/swept/clearance.hpp). Shared by `analyze`, `envelope` and `render` (the command line and a
// template's [plan] both make a PlanRequest: cli/plan_check.hpp).
//
// Frames. A path point p (metres, the path's local frame) lies in plan coordinates at
//   P = path origin + place + R(rotation) p
// (the path origin is the plan origin when the path follows a plan; `place` puts a maneuver built
// at the origin, such as an AASHTO design turn, at its station). Obstacles are mapped into the
// path frame by the inverse, with the large origins cancelled first, so nothing loses millimetres
// at state-plane coordinates.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/geom/solve/trajectory.hpp"
#include "offtrack/geom/swept/clearance.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/plan.hpp"

namespace offtrack::compose {

struct PlanRequest {
  std::optional<io::Plan> plan;        ///< none: no plan (a clearance alone may still be asked)
  std::vector<std::string> obstacles;  ///< layers the region must not cross
  std::vector<std::string> show;       ///< layers drawn under a sheet
  Location obstacles_where;            ///< where the obstacle layers were named
  std::string obstacles_key = "--obstacles";
  double clearance = 0;        ///< metres, >= 0
  geom::Vec2 place{0.0, 0.0};  ///< metres
  double rotation = 0;         ///< radians CCW
  bool pass_through = false;   ///< DXF: copy the plan's own layers
};

struct PlanConflict {
  std::string layer, handle;
  geom::Conflict conflict;  ///< path frame, metres
  geom::Vec2 plan_xy;       ///< where, plan coordinates, metres
};

/// The rigid map of the path frame into plan coordinates (metres).
struct ToPlan {
  geom::Vec2 origin{0.0, 0.0};  ///< path origin + place
  double rotation = 0;
  geom::Vec2 operator()(const geom::Vec2& p) const;
  bool identity() const { return origin == geom::Vec2(0.0, 0.0) && rotation == 0; }
};

struct PlanCheck {
  bool active = false;   ///< a plan was given
  double clearance = 0;  ///< metres
  double arc_tolerance = 0.001;
  std::vector<geom::PolygonWithHoles> region;  ///< envelope + clearance, path frame
  std::vector<PlanConflict> conflicts;
  io::Plan plan;
  std::vector<std::string> show;
  bool pass_through = false;
  geom::Vec2 shift{0.0, 0.0};  ///< plan local -> path frame, before the rotation
  double rotation = 0;         ///< radians
  geom::Vec2 place{0.0, 0.0};  ///< metres
  ToPlan to_plan;              ///< path frame -> plan coordinates

  /// A plan-local point (io::PlanShape::points) in the path frame.
  geom::Vec2 to_path(const geom::Vec2& plan_local) const;
};

/// Runs the check: the region (envelope grown by the clearance, when > 0) and, with a plan, the
/// conflicts with its obstacle layers. Throws InputError for a missing layer.
PlanCheck check_plan(const PlanRequest& request, const geom::Vec2& path_origin,
                     const geom::Trajectory& traj, const geom::SweptPath& swept);

}  // namespace offtrack::compose

// The plan check. See plan_check.hpp.
#include "offtrack/compose/plan_check.hpp"

#include <cmath>

#include "offtrack/geom/solve/work.hpp"

namespace offtrack::compose {
namespace {

geom::Vec2 rotate(const geom::Vec2& p, double a) {
  return {std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()};
}

}  // namespace

geom::Vec2 ToPlan::operator()(const geom::Vec2& p) const {
  return origin + rotate(p, rotation);
}

geom::Vec2 PlanCheck::to_path(const geom::Vec2& q) const {
  return rotate(q + shift, -rotation);
}

PlanCheck check_plan(const PlanRequest& r, const geom::Vec2& path_origin,
                     const geom::Trajectory& traj, const geom::SweptPath& swept) {
  PlanCheck c;
  c.clearance = r.clearance;
  c.place = r.place;
  c.rotation = r.rotation;
  c.to_plan = ToPlan{path_origin + r.place, r.rotation};
  if (!r.plan) {
    if (c.clearance > 0) c.region = geom::offset_envelope(swept.envelope, c.clearance);
    return c;
  }
  c.active = true;
  c.plan = *r.plan;
  c.show = r.show;
  c.pass_through = r.pass_through;
  c.region = geom::offset_envelope(swept.envelope, c.clearance, c.arc_tolerance);
  // plan local q -> path frame p = R(-rot) (q + shift), shift = plan origin - path origin - place.
  c.shift = c.plan.origin - path_origin - c.place;
  std::vector<geom::Obstacle> obstacles;
  std::vector<const io::PlanShape*> shapes;
  for (const std::string& layer : r.obstacles)
    for (const io::PlanShape* s : c.plan.on_layer(layer, r.obstacles_where, r.obstacles_key)) {
      geom::Obstacle o;
      for (const geom::Vec2& q : s->points) o.points.push_back(c.to_path(q));
      o.bulges = s->bulges;
      o.closed = s->closed;
      obstacles.push_back(std::move(o));
      shapes.push_back(s);
    }
  // Work caps (geom/solve/work.hpp): the flattened obstacles, then the conflicts to locate.
  const geom::ConflictOptions options;
  geom::check_work(geom::estimate_obstacle_work(obstacles, options.flatten_tolerance),
                   geom::kMaxObstacleWork, "obstacle vertices after flattening the plan's arcs",
                   "draw the obstacles on layers of their own, or name fewer --obstacles layers");
  std::vector<geom::Conflict> found = geom::find_conflicts(c.region, obstacles, options);
  geom::check_work(static_cast<double>(found.size()), static_cast<double>(geom::kMaxConflicts),
                   "conflicts",
                   "so many conflicts mean a misplaced plan (check --place and the plan's units) "
                   "or the wrong --obstacles layers");
  geom::check_work(
      static_cast<double>(found.size()) * static_cast<double>(swept.samples.size()),
      geom::kMaxLocateWork, "conflict x sample tests to locate the conflicts",
      "a long path with many conflicts: check the plan's placement, or split the path");
  geom::locate(found, traj, swept.samples, c.clearance, swept.tolerance);
  for (geom::Conflict& k : found) {
    PlanConflict pc;
    pc.layer = shapes[k.obstacle]->layer;
    pc.handle = shapes[k.obstacle]->handle;
    pc.plan_xy = c.to_plan(k.where);
    pc.conflict = std::move(k);
    c.conflicts.push_back(std::move(pc));
  }
  return c;
}

}  // namespace offtrack::compose

#include "offtrack/compose/vehicle_drawing.hpp"

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::compose {
namespace {

using geom::Vec2;
using render::Ring;

// Tyre footprint drawn at each wheel, inboard of the outer tyre face (drawing only): a truck or
// bus tyre (40 in x 11 in, 1.0 m x 0.28 m) on an axle wider than 2.2 m, else a car tyre
// (0.65 m x 0.2 m).
struct Tyre {
  double length, width;
};
Tyre tyre_for(double track) {
  return track > 2.2 ? Tyre{1.0, 0.28} : Tyre{0.65, 0.2};
}

Ring rectangle(const Vec2& centre, double heading, double length, double width) {
  const Vec2 e = geom::unit(heading), n = geom::left_normal(heading);
  const Vec2 a = 0.5 * length * e, b = 0.5 * width * n;
  return {centre + a + b, centre - a + b, centre - a - b, centre + a - b};
}

}  // namespace

std::vector<Ring> vehicle_bodies(const geom::Vehicle& v, const geom::VehicleState& st) {
  std::vector<Ring> out;
  for (std::size_t j = 0; j < v.size(); ++j) {
    const auto corners = geom::body_corners(v, st, j);
    out.emplace_back(corners.begin(), corners.end());
  }
  return out;
}

void add_vehicle_outline(render::Layer& layer, const geom::Vehicle& v,
                         const geom::VehicleState& st) {
  for (std::size_t j = 0; j < v.size(); ++j) {
    const auto corners = geom::body_corners(v, st, j);
    layer.add(render::Polyline{{corners.begin(), corners.end()}, true}, "vehicle_outline");
    const geom::Unit& u = v.units[j];
    const double th = st.theta[j];
    const Vec2 e = geom::unit(th), n = geom::left_normal(th);
    for (double x : geom::physical_axles(u, j == 0)) {
      const Vec2 axle = st.front[j] - x * e;
      const bool steered = j == 0 && x == 0.0;
      const double heading = steered ? st.lead.heading : th;
      const Tyre tyre = tyre_for(u.track);
      for (int side : {+1, -1}) {
        const Vec2 c = axle + side * (0.5 * u.track - 0.5 * tyre.width) * n;
        layer.add(render::Polygon{{rectangle(c, heading, tyre.length, tyre.width)}},
                  "vehicle_wheels");
      }
      // The axle itself, a thin line between the wheels.
      layer.add(render::Polyline{{axle + 0.5 * u.track * n, axle - 0.5 * u.track * n}, false},
                "vehicle_wheels");
    }
  }
}

geom::VehicleState straight_state(const geom::Vehicle& v, const Vec2& lead, double heading) {
  geom::VehicleState st;
  st.lead.position = lead;
  st.lead.heading = heading;
  const Vec2 e = geom::unit(heading);
  Vec2 front = lead;
  for (const geom::Unit& u : v.units) {
    const Vec2 rear = front - u.wheelbase * e;
    st.theta.push_back(heading);
    st.front.push_back(front);
    st.rear.push_back(rear);
    front = rear + u.hitch * e;
  }
  return st;
}

}  // namespace offtrack::compose

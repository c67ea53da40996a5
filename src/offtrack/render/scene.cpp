#include "offtrack/render/scene.hpp"

#include <algorithm>

namespace offtrack::render {

Layer& Layer::add(Shape shape, std::string role) {
  items.push_back(Item{std::move(shape), std::move(role)});
  return *this;
}

void Box::extend(const Vec2& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Box::extend(const Box& b) {
  if (b.empty) return;
  extend(b.min);
  extend(b.max);
}

Layer& Scene::layer(const std::string& name, Space space) {
  auto it =
      std::find_if(layers.begin(), layers.end(), [&](const Layer& l) { return l.name == name; });
  if (it != layers.end()) return *it;
  layers.push_back(Layer{name, space, {}});
  return layers.back();
}

const Layer* Scene::find(const std::string& name) const {
  auto it =
      std::find_if(layers.begin(), layers.end(), [&](const Layer& l) { return l.name == name; });
  return it == layers.end() ? nullptr : &*it;
}

namespace {

struct BoundsVisitor {
  Box& box;
  void rings(const std::vector<Ring>& rs) const {
    for (const Ring& r : rs)
      for (const Vec2& p : r) box.extend(p);
  }
  void circle(const Vec2& c, double r) const {
    box.extend(Vec2(c.x() - r, c.y() - r));
    box.extend(Vec2(c.x() + r, c.y() + r));
  }
  void operator()(const Polyline& s) const {
    for (const Vec2& p : s.points) box.extend(p);
  }
  void operator()(const Polygon& s) const { rings(s.rings); }
  void operator()(const Hatch& s) const { rings(s.rings); }
  void operator()(const Circle& s) const { circle(s.centre, s.radius); }
  void operator()(const Arc& s) const { circle(s.centre, s.radius); }
  void operator()(const Text& s) const { box.extend(s.anchor); }
  void operator()(const Dimension& s) const {
    box.extend(s.a);
    box.extend(s.b);
  }
  void operator()(const RadialDimension& s) const {
    box.extend(s.centre);
    box.extend(s.centre + s.radius * geom::unit(s.angle));
  }
};

}  // namespace

Box world_bounds(const Scene& scene) {
  Box box;
  for (const Layer& l : scene.layers) {
    if (l.space != Space::world) continue;
    for (const Item& it : l.items) std::visit(BoundsVisitor{box}, it.shape);
  }
  return box;
}

}  // namespace offtrack::render

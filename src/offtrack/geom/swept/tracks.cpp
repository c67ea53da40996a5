// The tracks of a swept path: which points are traced, their names, and the template set
// (outer front corner and wheel, inner rear wheel). See swept.hpp.
#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::geom {

namespace {

std::string unit_label(const Unit& u, std::size_t j) {
  return u.name.empty() ? fmt::format("unit {}", j + 1)
                        : fmt::format("unit {} ({})", j + 1, u.name);
}

const char* side_word(int side) {
  return side > 0 ? "left" : "right";
}

int checked_side(int turn_side) {
  if (turn_side != 1 && turn_side != -1)
    throw std::invalid_argument(
        fmt::format("turn_side must be +1 (left turn) or -1 (right turn), got {}", turn_side));
  return turn_side;
}

template <class Pred>
const Track& find_track(const std::vector<Track>& tracks, const char* what, Pred pred) {
  for (const Track& t : tracks)
    if (pred(t)) return t;
  throw std::logic_error(fmt::format("swept path has no {} track", what));
}

}  // namespace

const Track& SweptPath::outer_front_corner(int turn_side) const {
  const int outer = -checked_side(turn_side);
  return find_track(tracks, "outer front corner", [&](const Track& t) {
    return t.kind == TrackKind::body_corner && t.unit == 0 && t.front && t.side == outer;
  });
}

const Track& SweptPath::outer_front_wheel(int turn_side) const {
  const int outer = -checked_side(turn_side);
  return find_track(tracks, "outer front wheel", [&](const Track& t) {
    return t.kind == TrackKind::wheel && t.unit == 0 && t.axle == 0 && t.side == outer;
  });
}

const Track& SweptPath::inner_rear_wheel(int turn_side) const {
  const int inner = checked_side(turn_side);
  std::size_t last = 0;
  int axle = -1;
  for (const Track& t : tracks)
    if (t.kind == TrackKind::wheel && (t.unit > last || (t.unit == last && t.axle > axle))) {
      last = t.unit;
      axle = t.axle;
    }
  return find_track(tracks, "inner rear wheel", [&](const Track& t) {
    return t.kind == TrackKind::wheel && t.unit == last && t.axle == axle && t.side == inner;
  });
}

namespace detail {

std::vector<TrackSpec> track_specs(const Vehicle& v) {
  std::vector<TrackSpec> specs;
  {
    TrackSpec t;
    t.track.kind = TrackKind::lead_point;
    t.track.name = "lead point";
    t.x = v.units[0].wheelbase;
    specs.push_back(std::move(t));
  }
  for (std::size_t j = 0; j < v.size(); ++j) {
    const Unit& u = v.units[j];
    const std::string label = unit_label(u, j);
    const std::vector<double> axles = physical_axles(u, j == 0);
    for (std::size_t a = 0; a < axles.size(); ++a) {
      for (int side : {+1, -1}) {
        TrackSpec t;
        t.track.kind = TrackKind::wheel;
        t.track.unit = j;
        t.track.axle = static_cast<int>(a);
        t.track.side = side;
        if (axles.size() == 1)
          t.track.name = fmt::format("{} {} wheel", label, side_word(side));
        else if (axles.size() == 2)
          t.track.name =
              fmt::format("{} {} {} wheel", label, side_word(side), a == 0 ? "front" : "rear");
        else
          t.track.name = fmt::format("{} {} wheel, axle {} of {}", label, side_word(side), a + 1,
                                     axles.size());
        t.x = u.wheelbase - axles[a];
        t.y = side * 0.5 * u.track;
        specs.push_back(std::move(t));
      }
    }
    const struct {
      bool front;
      int side;
      const char* word;
    } corners[4] = {{true, +1, "front-left"},
                    {false, +1, "rear-left"},
                    {false, -1, "rear-right"},
                    {true, -1, "front-right"}};
    for (const auto& c : corners) {
      TrackSpec t;
      t.track.kind = TrackKind::body_corner;
      t.track.unit = j;
      t.track.side = c.side;
      t.track.front = c.front;
      t.track.name = fmt::format("{} {} corner", label, c.word);
      t.x = c.front ? u.body_front_x() : u.body_rear_x();
      t.y = c.side * 0.5 * u.width;
      specs.push_back(std::move(t));
    }
    if (j + 1 < v.size()) {
      TrackSpec t;
      t.track.kind = TrackKind::hitch;
      t.track.unit = j;
      t.track.name = fmt::format("{} hitch", label);
      t.x = u.hitch;
      specs.push_back(std::move(t));
    }
  }
  return specs;
}

}  // namespace detail

}  // namespace offtrack::geom

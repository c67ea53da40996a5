// Internal (not installed): the label placer's candidates. Each movable label (layout.hpp) gets
// a list of poses in order of preference, built here from its dimension line or its target; the
// placer (placer.hpp) takes the first free one. Paper mm, angles in radians CCW.
//
// Memory. A radius label has ~10 000 candidates, a sheet ~35 000, and none is stored: a label
// keeps how to make its candidates (Pending::make), and the placer has them made, in order, into
// a sink that tests each and stops at the first that will do (a candidate holds its leader in
// place: no allocation either).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "offtrack/render/text_block.hpp"

namespace offtrack::render::detail {

/// The line drawn to a label placed away from its spot: none, an extension line (two points) or a
/// leader with its landing (three), paper mm.
class Leader {
 public:
  Leader() = default;
  Leader(const Vec2& a, const Vec2& b) : points_{a, b, Vec2(0, 0)}, size_(2) {}
  Leader(const Vec2& a, const Vec2& b, const Vec2& c) : points_{a, b, c}, size_(3) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Vec2& operator[](std::size_t i) const { return points_[i]; }
  /// The polyline, for drawing.
  std::vector<Vec2> polyline() const { return {points_.begin(), points_.begin() + size_}; }

 private:
  std::array<Vec2, 3> points_{Vec2(0, 0), Vec2(0, 0), Vec2(0, 0)};
  std::size_t size_ = 0;
};

/// One position for a label, with the line drawn if it is taken.
struct Candidate {
  Pose pose;
  Leader leader;           // extension line or leader (paper mm), often none
  bool is_leader = false;  // placed away from its preferred spot
  double angle = 0;        // a radial dimension's leader direction (radians)
};

/// Takes the candidates of a label one by one, in order of preference; returns false to stop.
using CandidateSink = std::function<bool(const Candidate&)>;
/// Makes a label's candidates for its block into a sink, in order of preference, until it stops;
/// returns false if it stopped.
using CandidateMaker = std::function<bool(const Block&, const CandidateSink&)>;

/// A radial dimension whose leader turns with its label: drawn once the label is placed.
struct Radial {
  Vec2 centre;  // paper mm
  double radius = 0, arrow = 0;
  std::size_t layer = 0;
  bool obstacle = true;
  double separation = 0;  // least angle from the radials placed before it about the same centre
};

/// One movable label waiting for the placer.
struct Pending {
  Block block;
  std::string role;
  std::size_t label_layer = 0, leader_layer = 0;
  CandidateMaker make;  // its candidates (at least one), made each time the placer asks
  std::optional<Radial> radial;
  std::optional<Vec2> target;  // the point a Text names (paper mm): its own marker may be near
};

/// Most label positions tried along one line (along()).
inline constexpr int kMaxAlongPositions = 2000;

// Each of these makes candidates into `out` and returns false if it stopped.

/// Candidates along a line from `from` to `to` (paper mm; the label's text runs along it), on
/// either side, centred at distances from `from` sorted by closeness to `preferred` (0..1); the
/// label's near end at least `min_t` mm from `from`.
bool along(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& to,
           double preferred, double line_half_width, double min_t = 0);

/// Candidates beyond the end `tip` of a line coming from `from`: the text on an extension line,
/// its near end `min_mm` to `max_mm` mm beyond the tip.
bool beyond(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& tip,
            double line_half_width, double max_mm = 40, double min_mm = 1);

/// Candidates beyond the end `tip` of a line coming from `from` with a horizontal landing, as CAD
/// draws a leader: an extension of `gap` mm along the line, then a shelf under the horizontal
/// text, to the side the line points to. For a long label that does not fit along its leader.
bool landing(const CandidateSink& out, const Block& b, const Vec2& from, const Vec2& tip,
             double line_half_width, double max_mm = 30);

/// Candidates around a point `target` for an unrotated block: its preferred pose first, then the
/// compass positions at growing distances (with a leader beyond the first ring).
bool around(const CandidateSink& out, const Block& b, const Pose& preferred, const Vec2& target);

}  // namespace offtrack::render::detail

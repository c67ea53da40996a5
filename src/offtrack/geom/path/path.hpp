// The path of a vehicle's lead point (centre of the steered front axle): a start pose and a
// sequence of tangent-continuous straight, circular-arc and clothoid-spiral segments, any of which
// may be driven in reverse.
//
// Arc length s (metres) is the distance travelled by the lead point, measured from the start; it
// increases monotonically even while reversing. The state at s is
//   position p(s); facing heading h(s) (radians, the direction the vehicle's nose points —
//   continuous over the whole path, including at cusps); driving direction sigma = +1 forward / -1
//   reverse; facing curvature kappa(s) (1/m, positive when the turn centre is on the vehicle's
//   left).
// so that dp/ds = sigma * (cos h, sin h) and dh/ds = sigma * kappa. A reverse arc with turn "left"
// has its centre on the vehicle's left, as the driver sees it; backing round it the heading
// decreases. Where sigma changes sign the path has a cusp: position and h are continuous, the
// direction of travel flips.
//
// Evaluation is exact to rounding:
//  - straights and arcs by the sinc form of Sayers 1986 eqs. (7)-(8), so kappa = 0 is not a special
//    case;
//  - spirals (kappa linear in s) by the complex Fresnel integral (fresnel.hpp) after completing the
//    square, and for nearly-circular spirals (|dkappa| * length < 1e-3) by a series in the
//    sharpness about the osculating arc, which avoids the cancellation of two nearly equal Fresnel
//    values.
//  Accuracy: |p error| < 1e-14 * (1 + s) m, |h error| < 1e-15 rad (tested against 30-point
//  Gauss–Legendre quadrature on short sub-intervals).
#pragma once

#include <cstddef>
#include <vector>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {

struct Pose {
  Vec2 position{0.0, 0.0};  ///< metres
  double heading = 0.0;     ///< radians, CCW from +x (facing direction)
};

enum class SegmentKind { straight, arc, spiral };

/// One segment, in SI with signed facing curvatures. Construct with the factory functions, which
/// convert from the input-file vocabulary.
struct Segment {
  SegmentKind kind = SegmentKind::straight;
  double length = 0.0;      ///< metres travelled along the segment, > 0
  double kappa_from = 0.0;  ///< facing curvature at the segment start (1/m, + = centre on left)
  double kappa_to =
      0.0;             ///< facing curvature at the segment end (equal to kappa_from unless spiral)
  int direction = +1;  ///< +1 forward, -1 reverse
};

/// A straight of `length` metres (> 0).
Segment make_straight(double length, bool reverse = false);
/// A circular arc of `radius` metres (> 0) sweeping `angle` radians (> 0) with its centre on the
/// vehicle's left (`left` = true) or right.
Segment make_arc(double radius, double angle, bool left, bool reverse = false);
/// A clothoid of `length` metres whose radius changes from `radius_from` to `radius_to` (metres,
/// > 0; +infinity for a straight end), curving to the left or right.
Segment make_spiral(double length, double radius_from, double radius_to, bool left,
                    bool reverse = false);

/// The state of the path at one arc length.
struct PathPoint {
  double s = 0.0;          ///< metres from the start
  Vec2 position;           ///< metres
  double heading = 0.0;    ///< facing heading h, radians (continuous, not wrapped)
  double curvature = 0.0;  ///< facing curvature kappa, 1/m
  int direction = +1;      ///< +1 forward, -1 reverse
};

/// Pose at distance `u` (metres, 0 <= u <= seg.length) along `seg` starting from `start`.
Pose advance(const Pose& start, const Segment& seg, double u);

class Path {
 public:
  /// No segments: length 0 and only the start pose (0, 0, heading 0), segment_start_pose(0); at()
  /// needs a segment. (io's path files that follow a plan hold one until io::resolve.)
  Path() = default;
  /// Throws std::invalid_argument on a non-finite start, an empty segment list, or a segment with a
  /// non-finite or non-positive length or non-finite curvature.
  Path(Pose start, std::vector<Segment> segments);

  const Pose& start() const { return start_; }
  double length() const { return starts_.back(); }
  std::size_t size() const { return segments_.size(); }
  const Segment& segment(std::size_t i) const { return segments_[i]; }
  /// Arc length at which segment i begins (i <= size(); i == size() gives length()).
  double segment_start(std::size_t i) const { return starts_[i]; }
  /// Pose at the start of segment i (i <= size(); i == size() gives the end pose).
  const Pose& segment_start_pose(std::size_t i) const { return poses_[i]; }
  /// Index of the segment containing s; at a boundary, the later segment (except at the end).
  std::size_t segment_index(double s) const;

  /// State at arc length s, clamped to [0, length()].
  PathPoint at(double s) const;
  /// State at arc length s, evaluated on segment i (s may lie on either boundary of segment i,
  /// or beyond it: the segment's formulas continue analytically).
  PathPoint at(double s, std::size_t i) const;
  /// As at(s, i) but without the position (left at the segment start): heading, curvature and
  /// direction only — all the heading equations need, at a fraction of the cost.
  PathPoint tangent_at(double s, std::size_t i) const;

 private:
  Pose start_;
  std::vector<Segment> segments_;
  std::vector<double> starts_{0.0};  ///< size()+1 cumulative arc lengths
  std::vector<Pose> poses_{Pose{}};  ///< size()+1 poses at the segment boundaries
};

}  // namespace offtrack::geom

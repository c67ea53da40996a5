// Turning a corner: Alexander–Maddocks 1988 §6 (the simple 90-degree turn, with vehicle width,
// and its feasibility condition) and §7 (optimal steering of a rigid rectangular body with one
// fixed axle round a corner of interior angle gamma: the distinguished trajectory, its envelope
// and the narrowest lanes a vehicle can turn between).
//
// ---------------------------------------------------------------------------------------------
// §6, the simple turn. A–M's frame: the steering point comes along the +x axis to the origin and
// turns up the +y axis (a right turn); the unit (wheelbase L) starts at right angles to its new
// direction, rear axle at (L, 0). After the steering point has gone s up the y axis, the point a
// perpendicular distance W from the rear axle on the inner side (the inner rear wheel, semi-width
// W) is (6.8)-(6.9); W = 0 gives the rear axle, (6.5)-(6.6), i.e. the linear tractrix (6.7).
// Lanes are measured in the same frame: the road turned from is 0 <= y <= Y, the road turned to
// 0 <= x <= X (X, Y from the steering point's path; the body's outer half-width is not counted).
// The turn stays on the road iff the inner rear wheel never enters {x > X, y > Y}; for W = 0 that
// is (6.12), Y >= L [sech^-1(X/L) - sqrt(1 - (X/L)^2)]. For W > 0 the inner wheel first backs out
// (its path has a cusp where sinh(s/L) = W/L, at x = sqrt(L^2 + W^2)); the condition becomes
// Y >= max(W, y(s_b)) with s_b the larger root of x(s) = X, (6.11) with the + sign.
// Accuracy: closed forms, a few ulp (asinh/asech of well-conditioned arguments).
// Degenerate: X <= W never fits (the wheel tends to x = W); X >= sqrt(L^2 + W^2) needs Y >= W.
//
// ---------------------------------------------------------------------------------------------
// §7, the corner of interior angle gamma (0 < gamma < pi). Frame: the vertex O of the outer
// boundary at the origin; the entry ray (ray 1) along +x, the exit ray (ray 2) along
// u2 = (cos gamma, sin gamma); the road lies in the wedge between them. d1(P) = P.y is the
// distance from the line of ray 1, d2(P) = P . (sin gamma, -cos gamma) from the line of ray 2,
// both positive inside. The vehicle comes in along ray 1 towards O and leaves along ray 2 (a
// right turn: mirror for a left one). Lanes of widths w1, w2 are {0 <= d1 <= w1} and
// {0 <= d2 <= w2} within the wedge; the body must stay in their union.
//
// The vehicle is A–M's rectangle with one fixed axle: body length D = rear + front, the fixed
// axle (the instant centre is always on its line) `rear` ahead of the rear end, full width B. Its
// outer side (the left, towards O) is A–M's zero-width segment: rear end E_a, front end E_b, axle
// A. A–M: for gamma >= pi/2 the optimal trajectory of the rectangle is that of its outer side and
// "the optimal envelope is calculated from the inner edge" — the path of the inner wheel of the
// fixed axle, A + B n_in (n_in the right normal of the heading).
//
// Distinguished position (A–M §7): E_a on ray 1, E_b on ray 2, the normals to the rays there and
// the normal to the body at A concurrent (at the instant centre C). With beta_a, beta_b the
// angles of the triangle O E_a E_b at E_a and E_b, the foot of C on the body divides it into
// rear = D sin(beta_a) cos(beta_b) / sin(gamma) and front = D sin(beta_b) cos(beta_a) / sin(gamma),
// whence beta_a - beta_b = asin((rear - front) sin(gamma) / D), beta_a + beta_b = pi - gamma:
// a closed form for the root (derived here; A–M only assert existence and uniqueness). It is
// unique on the principal branch: rear(beta_b) is monotone there.
//
// Distinguished trajectory, parameter t (metres, the distance travelled by the end being
// steered along its ray): t <= 0, the rear end runs along ray 1 towards O, at distance p - t from
// O; t >= 0, the front end runs out along ray 2, at q + t. Each phase is the tractrix of a line
// (A–M (6.1)-(6.2), geom::tractrix_steer with kappa = 0) of the unit "steered end -> A": phase 2
// pulled by E_b (wheelbase `front`), phase 1 traced in reverse time as pulled by E_a outwards
// (wheelbase `rear`). Exact to rounding. The heading is continuous, from pi (t -> -inf) to gamma.
//
// Narrowest equal lanes: w* = max over t of min(d1, d2) of the envelope point; for equal lanes
// that is the smallest w with the envelope inside the lanes. The maximum is bracketed on 4000
// samples per phase over |t| <= 40 (steered unit's wheelbase) + D (the tractrix has then decayed
// by e^-40) and refined by golden section to |dt| < 1e-12 D: w* to ~1e-12 D, provided the
// maximum is not narrower than one sample spacing (a cusp of the envelope: see below).
// `min_exit_width(w1)` is the general feasibility curve (for gamma = pi/2 and rear = 0 it is
// (6.12) inverted): the smallest w2 with the envelope inside lanes w1, w2, i.e. the sup of d2
// over the envelope where d1 > w1, with the crossings located by bisection.
//
// Degenerate cases and limits (what this does not do):
//  - rear = 0 (axle at the rear end) or front = 0 with gamma >= pi/2: the phase on that side is a
//    straight run along the ray (the body lies on it); with gamma < pi/2 the distinguished
//    position would need a pivot about the axle (A–M's envelope with corners): rejected.
//  - gamma < pi/2 with width: A–M: "the prescription given above may fail due to an interior
//    corner of the vehicle touching the exterior boundary ... We do not pursue the required
//    modifications here." The trajectory is computed and checked (for every gamma): if a corner
//    of the body leaves the wedge by more than 1e-9 D anywhere on the samples, the result says so
//    (supported = false) and no lane width is given. When it passes, the width is that of the
//    prescription, which A–M do not prove optimal for gamma < pi/2 with width. For gamma >=
//    pi/2 no tested body has left the wedge, as A–M assert.
//  - With width the inner wheel's path has a cusp when the instant centre comes within B of the
//    axle (|r_0| < B); the envelope is then still traced by that wheel (A–M), and the swept
//    region's inner boundary is checked in the tests against all points of the body.
//  - Steering lock, articulated vehicles and the front steered axle's own geometry are outside
//    A–M §7: the body is steered by its ends, as the paper does.
#pragma once

#include <array>
#include <string>

#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {

// §6 -------------------------------------------------------------------------------------------

/// A–M (6.8)-(6.9): the inner rear wheel (semi-width W >= 0, metres) of a unit of wheelbase L
/// (> 0, metres) after its steering point has gone s (metres, >= 0) up the y axis. W = 0:
/// (6.5)-(6.6).
Vec2 simple_turn_point(double L, double W, double s);

/// A–M (6.7): y of the rear axle's path (W = 0) at x, 0 < x <= L (metres); NaN outside.
double simple_turn_y(double L, double x);

/// A–M (6.11): the two arc lengths s (metres, the - root first) at which the inner rear wheel is
/// at abscissa x; for W < x < sqrt(L^2 + W^2). NaN for a root that does not exist (the - root
/// for x < L is negative, before the turn, and is returned as such).
std::array<double, 2> simple_turn_s_at_x(double L, double W, double x);

/// The narrowest road turned from (Y, metres) for a road turned to of width X (metres) on the
/// simple turn, A–M (6.12) for W = 0 and its extension by (6.9), (6.11) for W > 0; +infinity when
/// X <= W. Throws std::invalid_argument unless L > 0, W >= 0 (finite).
double simple_turn_min_from_width(double L, double W, double X);

/// A–M (6.12): whether the simple turn stays within roads of widths X (turned to) and Y (from).
bool simple_turn_feasible(double L, double W, double X, double Y);

// §7 -------------------------------------------------------------------------------------------

/// A rectangle with one fixed axle (A–M §7), metres.
struct CornerBody {
  double rear = 0.0;   ///< rear end to the fixed axle, >= 0
  double front = 0.0;  ///< fixed axle to the front end, >= 0; rear + front > 0
  double width = 0.0;  ///< full width B, >= 0 (0: A–M's segment)
  double length() const { return rear + front; }
};

/// The body at one instant of a corner maneuver (frame in the header), metres / radians.
struct CornerPose {
  double t = 0.0;        ///< trajectory parameter, metres
  double heading = 0.0;  ///< direction rear end -> front end, radians (pi on ray 1, gamma on ray 2)
  Vec2 rear_end, axle, front_end;  ///< along the outer side (the zero-width segment)
  Vec2 inner_wheel;                ///< axle + width * right normal: the envelope point
  /// Body corners counter-clockwise: outer rear, inner rear, inner front, outer front.
  std::array<Vec2, 4> corners;
};

/// The position with both ends on the outer rays and the three normals concurrent.
struct DistinguishedPosition {
  double p = 0.0;           ///< |O E_a|, metres (rear end on ray 1)
  double q = 0.0;           ///< |O E_b|, metres (front end on ray 2)
  double beta_rear = 0.0;   ///< angle of the triangle O E_a E_b at E_a, radians
  double beta_front = 0.0;  ///< ... at E_b, radians
  Vec2 centre;              ///< the common point of the three normals (instant centre), metres
  CornerPose pose;          ///< the pose (t = 0)
};

/// A–M §7's distinguished trajectory for one body and corner; cheap to evaluate anywhere.
class DistinguishedTrajectory {
 public:
  /// gamma: interior angle, radians in (0, pi). Throws std::invalid_argument on a non-finite or
  /// out-of-range gamma or body dimension, and for an axle at an end of the body (rear or front
  /// = 0) with gamma < pi/2 (see the header).
  DistinguishedTrajectory(double gamma, const CornerBody& body);

  double gamma() const { return gamma_; }
  const CornerBody& body() const { return body_; }
  const DistinguishedPosition& distinguished() const { return position_; }
  /// The pose at t (metres, any real; see the header).
  CornerPose at(double t) const;
  /// Distances from the lines of ray 1 and ray 2, metres, positive inside the wedge.
  double d1(const Vec2& P) const { return P.y(); }
  double d2(const Vec2& P) const { return P.x() * std::sin(gamma_) - P.y() * std::cos(gamma_); }
  /// The parameter range that holds the whole turn to 1e-17 of its asymptotes: [-T1, T2].
  double t_min() const;
  double t_max() const;

 private:
  double gamma_;
  CornerBody body_;
  DistinguishedPosition position_;
};

/// The narrowest equal lanes for one direction of travel.
struct CornerLanes {
  bool supported = true;  ///< false: gamma < pi/2 and an inner corner leaves the wedge
  std::string reason;     ///< why not supported ("" when supported)
  double width = 0.0;     ///< w*, metres (NaN when not supported)
  CornerPose limiting;    ///< the pose where the envelope reaches w* from both rays
  DistinguishedPosition distinguished;
};

/// A–M §7: the narrowest equal lane widths the body can turn between, driving forwards from ray 1
/// to ray 2. Backing round the corner is the forward turn of the reversed body (swap body.rear
/// and body.front); for equal lanes it needs the same width (time reversal and reflection in the
/// bisector map one onto the other); the asymmetry A–M describe is in unequal lanes, see
/// min_exit_width. Throws as DistinguishedTrajectory.
CornerLanes narrowest_equal_lanes(double gamma, const CornerBody& body);

/// The smallest exit lane width (metres) for an entry lane of width w1 (metres) on the
/// distinguished trajectory; +infinity when w1 < body width; equal to w1's partner on the
/// feasibility curve. Accuracy ~1e-12 D.
double min_exit_width(const DistinguishedTrajectory& trajectory, double w1);

/// Largest distance (metres) by which a body corner leaves the wedge over the samples used by
/// narrowest_equal_lanes (0 when it stays inside).
double wedge_violation(const DistinguishedTrajectory& trajectory);

}  // namespace offtrack::geom

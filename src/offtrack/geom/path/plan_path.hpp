// A lead-point path from a drawn polyline of lines and bulge arcs (a centreline from a plan).
//
// Pieces. A piece runs from `from` to `to` with DXF bulge b = tan(sweep / 4) (0: a straight;
// > 0: an arc turning left/counter-clockwise, < 0 right): sweep = 4 atan b, radius
// r = chord / (2 |sin(sweep / 2)|), start tangent = chord direction - sweep / 2. chain() orders
// pieces given end to end in any order and direction (an end matches another within
// `gap_tolerance`, default 1 mm); follow() turns the chain into a geom::Path that reproduces every
// line and arc exactly (the Path's own evaluation error, < 1e-14 (1 + s) m, plus the propagation
// of the drawing's own tangent mismatches below kTangentTolerance: < 1e-9 rad times the length).
//
// Corners. Where the tangent jumps by more than kink_tolerance (0.5 degrees) at a vertex, or an
// arc is tighter than min_radius (the lead point's smallest radius at full lock, L / sin(lock)),
// `corners = error` throws CornerError naming the vertex; `corners = fillet` replaces the corner
// by the arc of radius min_radius tangent to both legs (a line or a circle each: the centre is the
// intersection of the two legs' offset curves at distance min_radius on the inside, the tangent
// points are its feet), and a too-tight arc by such a fillet between its neighbours. A smaller
// tangent jump (1e-9 rad .. 0.5 deg) is always filleted, with a note. Every change is a note.
//
// Steering transitions (off unless `transition` is set): a driver turns the wheel at a finite
// rate, so each curvature step kappa_a -> kappa_b becomes a clothoid of length
// v * |delta(kappa_b) - delta(kappa_a)| / steer_rate centred on the step (half on each side; a
// neighbour shorter than its share limits it, noted), with delta(kappa) = asin(L kappa) for the
// front-axle lead point (atan(L kappa) for a rear-axle guide). The clothoid has the same mean
// curvature as the step it replaces, so headings after it are unchanged; the path beyond is
// shifted sideways by |kappa_b - kappa_a| * length^2 / 24 (to second order), reported in the note.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/geom/path/path.hpp"

namespace offtrack::geom {

/// Tangent jumps below this are rounding in the drawing (radians).
inline constexpr double kTangentTolerance = 1e-9;

struct PolylinePiece {
  Vec2 from, to;                     ///< metres
  double bulge = 0.0;                ///< tan(sweep / 4), + counter-clockwise
  std::size_t part = 0, vertex = 0;  ///< where `from` came from: input part and vertex index
  bool reversed = false;             ///< the part was walked backwards
};

/// One input polyline: vertices, one bulge per vertex (the piece leaving it), closed or not.
struct PolylinePart {
  std::vector<Vec2> points;
  std::vector<double> bulges;
  bool closed = false;
};

/// A gap in a chain larger than the tolerance, between vertex `a_vertex` of part `a_part` and
/// vertex `b_vertex` of part `b_part` (the nearest pair of loose ends).
struct ChainError : std::runtime_error {
  ChainError(std::string what, std::size_t ap, std::size_t av, std::size_t bp, std::size_t bv,
             double g)
      : std::runtime_error(std::move(what)),
        a_part(ap),
        a_vertex(av),
        b_part(bp),
        b_vertex(bv),
        gap(g) {}
  std::size_t a_part, a_vertex, b_part, b_vertex;
  double gap;  ///< metres
};

/// Chains parts end to end, starting from part 0 walked forwards (the drawing's first part gives
/// the direction of travel). Throws ChainError.
std::vector<PolylinePiece> chain(const std::vector<PolylinePart>& parts,
                                 double gap_tolerance = 1e-3);

enum class CornerPolicy { error, fillet };

/// A corner `corners = error` refuses: vertex `vertex` (index into the chain's pieces: the start
/// of piece `vertex`) at `where`.
struct CornerError : std::runtime_error {
  CornerError(std::string what, std::size_t piece_index, Vec2 at)
      : std::runtime_error(std::move(what)), piece(piece_index), where(at) {}
  std::size_t piece;
  Vec2 where;
};

struct Transition {
  double speed = 0.0;       ///< m/s, > 0
  double steer_rate = 0.0;  ///< rad/s, > 0
  double wheelbase = 0.0;   ///< lead unit L, metres
  bool rear_axle = false;   ///< the guided point is a rear axle: delta = atan(L kappa)
};

struct FollowOptions {
  std::optional<Pose> start;  ///< default: the first vertex, along the first tangent
  bool reverse = false;       ///< driven backwards: the vehicle faces against the travel
  CornerPolicy corners = CornerPolicy::error;
  double min_radius = 0.0;  ///< metres; 0: no limit known (fillets then impossible)
  double kink_tolerance = rad(0.5);
  std::optional<Transition> transition;
};

struct FollowResult {
  Path path;
  std::vector<std::string> notes;  ///< every change to the drawn geometry, in metres
};

/// Throws CornerError (corners = error, or a fillet that does not fit its legs) and
/// std::invalid_argument (empty chain).
FollowResult follow(const std::vector<PolylinePiece>& pieces, const FollowOptions& options);

/// Builds the segment list of a path with steering transitions (see the header comment); notes
/// appended to `notes`.
std::vector<Segment> with_transitions(const std::vector<Segment>& segments, const Transition& t,
                                      std::vector<std::string>& notes);

}  // namespace offtrack::geom

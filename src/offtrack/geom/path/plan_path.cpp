// Paths from drawn polylines. See plan_path.hpp.
#include "offtrack/geom/path/plan_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

#include "offtrack/geom/solve/events.hpp"

namespace offtrack::geom {

namespace {

std::vector<PolylinePiece> pieces_of(const PolylinePart& part, std::size_t index, bool reversed) {
  std::vector<PolylinePiece> out;
  const std::size_t n = part.points.size();
  const std::size_t count = part.closed ? n : n - 1;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back({part.points[i], part.points[(i + 1) % n], part.bulges[i], index, i, false});
  if (reversed) {
    std::reverse(out.begin(), out.end());
    for (PolylinePiece& p : out) {
      std::swap(p.from, p.to);
      p.bulge = -p.bulge;
      p.vertex = (p.vertex + 1) % n;
      p.reversed = true;
    }
  }
  return out;
}

}  // namespace

std::vector<PolylinePiece> chain(const std::vector<PolylinePart>& parts, double gap_tolerance) {
  if (parts.empty()) throw std::invalid_argument("a path needs at least one polyline");
  std::deque<PolylinePiece> out;
  for (const PolylinePiece& p : pieces_of(parts[0], 0, false)) out.push_back(p);
  std::vector<bool> used(parts.size(), false);
  used[0] = true;
  std::size_t left = parts.size() - 1;
  auto end_vertex = [&](std::size_t i, bool at_end) {
    return at_end ? parts[i].points.size() - 1 : std::size_t{0};
  };
  while (left > 0) {
    bool attached = false;
    for (std::size_t i = 0; i < parts.size() && !attached; ++i) {
      if (used[i] || parts[i].closed) continue;
      const Vec2 a = parts[i].points.front(), b = parts[i].points.back();
      const Vec2 tail = out.back().to, head = out.front().from;
      std::vector<PolylinePiece> add;
      if ((a - tail).norm() <= gap_tolerance) {
        add = pieces_of(parts[i], i, false);
        out.insert(out.end(), add.begin(), add.end());
      } else if ((b - tail).norm() <= gap_tolerance) {
        add = pieces_of(parts[i], i, true);
        out.insert(out.end(), add.begin(), add.end());
      } else if ((b - head).norm() <= gap_tolerance) {
        add = pieces_of(parts[i], i, false);
        out.insert(out.begin(), add.begin(), add.end());
      } else if ((a - head).norm() <= gap_tolerance) {
        add = pieces_of(parts[i], i, true);
        out.insert(out.begin(), add.begin(), add.end());
      } else {
        continue;
      }
      used[i] = true;
      --left;
      attached = true;
    }
    if (attached) continue;
    // The nearest pair of loose ends names the gap.
    double best = std::numeric_limits<double>::infinity();
    std::array<std::size_t, 4> at{};
    const PolylinePiece& last = out.back();
    const std::size_t n_last = parts[last.part].points.size();
    const std::size_t tail_vertex =
        last.reversed ? (last.vertex + n_last - 1) % n_last : (last.vertex + 1) % n_last;
    const std::array<std::pair<Vec2, std::pair<std::size_t, std::size_t>>, 2> ends = {
        {{last.to, {last.part, tail_vertex}},
         {out.front().from, {out.front().part, out.front().vertex}}}};
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (used[i]) continue;
      for (bool e : {false, true}) {
        const Vec2 q = e ? parts[i].points.back() : parts[i].points.front();
        for (const auto& [p, pv] : ends) {
          const double d = (q - p).norm();
          if (d < best) {
            best = d;
            at = {pv.first, pv.second, i, end_vertex(i, e)};
          }
        }
      }
    }
    throw ChainError(fmt::format("gap of {:.4f} m between the chain and the next polyline", best),
                     at[0], at[1], at[2], at[3], best);
  }
  return {out.begin(), out.end()};
}

namespace {

/// A line (k = 0) or circular arc (k != 0) of the travelled curve: start point p, travel
/// direction h (radians), length, signed curvature k (+ left).
struct Element {
  Vec2 p;
  double h = 0, length = 0, k = 0;
  std::size_t piece = 0;  ///< the drawn piece it comes from

  Vec2 point(double s) const {
    const double a = k * s;
    return p + s * (sinc(a) * unit(h) + versinc(a) * left_normal(h));
  }
  double heading(double s) const { return h + k * s; }
  Vec2 end() const { return point(length); }
  double end_heading() const { return heading(length); }
  Vec2 centre() const { return p + left_normal(h) / k; }
  /// Arc length of the point of the element's circle or line nearest to q.
  double locate(const Vec2& q) const {
    if (k == 0) return (q - p).dot(unit(h));
    const Vec2 c = centre();
    const Vec2 a = p - c, b = q - c;
    double s = std::atan2(cross(a, b), a.dot(b)) / k;
    if (s < -1e-9) s += 2 * pi / std::abs(k);
    return s;
  }
};

Element element_of(const PolylinePiece& pc, std::size_t index) {
  const Vec2 chord = pc.to - pc.from;
  const double c = chord.norm();
  const double sweep = 4 * std::atan(pc.bulge);
  Element e;
  e.p = pc.from;
  e.piece = index;
  e.h = std::atan2(chord.y(), chord.x()) - sweep / 2;
  if (pc.bulge == 0 || std::abs(sweep) < 1e-12) {
    e.length = c;
    return e;
  }
  const double r = c / (2 * std::abs(std::sin(sweep / 2)));
  e.length = r * std::abs(sweep);
  e.k = (sweep > 0 ? 1.0 : -1.0) / r;
  return e;
}

/// Signed distance d (+ left) offset of an element: a line (point, direction) or a circle
/// (centre, radius).
struct Offset {
  bool line = true;
  Vec2 a;          ///< line: a point; circle: the centre
  Vec2 u;          ///< line: unit direction
  double r = 0.0;  ///< circle radius
};

Offset offset_of(const Element& e, double d) {
  if (e.k == 0) return {true, e.p + d * left_normal(e.h), unit(e.h), 0.0};
  return {false, e.centre(), {}, std::abs(d - 1.0 / e.k)};
}

std::vector<Vec2> intersect(const Offset& a, const Offset& b) {
  std::vector<Vec2> out;
  if (a.line && b.line) {
    const double den = cross(a.u, b.u);
    if (std::abs(den) < 1e-14) return out;
    const double t = cross(b.a - a.a, b.u) / den;
    out.push_back(a.a + t * a.u);
  } else if (a.line != b.line) {
    const Offset& l = a.line ? a : b;
    const Offset& c = a.line ? b : a;
    const Vec2 f = l.a - c.a;
    const double bq = f.dot(l.u), cq = f.squaredNorm() - c.r * c.r;
    const double disc = bq * bq - cq;
    if (disc < 0) return out;
    const double sq = std::sqrt(disc);
    out.push_back(l.a + (-bq - sq) * l.u);
    out.push_back(l.a + (-bq + sq) * l.u);
  } else {
    const Vec2 dv = b.a - a.a;
    const double d = dv.norm();
    if (d < 1e-14 || d > a.r + b.r || d < std::abs(a.r - b.r)) return out;
    const double x = (d * d + a.r * a.r - b.r * b.r) / (2 * d);
    const double y = std::sqrt(std::max(0.0, a.r * a.r - x * x));
    const Vec2 ex = dv / d, ey(-ex.y(), ex.x());
    out.push_back(a.a + x * ex + y * ey);
    out.push_back(a.a + x * ex - y * ey);
  }
  return out;
}

/// Replaces the corner between elements a (before) and b (after) by a fillet of radius R turning
/// to `side` (+1 left): trims a's end and b's start, returns the fillet. `near` picks among the
/// offset intersections. Throws CornerError when the fillet does not fit.
Element fillet(Element& a, Element& b, double R, int side, const Vec2& near, std::size_t piece) {
  const double d = side * R;
  std::vector<Vec2> centres = intersect(offset_of(a, d), offset_of(b, d));
  if (centres.empty())
    throw CornerError(
        fmt::format("no arc of radius {:.3f} m is tangent to both legs at {}", R, format_xy(near)),
        piece, near);
  std::sort(centres.begin(), centres.end(), [&](const Vec2& x, const Vec2& y) {
    return (x - near).squaredNorm() < (y - near).squaredNorm();
  });
  const Vec2 o = centres.front();
  auto foot = [&](const Element& e) {
    if (e.k == 0) return Vec2(o - d * left_normal(e.h));
    const Vec2 c = e.centre();
    return Vec2(c + (o - c) / (1 - e.k * d));
  };
  const Vec2 qa = foot(a), qb = foot(b);
  const double sa = a.locate(qa), sb = b.locate(qb);
  if (!(sa > 0 && sa <= a.length * (1 + 1e-12)) || !(sb >= 0 && sb < b.length))
    throw CornerError(fmt::format("a fillet of radius {:.3f} m does not fit: its tangent "
                                  "points fall outside the legs",
                                  R),
                      piece, near);
  Element f;
  f.p = a.point(sa);
  f.h = a.heading(sa);
  f.k = side / R;
  f.piece = piece;
  const double sweep = wrap_pi(b.heading(sb) - f.h);
  f.length = std::abs(sweep) * R;
  a.length = sa;
  b.p = b.point(sb);
  b.h = b.heading(sb);
  b.length -= sb;
  return f;
}

}  // namespace

FollowResult follow(const std::vector<PolylinePiece>& pieces, const FollowOptions& o) {
  if (pieces.empty()) throw std::invalid_argument("a path needs at least one piece");
  FollowResult out;
  std::vector<Element> es;
  for (std::size_t i = 0; i < pieces.size(); ++i) es.push_back(element_of(pieces[i], i));
  const double kmax = o.min_radius > 0 ? 1.0 / o.min_radius : 0.0;
  const double tol_k = kmax * (1 + 1e-9);

  // Too-tight arcs: refuse, or collapse into a fillet between the neighbours.
  for (std::size_t i = 0; kmax > 0 && i < es.size(); ++i) {
    if (std::abs(es[i].k) <= tol_k) continue;
    const Element& e = es[i];
    const Vec2 mid = e.point(e.length / 2);
    const std::string what = fmt::format(
        "the arc from here has radius {:.3f} m, tighter than the vehicle's {:.3f} m at full lock",
        1.0 / std::abs(e.k), o.min_radius);
    if (o.corners == CornerPolicy::error || i == 0 || i + 1 == es.size())
      throw CornerError(what + (o.corners == CornerPolicy::error
                                    ? ""
                                    : " (at an end of the path: nothing to fillet against)"),
                        i, e.p);
    const int side = e.k > 0 ? 1 : -1;
    Element a = es[i - 1], b = es[i + 1];
    const Element f = fillet(a, b, o.min_radius, side, mid, i);
    out.notes.push_back(fmt::format("{}: replaced by a fillet of radius {:.3f} m from {} to {}",
                                    what, o.min_radius, format_xy(f.p), format_xy(b.p)));
    es[i - 1] = a;
    es[i] = f;
    es[i + 1] = b;
  }
  // Kinks: tangent jumps at vertices.
  std::vector<Element> done{es.front()};
  for (std::size_t i = 1; i < es.size(); ++i) {
    Element& a = done.back();
    Element b = es[i];
    const double jump = wrap_pi(b.h - a.end_heading());
    if (std::abs(jump) > kTangentTolerance) {
      const Vec2 v = b.p;
      const bool kink = std::abs(jump) > o.kink_tolerance;
      const std::string what = fmt::format("the tangent turns {:.3f} deg", deg(jump));
      if (kink && o.corners == CornerPolicy::error)
        throw CornerError(what + ", a corner no vehicle can follow", b.piece, v);
      if (o.min_radius <= 0)
        throw CornerError(what + ": a fillet needs the vehicle's steering lock (max_steer_deg)",
                          b.piece, v);
      const Element f = fillet(a, b, o.min_radius, jump > 0 ? 1 : -1, v, b.piece);
      out.notes.push_back(fmt::format("{}: filleted with radius {:.3f} m from {} to {}", what,
                                      o.min_radius, format_xy(f.p), format_xy(b.p)));
      if (a.length <= 0) done.pop_back();
      done.push_back(f);
    }
    if (b.length > 0) done.push_back(b);
  }
  // Segments in the vehicle's facing convention (path.hpp).
  const double sign = o.reverse ? -1.0 : 1.0;
  std::vector<Segment> segs;
  for (const Element& e : done) {
    if (!(e.length > 0)) continue;
    Segment s;
    s.kind = e.k == 0 ? SegmentKind::straight : SegmentKind::arc;
    s.length = e.length;
    s.kappa_from = s.kappa_to = sign * e.k;
    s.direction = o.reverse ? -1 : +1;
    segs.push_back(s);
  }
  if (o.transition) segs = with_transitions(segs, *o.transition, out.notes);
  Pose start{done.front().p, done.front().h + (o.reverse ? pi : 0.0)};
  if (o.start) start = *o.start;
  out.path = Path(start, std::move(segs));
  return out;
}

std::vector<Segment> with_transitions(const std::vector<Segment>& in, const Transition& t,
                                      std::vector<std::string>& notes) {
  auto steer = [&](double k) {
    const double x = t.wheelbase * k;
    return t.rear_axle ? std::atan(x) : std::asin(std::clamp(x, -1.0, 1.0));
  };
  std::vector<Segment> segs = in;
  // Shares of each boundary: half the transition on each side, at most half a neighbour.
  std::vector<double> before(segs.size(), 0.0), after(segs.size(), 0.0);  // trimmed lengths
  std::vector<double> half(segs.size(), 0.0);                             // at boundary i|i+1
  double s_at = 0;
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    s_at += segs[i].length;
    const double ka = segs[i].kappa_to, kb = segs[i + 1].kappa_from;
    if (ka == kb || segs[i].direction != segs[i + 1].direction) continue;
    const double dd = std::abs(steer(kb) - steer(ka));
    const double wanted = t.speed * dd / t.steer_rate;
    const double h = std::min({wanted / 2, segs[i].length / 2, segs[i + 1].length / 2});
    half[i] = h;
    if (h < wanted / 2)
      notes.push_back(
          fmt::format("steering transition at s = {:.3f} m shortened to {:.3f} m (a "
                      "neighbouring segment is too short for {:.3f} m): the steering "
                      "turns faster than the given rate there",
                      s_at, 2 * h, wanted));
    notes.push_back(fmt::format(
        "steering transition at s = {:.3f} m: clothoid of {:.3f} m "
        "(steer {:.2f} -> {:.2f} deg); the path beyond shifts sideways "
        "by {:.4f} m",
        s_at, 2 * h, deg(steer(ka)), deg(steer(kb)), std::abs(kb - ka) * 4 * h * h / 24));
  }
  std::vector<Segment> out;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    Segment s = segs[i];
    const double cut_front = i > 0 ? half[i - 1] : 0.0, cut_back = half[i];
    s.length -= cut_front + cut_back;
    if (s.length > 1e-12) out.push_back(s);
    if (cut_back > 0) {
      Segment sp;
      sp.kind = SegmentKind::spiral;
      sp.length = 2 * cut_back;
      sp.kappa_from = segs[i].kappa_to;
      sp.kappa_to = segs[i + 1].kappa_from;
      sp.direction = segs[i].direction;
      out.push_back(sp);
    }
  }
  return out;
}

}  // namespace offtrack::geom

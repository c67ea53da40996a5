// Lead-point paths: straights, arcs, clothoids, forward or reverse. See path.hpp.
#include "offtrack/geom/path/path.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "offtrack/geom/core/fresnel.hpp"

namespace offtrack::geom {
namespace {

double curvature_of(double radius, bool left) {
  // radius = +inf is a straight end (curvature 0).
  const double k = std::isinf(radius) ? 0.0 : 1.0 / radius;
  return left ? k : -k;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Segment make_straight(double length, bool reverse) {
  require(std::isfinite(length) && length > 0, "straight: length must be positive and finite");
  return {SegmentKind::straight, length, 0.0, 0.0, reverse ? -1 : +1};
}

Segment make_arc(double radius, double angle, bool left, bool reverse) {
  require(std::isfinite(radius) && radius > 0, "arc: radius must be positive and finite");
  require(std::isfinite(angle) && angle > 0, "arc: angle must be positive and finite");
  const double k = curvature_of(radius, left);
  return {SegmentKind::arc, radius * angle, k, k, reverse ? -1 : +1};
}

Segment make_spiral(double length, double radius_from, double radius_to, bool left, bool reverse) {
  require(std::isfinite(length) && length > 0, "spiral: length must be positive and finite");
  require(radius_from > 0 && radius_to > 0,
          "spiral: radii must be positive (inf for a straight end)");
  require(!(std::isinf(radius_from) && std::isinf(radius_to)),
          "spiral: at least one radius must be finite");
  return {SegmentKind::spiral, length, curvature_of(radius_from, left),
          curvature_of(radius_to, left), reverse ? -1 : +1};
}

Pose advance(const Pose& start, const Segment& seg, double u) {
  const double sigma = seg.direction;
  const double k0 = seg.kappa_from;
  const double c = (seg.kappa_to - seg.kappa_from) / seg.length;  // dkappa/ds (sharpness)
  Pose end;
  // dh/ds = sigma kappa(s) with kappa(s) = k0 + c s.
  end.heading = start.heading + sigma * (k0 * u + 0.5 * c * u * u);
  std::complex<double> d;  // integral_0^u exp(i (h(t) - h0)) dt
  if (c == 0.0) {
    // Sayers 1986 eqs. (7)-(8): u [sinc(phi) + i (1 - cos phi)/phi], phi = sigma k0 u.
    const double phi = sigma * k0 * u;
    d = {u * sinc(phi), u * versinc(phi)};
  } else {
    d = clothoid_integral(sigma * k0, sigma * c, u);
  }
  const std::complex<double> step = sigma * std::polar(1.0, start.heading) * d;
  end.position = start.position + Vec2(step.real(), step.imag());
  return end;
}

Path::Path(Pose start, std::vector<Segment> segments)
    : start_(start), segments_(std::move(segments)) {
  require(std::isfinite(start_.position.x()) && std::isfinite(start_.position.y()) &&
              std::isfinite(start_.heading),
          "path: start pose must be finite");
  require(!segments_.empty(), "path: a path needs at least one segment");
  poses_.assign(1, start_);
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& seg = segments_[i];
    require(std::isfinite(seg.length) && seg.length > 0,
            "path: segment " + std::to_string(i + 1) + " has a non-positive length");
    require(std::isfinite(seg.kappa_from) && std::isfinite(seg.kappa_to),
            "path: segment " + std::to_string(i + 1) + " has a non-finite curvature");
    require(seg.direction == 1 || seg.direction == -1, "path: direction must be +1 or -1");
    starts_.push_back(starts_.back() + seg.length);
    poses_.push_back(advance(poses_.back(), seg, seg.length));
  }
}

std::size_t Path::segment_index(double s) const {
  // starts_ = {0, s1, s2, ..., total}; the segment i with starts_[i] <= s < starts_[i+1].
  const auto it = std::upper_bound(starts_.begin() + 1, starts_.end() - 1, s);
  return static_cast<std::size_t>(it - (starts_.begin() + 1));
}

PathPoint Path::at(double s) const {
  s = std::clamp(s, 0.0, length());
  return at(s, segment_index(s));
}

PathPoint Path::at(double s, std::size_t i) const {
  const Segment& seg = segments_[i];
  const double u = s - starts_[i];  // may lie slightly outside [0, length]: analytic continuation
  const double c = (seg.kappa_to - seg.kappa_from) / seg.length;
  Pose p;
  if (u >= 0) {
    p = advance(poses_[i], seg, u);
  } else {
    // Evaluate backwards from the segment start by reflecting the parameter.
    Segment back = seg;
    back.direction = -seg.direction;
    back.kappa_from = seg.kappa_from;
    back.kappa_to = seg.kappa_from - c * seg.length;
    p = advance(poses_[i], back, -u);
  }
  return {s, p.position, p.heading, seg.kappa_from + c * u, seg.direction};
}

PathPoint Path::tangent_at(double s, std::size_t i) const {
  const Segment& seg = segments_[i];
  const double u = s - starts_[i];
  const double c = (seg.kappa_to - seg.kappa_from) / seg.length;
  const double heading = poses_[i].heading + seg.direction * (seg.kappa_from * u + 0.5 * c * u * u);
  return {s, poses_[i].position, heading, seg.kappa_from + c * u, seg.direction};
}

}  // namespace offtrack::geom

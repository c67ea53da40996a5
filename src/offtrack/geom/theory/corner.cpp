// Turning a corner: Alexander–Maddocks 1988 §6-§7. See corner.hpp.
//
// Glossary: L wheelbase (§6), W semi-width (§6), s distance of the steering point up the y axis
// (§6), X, Y widths of the roads turned to and from (§6; A–M's x_0, y_0 in (6.12)); gamma interior
// angle of the corner (§7); O vertex; ray 1 / ray 2 entry / exit outer rays; E_a, E_b rear and
// front ends of the outer side; A the fixed axle; `rear` = |E_a A|, `front` = |A E_b|, D their
// sum; B the full width; beta_a, beta_b the angles of triangle O E_a E_b at E_a, E_b; p = |O E_a|,
// q = |O E_b| in the distinguished position; C the instant centre there; theta the heading
// (E_a -> E_b); u the steer angle of the unit being pulled along a ray (A–M §5's theta);
// d1, d2 distances from the lines of the rays; w*, w1, w2 lane widths.
#include "offtrack/geom/theory/corner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "offtrack/geom/core/roots.hpp"
#include "offtrack/geom/solve/exact_tractrix.hpp"

namespace offtrack::geom {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int kSamplesPerPhase = 4000;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

/// Steer angle of a unit pulled tau along a straight line from u0; a zero wheelbase is allowed
/// only with u0 = 0 (the body lies on the line and slides along it).
double line_steer(double u0, double L, double tau) {
  return L > 0 ? tractrix_steer(u0, 0.0, L, tau) : u0;
}

/// Golden-section search for the maximum of f on [a, b] (f unimodal there; kinks allowed).
template <class F>
double golden_max(F&& f, double a, double b, double tol) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

std::vector<double> samples(const DistinguishedTrajectory& tr) {
  std::vector<double> t;
  t.reserve(2 * kSamplesPerPhase + 1);
  for (int k = kSamplesPerPhase; k > 0; --k) t.push_back(tr.t_min() * k / kSamplesPerPhase);
  for (int k = 0; k <= kSamplesPerPhase; ++k) t.push_back(tr.t_max() * k / kSamplesPerPhase);
  return t;
}

}  // namespace

// §6 -------------------------------------------------------------------------------------------

Vec2 simple_turn_point(double L, double W, double s) {
  const double c = std::cosh(s / L), th = std::tanh(s / L);
  return {L / c + W * th, s - L * th + W / c};  // (6.8), (6.9)
}

double simple_turn_y(double L, double x) {
  if (!(x > 0 && x <= L)) return undefined;
  const double r = x / L;
  return L * (std::acosh(1.0 / r) - std::sqrt(1.0 - r * r));  // (6.7)
}

std::array<double, 2> simple_turn_s_at_x(double L, double W, double x) {
  const double den = x * x - W * W, rad = L * L + W * W - x * x;
  if (!(den > 0 && rad >= 0)) return {undefined, undefined};
  const double root = x * std::sqrt(rad);
  return {L * std::asinh((L * W - root) / den), L * std::asinh((L * W + root) / den)};  // (6.11)
}

double simple_turn_min_from_width(double L, double W, double X) {
  require(std::isfinite(L) && L > 0, "simple turn: wheelbase L must be positive and finite");
  require(std::isfinite(W) && W >= 0, "simple turn: semi-width W must be >= 0 and finite");
  require(!std::isnan(X), "simple turn: lane width X is NaN");
  if (X <= W) return inf;
  if (X >= std::hypot(L, W)) return W;
  if (W == 0) return simple_turn_y(L, X);  // (6.12)
  // The larger root of x(s) = X lies past the cusp; y increases from there on.
  const double sb = simple_turn_s_at_x(L, W, X)[1];
  return std::max(W, simple_turn_point(L, W, sb).y());
}

bool simple_turn_feasible(double L, double W, double X, double Y) {
  return Y >= simple_turn_min_from_width(L, W, X);
}

// §7 -------------------------------------------------------------------------------------------

DistinguishedTrajectory::DistinguishedTrajectory(double gamma, const CornerBody& body)
    : gamma_(gamma), body_(body) {
  require(std::isfinite(gamma) && gamma > 0 && gamma < pi,
          "corner: interior angle must lie strictly between 0 and 180 degrees");
  require(std::isfinite(body.rear) && body.rear >= 0 && std::isfinite(body.front) &&
              body.front >= 0 && body.length() > 0,
          "corner: the fixed axle must lie on the body (rear, front >= 0, length > 0)");
  require(std::isfinite(body.width) && body.width >= 0, "corner: width must be >= 0 and finite");
  require(!((body.rear == 0 || body.front == 0) && gamma < pi / 2),
          "corner: with the fixed axle at an end of the body and an interior angle below 90 "
          "degrees the distinguished position needs a pivot (Alexander-Maddocks 1988 section 7 "
          "does not treat it)");
  const double D = body.length(), sg = std::sin(gamma);
  DistinguishedPosition& P = position_;
  if (body.rear == 0) {
    P.beta_rear = 0;
    P.beta_front = pi - gamma;
  } else if (body.front == 0) {
    P.beta_front = 0;
    P.beta_rear = pi - gamma;
  } else {
    const double x = std::clamp((body.rear - body.front) * sg / D, -1.0, 1.0);
    const double delta = std::asin(x);  // beta_a - beta_b
    P.beta_rear = 0.5 * (pi - gamma + delta);
    P.beta_front = 0.5 * (pi - gamma - delta);
  }
  P.p = D * std::sin(P.beta_front) / sg;  // law of sines in O E_a E_b
  P.q = D * std::sin(P.beta_rear) / sg;
  P.centre = Vec2(P.p, D * std::cos(P.beta_front) / sg);  // on the normal to ray 1 at E_a
  P.pose = at(0.0);
}

double DistinguishedTrajectory::t_min() const {
  return -(40 * body_.rear + body_.length());
}
double DistinguishedTrajectory::t_max() const {
  return 40 * body_.front + body_.length();
}

CornerPose DistinguishedTrajectory::at(double t) const {
  const DistinguishedPosition& P = position_;
  CornerPose c;
  c.t = t;
  Vec2 Ea;
  if (t <= 0) {
    // Phase 1 in reverse time tau = -t: E_a pulled out along +x; the unit E_a <- A has axis
    // direction theta + pi and steer u = 0 - (theta + pi), starting at beta_a.
    const double u = line_steer(P.beta_rear, body_.rear, -t);
    c.heading = pi - u;
    Ea = Vec2(P.p - t, 0.0);
  } else {
    // Phase 2: E_b pulled out along u2; steer u = gamma - theta, starting at -beta_b.
    const double u = line_steer(-P.beta_front, body_.front, t);
    c.heading = gamma_ - u;
    const Vec2 Eb = (P.q + t) * unit(gamma_);
    Ea = Eb - body_.length() * unit(c.heading);
  }
  const Vec2 e = unit(c.heading);
  const Vec2 n_in(e.y(), -e.x());  // right normal: towards the inside of the turn
  c.rear_end = Ea;
  c.axle = Ea + body_.rear * e;
  c.front_end = c.axle + body_.front * e;
  c.inner_wheel = c.axle + body_.width * n_in;
  c.corners = {c.rear_end, c.rear_end + body_.width * n_in, c.front_end + body_.width * n_in,
               c.front_end};
  return c;
}

double wedge_violation(const DistinguishedTrajectory& tr) {
  double worst = 0;
  for (double t : samples(tr)) {
    const CornerPose c = tr.at(t);
    for (const Vec2& v : c.corners) worst = std::max({worst, -tr.d1(v), -tr.d2(v)});
  }
  return worst;
}

CornerLanes narrowest_equal_lanes(double gamma, const CornerBody& body) {
  const DistinguishedTrajectory tr(gamma, body);
  CornerLanes out;
  out.distinguished = tr.distinguished();
  const double D = body.length();
  const double violation = wedge_violation(tr);
  if (violation > 1e-9 * D) {
    out.supported = false;
    out.reason = gamma < pi / 2
                     ? "an inner corner of the body crosses the outer boundary on the "
                       "distinguished trajectory (interior angle below 90 degrees with width: "
                       "Alexander-Maddocks 1988 section 7 do not give the optimal strategy)"
                     : "a corner of the body crosses the outer boundary on the distinguished "
                       "trajectory";
    out.width = undefined;
    out.limiting = tr.distinguished().pose;
    return out;
  }
  auto m = [&](double t) {
    const Vec2 P = tr.at(t).inner_wheel;
    return std::min(tr.d1(P), tr.d2(P));
  };
  const std::vector<double> ts = samples(tr);
  std::size_t k = 0;
  double best = -inf;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double v = m(ts[i]);
    if (v > best) best = v, k = i;
  }
  const double a = ts[k == 0 ? 0 : k - 1], b = ts[std::min(k + 1, ts.size() - 1)];
  const double t_star = golden_max(m, a, b, 1e-12 * D);
  out.limiting = tr.at(t_star);
  out.width = std::max(best, m(t_star));
  return out;
}

double min_exit_width(const DistinguishedTrajectory& tr, double w1) {
  require(!std::isnan(w1), "corner: entry lane width is NaN");
  const double B = tr.body().width, D = tr.body().length();
  if (w1 <= B) return inf;
  auto g = [&](double t) { return tr.d1(tr.at(t).inner_wheel) - w1; };
  auto f = [&](double t) { return tr.d2(tr.at(t).inner_wheel); };
  const std::vector<double> ts = samples(tr);
  std::vector<double> gv(ts.size()), fv(ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) gv[i] = g(ts[i]), fv[i] = f(ts[i]);
  if (gv.front() > 0) return inf;  // still wider than w1 far out on ray 1
  double sup = 0.0;                // the envelope is inside any lane where d1 <= w1
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (gv[i] > 0) {
      sup = std::max(sup, fv[i]);
      // An interior local maximum of d2 within the set: refine.
      if (i > 0 && i + 1 < ts.size() && gv[i - 1] > 0 && gv[i + 1] > 0 && fv[i] >= fv[i - 1] &&
          fv[i] >= fv[i + 1])
        sup = std::max(sup, f(golden_max(f, ts[i - 1], ts[i + 1], 1e-12 * D)));
    }
    if (i + 1 < ts.size() && (gv[i] > 0) != (gv[i + 1] > 0))
      sup = std::max(sup, f(bracketed_root(g, ts[i], ts[i + 1], 1e-13 * D)));
  }
  return sup;
}

}  // namespace offtrack::geom

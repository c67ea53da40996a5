// Differential geometry of a plane curve given as a generic callable, by automatic differentiation.
//
// A curve is any callable `c` with a templated call operator: for a scalar S (double, long double
// or Jet<T, N> over one of those) `c(t)` returns Point2<S>. Write it once with `using std::sin;`
// etc. so the elementary functions are found for plain numbers and, by ADL, for jets:
//
//   auto circle = [](auto t) { using std::cos; using std::sin;
//                              return Point2<decltype(t)>{cos(t), sin(t)}; };
//
// From it, at a parameter t (any unit; the results are geometric and do not depend on the
// parametrisation except for orientation):
//   tangent T = c'/|c'|,  normal N = J T (T turned +90 deg, to the left of the direction of
//   increasing t), signed curvature kappa = (x'y'' - y'x'') / (x'^2 + y'^2)^(3/2) (1/length;
//   > 0 when the curve turns left), radius of curvature rho = 1/kappa (Figliolini 2023, eq. 14,
//   signed the same way), centre of curvature c + rho N, and the evolute, itself a curve of the
//   same kind, so evolute(evolute(c)) is the second evolute (Figliolini 2023, eqs. 21-24) and so
//   on to any order: each level evaluates the one below on a jet two orders higher and composes
//   the result with the caller's jet (exact series composition), never a finite difference.
//
// Accuracy: the derivatives are exact to rounding (see jet.hpp); kappa, rho and the evolute
// inherit a relative error of a few ulps times the conditioning of the formula, which grows like
// 1/|x'y'' - y'x''| near an inflection and like 1/|c'| near a cusp.
//
// Degenerate cases (nothing throws; IEEE values come out):
//  - Inflection (x'y'' - y'x'' = 0, kappa = 0): rho = +-inf; the centre of curvature and the
//    evolute point are at infinity (components +-inf, or NaN where inf * 0 arises). Near an
//    inflection the evolute runs off along the normal (the inflection normal is its asymptote).
//  - Cusp of the curve or a stationary point (c' = 0, e.g. the tractrix at its cusp): the tangent
//    and normal are NaN (0/0) and so are kappa, rho and the evolute there, although the geometric
//    limit may exist (the tractrix's rho -> 0 at its cusp, Figliolini eq. 2 at x = a). Callers
//    that meet a cusp must take the limit themselves (bresse.hpp does).
//  - Vertex (kappa' = 0): the evolute has a cusp there; its own tangent is then NaN.
#pragma once

#include <cmath>
#include <utility>

#include "offtrack/geom/core/jet.hpp"
#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom {

/// A point (or vector) of the plane with coordinates of scalar type S.
template <class S>
struct Point2 {
  S x, y;
};

/// Plain double coordinates of a Point2 of any floating type (the value, for jets).
template <class S>
Vec2 to_vec(const Point2<S>& p) {
  return {static_cast<double>(value_of(p.x)), static_cast<double>(value_of(p.y))};
}

/// The Taylor jet of order K of curve `c` about the number t: coefficients of the point.
template <int K, class C, class T>
Point2<Jet<T, K>> taylor(const C& c, T t) {
  return c(Jet<T, K>::variable(t));
}

/// Evaluates, at a scalar or jet t, a construction `f` that needs E derivatives more than its
/// result has: `f(tau)` receives tau = Jet<T, N+E>::variable(t_0) and must return Point2 of
/// Jet<T, N> (the Taylor series of the construction about t_0); the series is then composed with
/// t - t_0. For a plain number t (N = 0) the value is returned.
template <int E, class S, class F>
Point2<S> lift_point(const F& f, const S& t) {
  using T = typename ScalarTraits<S>::base;
  constexpr int N = ScalarTraits<S>::order;
  const T t0 = value_of(t);
  const Point2<Jet<T, N>> r = f(Jet<T, N + E>::variable(t0));
  if constexpr (std::is_floating_point_v<S>)
    return {r.x[0], r.y[0]};
  else
    return {compose(r.x, t), compose(r.y, t)};
}

/// As lift_point, for a scalar construction (f returns Jet<T, N>).
template <int E, class S, class F>
S lift_scalar(const F& f, const S& t) {
  using T = typename ScalarTraits<S>::base;
  constexpr int N = ScalarTraits<S>::order;
  const T t0 = value_of(t);
  const Jet<T, N> r = f(Jet<T, N + E>::variable(t0));
  if constexpr (std::is_floating_point_v<S>)
    return r[0];
  else
    return compose(r, t);
}

namespace detail {

/// Centre of curvature from a jet of the point two orders above the result: x - y'H, y + x'H with
/// H = (x'^2 + y'^2) / (x'y'' - y'x'') (Figliolini eqs. 21-22 for any curve).
template <class T, int M>
Point2<Jet<T, M - 2>> evolute_series(const Point2<Jet<T, M>>& p) {
  const auto x1 = derivative(p.x), y1 = derivative(p.y);
  const auto x2 = truncate<M - 2>(derivative(x1)), y2 = truncate<M - 2>(derivative(y1));
  const auto xd = truncate<M - 2>(x1), yd = truncate<M - 2>(y1);
  const auto H = (xd * xd + yd * yd) / (xd * y2 - yd * x2);
  return {truncate<M - 2>(p.x) - yd * H, truncate<M - 2>(p.y) + xd * H};
}

/// Signed curvature from a jet two orders above the result.
template <class T, int M>
Jet<T, M - 2> curvature_series(const Point2<Jet<T, M>>& p) {
  const auto x1 = derivative(p.x), y1 = derivative(p.y);
  const auto x2 = truncate<M - 2>(derivative(x1)), y2 = truncate<M - 2>(derivative(y1));
  const auto xd = truncate<M - 2>(x1), yd = truncate<M - 2>(y1);
  const auto v2 = xd * xd + yd * yd;
  using std::sqrt;
  return (xd * y2 - yd * x2) / (v2 * sqrt(v2));
}

}  // namespace detail

/// The evolute of a curve: the locus of its centres of curvature, itself a curve (callable on any
/// scalar). Degenerate at inflections (point at infinity) and cusps (NaN), see the file comment.
template <class C>
class Evolute {
 public:
  explicit Evolute(C curve) : curve_(std::move(curve)) {}
  template <class S>
  Point2<S> operator()(const S& t) const {
    return lift_point<2>([this](const auto& tau) { return detail::evolute_series(curve_(tau)); },
                         t);
  }
  const C& curve() const { return curve_; }

 private:
  C curve_;
};

template <class C>
Evolute<C> evolute(C curve) {
  return Evolute<C>(std::move(curve));
}

/// The signed curvature as a function (callable on any scalar, so its derivatives are available:
/// kappa' = 0 marks a vertex, where the evolute has a cusp).
template <class C>
class CurvatureOf {
 public:
  explicit CurvatureOf(C curve) : curve_(std::move(curve)) {}
  template <class S>
  S operator()(const S& t) const {
    return lift_scalar<2>([this](const auto& tau) { return detail::curvature_series(curve_(tau)); },
                          t);
  }

 private:
  C curve_;
};

template <class C>
CurvatureOf<C> curvature_of(C curve) {
  return CurvatureOf<C>(std::move(curve));
}

/// Point at t (metres).
template <class C>
Vec2 point(const C& c, double t) {
  return to_vec(c(t));
}

/// First derivative dc/dt (metres per unit of t).
template <class C>
Vec2 velocity(const C& c, double t) {
  const auto j = taylor<1>(c, t);
  return {j.x[1], j.y[1]};
}

/// Unit tangent, in the direction of increasing t. NaN at a stationary point.
template <class C>
Vec2 tangent(const C& c, double t) {
  const Vec2 v = velocity(c, t);
  return v / v.norm();
}

/// Unit normal, the tangent turned +90 deg (to the left). NaN at a stationary point.
template <class C>
Vec2 normal(const C& c, double t) {
  const Vec2 u = tangent(c, t);
  return {-u.y(), u.x()};
}

/// Signed curvature kappa (1/metres; > 0 turning left). 0 at an inflection, NaN at a cusp.
template <class C>
double curvature(const C& c, double t) {
  return detail::curvature_series(taylor<2>(c, t)).value();
}

/// Signed radius of curvature rho = 1/kappa (metres), Figliolini eq. (14). +-inf at an
/// inflection, NaN at a cusp.
template <class C>
double radius_of_curvature(const C& c, double t) {
  const auto j = taylor<2>(c, t);
  const double x1 = j.x[1], y1 = j.y[1], x2 = 2 * j.x[2], y2 = 2 * j.y[2];
  const double v2 = x1 * x1 + y1 * y1;
  return v2 * std::sqrt(v2) / (x1 * y2 - y1 * x2);
}

/// Centre of curvature c + rho N (metres): the evolute's point at t.
template <class C>
Vec2 center_of_curvature(const C& c, double t) {
  return to_vec(detail::evolute_series(taylor<2>(c, t)));
}

/// The n-th evolute's point at t (n = 0: the curve itself), by repeated re-differentiation.
template <int Order, class C>
auto evolute_n(const C& c) {
  if constexpr (Order == 0)
    return c;
  else
    return evolute(evolute_n<Order - 1>(c));
}

}  // namespace offtrack::geom

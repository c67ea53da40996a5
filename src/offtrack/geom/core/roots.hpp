// Root finding for the engine, on Boost.Math's tested solvers: one helper for a root bracketed by
// a sign change (TOMS 748, Alefeld, Potra & Shi 1995, ACM TOMS 21(3): 327-344) and one for Newton
// iteration kept inside a bracket (boost::math::tools::newton_raphson_iterate, which falls back to
// bisection when a step leaves the bracket).
//
// Tolerances are absolute, in the unit of the argument, and are the caller's: each caller states
// why its value suffices (events: the resolution of an event's ends in metres of s; corner: a
// fraction of the vehicle's size; metrics: kOfftrackingChordTolerance). The bracketed solver stops
// when the bracket [lo, hi] it keeps around a sign change has hi - lo <= tol and returns its
// midpoint, so the root is within tol/2 of the result for any continuous g, and within tol for a
// g that merely changes sign (a step): the same guarantee as bisection to tol, in fewer
// evaluations for smooth g (superlinear convergence). Newton stops when a step is below tol, which
// for a simple root with Newton's quadratic convergence leaves an error far below tol.
#pragma once

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace offtrack::geom {

/// The most evaluations either helper makes; far above what they need (bisection from a bracket
/// of 1e6 to 1e-12 takes 60 halvings) and only a guard against a defective g.
inline constexpr std::uintmax_t kRootMaxIterations = 500;

/// A point within tol of a sign change of g in [a, b] (a < b; g(a) and g(b) of opposite signs, or
/// one of them 0), found by TOMS 748. Throws std::invalid_argument when g(a) and g(b) have the same
/// strict sign, std::runtime_error when kRootMaxIterations do not reach tol.
template <class G>
double bracketed_root(G&& g, double a, double b, double tol) {
  const double ga = g(a), gb = g(b);
  if (ga == 0) return a;
  if (gb == 0) return b;
  if ((ga < 0) == (gb < 0)) throw std::invalid_argument("bracketed_root: no sign change on [a, b]");
  std::uintmax_t iterations = kRootMaxIterations;
  const auto stop = [tol](double lo, double hi) { return std::abs(hi - lo) <= tol; };
  const std::pair<double, double> r =
      boost::math::tools::toms748_solve(g, a, b, ga, gb, stop, iterations);
  if (!stop(r.first, r.second)) throw std::runtime_error("bracketed_root: did not converge");
  return 0.5 * (r.first + r.second);
}

/// Newton's method from `guess` kept inside [lo, hi]: `f(x)` returns the pair (value, derivative).
/// Stops when a step is below `tol` (absolute), after at most kRootMaxIterations steps.
template <class F>
double newton_root(F&& f, double guess, double lo, double hi, double tol) {
  // newton_raphson_iterate's criterion is relative: |step| <= |x| 2^(1 - digits). Choose digits
  // so that the criterion is at most `tol` over the whole bracket.
  const double scale = std::max({std::abs(lo), std::abs(hi), tol});
  const int digits = std::clamp(static_cast<int>(std::ceil(std::log2(scale / tol))) + 1, 1,
                                std::numeric_limits<double>::digits);
  std::uintmax_t iterations = kRootMaxIterations;
  return boost::math::tools::newton_raphson_iterate(f, guess, lo, hi, digits, iterations);
}

}  // namespace offtrack::geom

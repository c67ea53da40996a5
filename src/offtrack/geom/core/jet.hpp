// Taylor jets: truncated power series for forward-mode automatic differentiation to any order.
//
// A Jet<T, N> holds the Taylor coefficients c_0..c_N of a function f about a point t0,
//   f(t0 + h) = c_0 + c_1 h + ... + c_N h^N + O(h^(N+1)),
// so the k-th derivative is f^(k)(t0) = k! c_k (derivative(k)). Arithmetic and the elementary
// functions below act on the truncated series (Griewank & Walther, "Evaluating Derivatives",
// ch. 13: the standard recurrences obtained from f' = g(f) a'), so a curve written once as a
// function template of its scalar yields all its derivatives at once, exactly up to rounding:
// no finite differences, no hand-transcribed chains (docs/architecture.md: every algorithm has an
// independent oracle).
//
// Units: a jet carries whatever its value carries; coefficient k carries value-unit / param-unit^k.
//
// Accuracy: each coefficient is a short sum of products of lower ones; its error is a few ulps of
// the largest term in that sum (so relative to max_j |a_j| r^-j for a function analytic in a disc
// of radius r). Tested against Cauchy-integral Taylor coefficients in long double to ~1e-15
// relative (tests/geom/jet_test.cpp).
//
// Degenerate cases (nothing throws; the value follows IEEE rules):
//  - log, sqrt, division, pow with a negative exponent at a zero value: the value is +-inf or NaN
//    and so are the higher coefficients (sqrt at 0 is not differentiable: its c_1 is inf/NaN).
//  - atan2 at (0, 0): value atan2(0, 0), derivatives NaN.
//  - Comparisons (<, >, ==, ...) compare values only, so a branch in a curve is frozen at the
//    expansion point; abs(x) is -x or x accordingly (not differentiable at a zero value).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace offtrack::geom {

template <class T, int N>
class Jet {
  static_assert(N >= 0, "a jet has order >= 0");

 public:
  using value_type = T;
  static constexpr int order = N;

  /// The coefficients c_0..c_N (public: jets are plain values).
  std::array<T, N + 1> c{};

  constexpr Jet() = default;
  /// A constant (all derivatives zero). Implicit, so `2.0 * x` and `x + 1` work.
  constexpr Jet(T value) { c[0] = value; }  // NOLINT(google-explicit-constructor)

  /// The independent variable at t0: c_0 = t0, c_1 = 1.
  static constexpr Jet variable(T t0) {
    Jet j(t0);
    if constexpr (N >= 1) j.c[1] = T(1);
    return j;
  }

  constexpr T value() const { return c[0]; }
  constexpr T operator[](int k) const { return c[static_cast<std::size_t>(k)]; }
  constexpr T& operator[](int k) { return c[static_cast<std::size_t>(k)]; }
  /// The k-th derivative at t0, k! c_k (0 <= k <= N).
  constexpr T derivative(int k) const {
    T f = T(1);
    for (int i = 2; i <= k; ++i) f *= T(i);
    return f * c[static_cast<std::size_t>(k)];
  }

  // ---- arithmetic --------------------------------------------------------------------------
  friend constexpr Jet operator+(const Jet& x) { return x; }
  friend constexpr Jet operator-(const Jet& x) {
    Jet r;
    for (int k = 0; k <= N; ++k) r[k] = -x[k];
    return r;
  }
  constexpr Jet& operator+=(const Jet& y) {
    for (int k = 0; k <= N; ++k) c[k] += y[k];
    return *this;
  }
  constexpr Jet& operator-=(const Jet& y) {
    for (int k = 0; k <= N; ++k) c[k] -= y[k];
    return *this;
  }
  constexpr Jet& operator*=(const Jet& y) { return *this = *this * y; }
  constexpr Jet& operator/=(const Jet& y) { return *this = *this / y; }

  friend constexpr Jet operator+(Jet x, const Jet& y) { return x += y; }
  friend constexpr Jet operator-(Jet x, const Jet& y) { return x -= y; }
  friend constexpr Jet operator+(Jet x, T y) { return x.c[0] += y, x; }
  friend constexpr Jet operator+(T x, Jet y) { return y.c[0] += x, y; }
  friend constexpr Jet operator-(Jet x, T y) { return x.c[0] -= y, x; }
  friend constexpr Jet operator-(T x, const Jet& y) { return -y + x; }

  /// Cauchy product, truncated at order N.
  friend constexpr Jet operator*(const Jet& x, const Jet& y) {
    Jet r;
    for (int k = 0; k <= N; ++k) {
      T s = T(0);
      for (int j = 0; j <= k; ++j) s += x[j] * y[k - j];
      r[k] = s;
    }
    return r;
  }
  friend constexpr Jet operator*(Jet x, T y) {
    for (int k = 0; k <= N; ++k) x[k] *= y;
    return x;
  }
  friend constexpr Jet operator*(T x, Jet y) { return y * x; }

  /// q = x / y from q y = x: q_k = (x_k - sum_{j=1..k} y_j q_{k-j}) / y_0.
  friend constexpr Jet operator/(const Jet& x, const Jet& y) {
    Jet q;
    for (int k = 0; k <= N; ++k) {
      T s = x[k];
      for (int j = 1; j <= k; ++j) s -= y[j] * q[k - j];
      q[k] = s / y[0];
    }
    return q;
  }
  friend constexpr Jet operator/(Jet x, T y) {
    for (int k = 0; k <= N; ++k) x[k] /= y;
    return x;
  }
  friend constexpr Jet operator/(T x, const Jet& y) { return Jet(x) / y; }

  // ---- comparisons (values only) -----------------------------------------------------------
  friend constexpr bool operator<(const Jet& x, const Jet& y) { return x[0] < y[0]; }
  friend constexpr bool operator>(const Jet& x, const Jet& y) { return x[0] > y[0]; }
  friend constexpr bool operator<=(const Jet& x, const Jet& y) { return x[0] <= y[0]; }
  friend constexpr bool operator>=(const Jet& x, const Jet& y) { return x[0] >= y[0]; }
  friend constexpr bool operator==(const Jet& x, const Jet& y) { return x[0] == y[0]; }

  // ---- elementary functions (found by ADL; write `using std::sin; sin(x)` in generic code) --
  friend Jet abs(const Jet& x) { return x[0] < T(0) ? -x : x; }

  /// e' = e a': e_k = (1/k) sum_{j=1..k} j a_j e_{k-j}.
  friend Jet exp(const Jet& a) {
    using std::exp;
    Jet e;
    e[0] = exp(a[0]);
    for (int k = 1; k <= N; ++k) {
      T s = T(0);
      for (int j = 1; j <= k; ++j) s += T(j) * a[j] * e[k - j];
      e[k] = s / T(k);
    }
    return e;
  }

  /// a l' = a': l_k = (k a_k - sum_{j=1..k-1} j l_j a_{k-j}) / (k a_0).
  friend Jet log(const Jet& a) {
    using std::log;
    Jet l;
    l[0] = log(a[0]);
    for (int k = 1; k <= N; ++k) {
      T s = T(k) * a[k];
      for (int j = 1; j < k; ++j) s -= T(j) * l[j] * a[k - j];
      l[k] = s / (T(k) * a[0]);
    }
    return l;
  }

  /// r^2 = a: r_k = (a_k - sum_{j=1..k-1} r_j r_{k-j}) / (2 r_0).
  friend Jet sqrt(const Jet& a) {
    using std::sqrt;
    Jet r;
    r[0] = sqrt(a[0]);
    for (int k = 1; k <= N; ++k) {
      T s = a[k];
      for (int j = 1; j < k; ++j) s -= r[j] * r[k - j];
      r[k] = s / (T(2) * r[0]);
    }
    return r;
  }

  friend Jet sin(const Jet& a) { return sincos(a, false)[0]; }
  friend Jet cos(const Jet& a) { return sincos(a, false)[1]; }
  friend Jet sinh(const Jet& a) { return sincos(a, true)[0]; }
  friend Jet cosh(const Jet& a) { return sincos(a, true)[1]; }

  /// t' = (1 - t^2) a', with w = 1 - t^2 built alongside (no overflow for large |a_0|).
  friend Jet tanh(const Jet& a) {
    using std::tanh;
    Jet t, w;
    t[0] = tanh(a[0]);
    w[0] = T(1) - t[0] * t[0];
    for (int k = 1; k <= N; ++k) {
      T s = T(0);
      for (int j = 1; j <= k; ++j) s += T(j) * a[j] * w[k - j];
      t[k] = s / T(k);
      T q = T(0);
      for (int i = 0; i <= k; ++i) q += t[i] * t[k - i];
      w[k] = -q;
    }
    return t;
  }

  /// r' = a' / (1 + a^2).
  friend Jet atan(const Jet& a) {
    using std::atan;
    return integrate(atan(a[0]), deriv(a) / (T(1) + a * a));
  }

  /// r' = (x y' - y x') / (x^2 + y^2); value std::atan2(y_0, x_0) (range (-pi, pi]).
  friend Jet atan2(const Jet& y, const Jet& x) {
    using std::atan2;
    return integrate(atan2(y[0], x[0]), (x * deriv(y) - y * deriv(x)) / (x * x + y * y));
  }

  /// x^n for integer n by repeated squaring; n < 0 gives 1 / x^|n|, n = 0 gives 1.
  friend Jet pow(const Jet& x, int n) {
    if (n < 0) return T(1) / pow(x, -n);
    Jet r(T(1)), b = x;
    for (unsigned m = static_cast<unsigned>(n); m != 0; m >>= 1) {
      if (m & 1u) r = r * b;
      if (m > 1) b = b * b;
    }
    return r;
  }

 private:
  /// {sin, cos} (or {sinh, cosh} when `hyperbolic`) together, from s' = c a', c' = -+ s a'.
  static std::array<Jet, 2> sincos(const Jet& a, bool hyperbolic) {
    using std::cos;
    using std::cosh;
    using std::sin;
    using std::sinh;
    Jet s, co;
    s[0] = hyperbolic ? sinh(a[0]) : sin(a[0]);
    co[0] = hyperbolic ? cosh(a[0]) : cos(a[0]);
    const T sign = hyperbolic ? T(1) : T(-1);
    for (int k = 1; k <= N; ++k) {
      T ss = T(0), cc = T(0);
      for (int j = 1; j <= k; ++j) {
        ss += T(j) * a[j] * co[k - j];
        cc += T(j) * a[j] * s[k - j];
      }
      s[k] = ss / T(k);
      co[k] = sign * cc / T(k);
    }
    return {s, co};
  }
  /// The series of a' (its top coefficient, unknown at this order, is left 0; the callers only
  /// use coefficients 0..N-1 of what they build from it).
  static constexpr Jet deriv(const Jet& a) {
    Jet d;
    for (int k = 0; k < N; ++k) d[k] = T(k + 1) * a[k + 1];
    return d;
  }
  /// The series r with r_0 = r0 and r' = p (coefficients 0..N-1 of p used).
  static constexpr Jet integrate(T r0, const Jet& p) {
    Jet r(r0);
    for (int k = 1; k <= N; ++k) r[k] = p[k - 1] / T(k);
    return r;
  }
};

/// The derivative as a series one order shorter: d_k = (k+1) c_{k+1}.
template <class T, int N>
constexpr Jet<T, N - 1> derivative(const Jet<T, N>& x) {
  static_assert(N >= 1, "the derivative of an order-0 jet is unknown");
  Jet<T, N - 1> d;
  for (int k = 0; k < N; ++k) d[k] = T(k + 1) * x[k + 1];
  return d;
}

/// The first K+1 coefficients (K <= N).
template <int K, class T, int N>
constexpr Jet<T, K> truncate(const Jet<T, N>& x) {
  static_assert(0 <= K && K <= N, "truncate to an order the jet has");
  Jet<T, K> r;
  for (int k = 0; k <= K; ++k) r[k] = x[k];
  return r;
}

/// Series composition f(g(h)) where f is the Taylor series of some function about g(0) (so f's
/// variable is g - g_0) and g any jet: Horner in (g - g_0), exact to order N.
template <class T, int N>
constexpr Jet<T, N> compose(const Jet<T, N>& f, Jet<T, N> g) {
  g[0] = T(0);
  Jet<T, N> r(f[N]);
  for (int k = N - 1; k >= 0; --k) r = r * g + f[k];
  return r;
}

/// What a scalar type is: a floating-point number (order 0) or a jet over one.
template <class S>
struct ScalarTraits {
  static_assert(std::is_floating_point_v<S>, "scalars are floating point numbers or jets");
  using base = S;
  static constexpr int order = 0;
};
template <class T, int N>
struct ScalarTraits<Jet<T, N>> {
  using base = T;
  static constexpr int order = N;
};

/// The value of a scalar or jet.
template <class S>
constexpr typename ScalarTraits<S>::base value_of(const S& x) {
  if constexpr (ScalarTraits<S>::order == 0 && std::is_floating_point_v<S>)
    return x;
  else
    return x[0];
}

}  // namespace offtrack::geom

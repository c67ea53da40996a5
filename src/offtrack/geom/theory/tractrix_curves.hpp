// The linear and circular tractrices of a drawbar AB of length a, their evolutes and the closed
// forms of Figliolini 2023 (Lanni, Figliolini, Angeles, IDETC 2023), eqs. (1)-(13).
//
// Frames and signs (metres, radians, counter-clockwise positive):
//  - Linear (Figliolini Fig. 1; the same curve as Alexander–Maddocks 1988 (6.5)-(6.6)): the front
//    point A runs up the +Y axis from the origin, A(s) = (0, s); the rear point B starts at
//    (a, 0) with the drawbar perpendicular to the path, so B(s) = (a sech(s/a), s - a tanh(s/a)),
//    s = distance travelled by A (any real; s < 0 is the mirror branch below the cusp at s = 0).
//    With s increasing B turns clockwise on both branches (signed rho_T < 0, |rho_T| = eq. 2).
//  - Circular (Figliolini Figs. 5-6): O the origin, A on the circle of radius r_A, A(phi) =
//    r_A (cos phi, sin phi), phi the angle swept by A (radians, any real); B = A + a with
//    a = a (cos(phi - gamma), sin(phi - gamma)) (eqs. 9-11), gamma the angle of r_A relative
//    to a. Inner: B starts at (r_A - a, 0), gamma(0) = pi; outer: B starts at (r_A + a, 0),
//    gamma(0) = 0. Both need r_A > a; both tend to the circle |OB| = b = sqrt(r_A^2 - a^2).
//
// gamma(phi) is eq. (13) rewritten without its removable singularity at phi = 0, with
// T = tanh(k phi / 2) = (e^{k phi} - 1)/(e^{k phi} + 1), k = b/a, s = b/(r_A - a):
//   inner: gamma = pi - 2 atan(T / s)   (= 2 atan(s (e+1)/(e-1)) of eq. 13 for phi > 0, mod 2 pi;
//                                        continuous through phi = 0 instead of jumping by 2 pi)
//   outer: gamma = 2 atan(s T)          (= the second of eq. 13, identically)
// Both are written as templates of their scalar so jets give gamma', gamma'', ... (checked in the
// tests against the printed (17)-(20), (31), (33)); the printed (25)-(30), (32), (34) are damaged
// in the copy we worked from and are not used (each was re-derived and checked). Evolutes of any
// order come from plane_curve.hpp.
//
// Accuracy: the curves are evaluated to a few ulps of their coordinates; the closed forms (2)-(8)
// likewise, except near their endpoints (x -> a and x -> 0 in (1)-(2), x_e -> 2a in (4)) where the
// square roots lose up to half the digits (relative error ~ sqrt(eps / (a - x))).
//
// Degenerate cases: the cusp (linear s = 0, B = (a, 0); inner phi = 0) has rho_T = 0 and no
// tangent direction from derivatives of B (B' = 0; the drawbar still gives it); the curves approach
// their asymptotes (the Y axis, the circle of radius b) as |s|, |phi| grow, where rho_T -> inf
// (linear) or b (circular) and the instant centre recedes to infinity (linear, ~ a cosh(s/a)) or
// settles at O (circular).
#pragma once

#include <cmath>

#include "offtrack/geom/core/plane_curve.hpp"
#include "offtrack/geom/core/vec.hpp"

namespace offtrack::geom::tractrix {

// ---- linear tractrix (Figliolini eqs. 1-8)
// -------------------------------------------------------

/// Front point A(s) = (0, s), metres.
template <class S>
Point2<S> linear_A(double /*a*/, const S& s) {
  return {S(0.0), s};
}

/// Rear point B(s) = (a sech(s/a), s - a tanh(s/a)), metres (A–M 6.5-6.6 = Figliolini eq. 1).
template <class S>
Point2<S> linear_B(double a, const S& s) {
  using std::cosh;
  using std::tanh;
  const S u = s / a;
  return {a / cosh(u), s - a * tanh(u)};
}

/// Figliolini eq. (1): y(x) = a log((a + sqrt(a^2 - x^2))/x) - sqrt(a^2 - x^2), 0 < x <= a (the
/// s >= 0 branch). A template, so the curve (x, y(x)) can be differentiated.
template <class S>
S linear_y(double a, const S& x) {
  using std::log;
  using std::sqrt;
  const S r = sqrt(a * a - x * x);
  return a * log((a + r) / x) - r;
}

/// Figliolini eq. (2): rho_T = a sqrt(a^2 - x^2) / x (metres, 0 < x <= a), the (unsigned) radius
/// of curvature of the tractrix at abscissa x; 0 at the cusp x = a.
double linear_rho(double a, double x);

/// Figliolini eq. (3): the evolute of the linear tractrix (= its fixed centrode, a catenary with
/// vertex B_0 = (a, 0)): y = a log((x + sqrt(x^2 - a^2))/a), x >= a (the s >= 0 branch).
double catenary_y(double a, double x);

/// The same catenary parametrised by s (the evolute point of B(s), = the instant centre I(s) and
/// level with A): (a cosh(s/a), s). Any real s.
template <class S>
Point2<S> catenary(double a, const S& s) {
  using std::cosh;
  return {a * cosh(s / a), s};
}

/// Figliolini eq. (4): the evolute of the catenary (second evolute of the tractrix),
/// y_e = -(x_e/(4a)) sqrt(x_e^2 - 4a^2) + a log((x_e + sqrt(x_e^2 - 4a^2))/(2a)), x_e >= 2a
/// (the s >= 0 branch; s < 0 is its mirror in the X axis).
double catenary_evolute_y(double a, double x_e);

/// Figliolini eq. (5): the catenary family F(x, y, a) = y/a - log((x + sqrt(x^2 - a^2))/a), a
/// template in all three so dF/da (eq. 6) comes from a jet in a.
template <class S>
S catenary_family(const S& x, const S& y, const S& a) {
  using std::log;
  using std::sqrt;
  return y / a - log((x + sqrt(x * x - a * a)) / a);
}

/// The root t* of t tanh t = 1 (t* = 1.19967864...), the catenary parameter y/a at which each
/// catenary of the family touches its envelope (Newton's method to full precision).
double envelope_parameter();

/// Slope y/x = t*/cosh t* = 1/sinh t* = 0.66274... of the envelope line of the catenary family
/// (Figliolini eqs. 6-8), through the origin O.
double envelope_slope();

/// Figliolini eq. (7): the drawbar length a whose catenary touches the envelope at (x, y).
double envelope_a(double x, double y);

/// Figliolini eq. (8), its left-hand side: zero on the envelope line.
double envelope_residual(double x, double y);

// ---- circular tractrices (Figliolini eqs. 9-13)
// ----------------------------------------------------

enum class Branch { inner, outer };

class CircularTractrix {
 public:
  /// a: drawbar length (metres, > 0); rA: radius of A's circle (metres, > a: the closed forms need
  /// r_A > a). Throws std::invalid_argument otherwise (NaN-proof).
  CircularTractrix(double a, double rA, Branch branch);

  double a() const { return a_; }
  double rA() const { return rA_; }
  Branch branch() const { return branch_; }
  /// b = sqrt(r_A^2 - a^2), the asymptotic radius |OB| (metres).
  double b() const { return b_; }
  /// k = b/a and s = b/(r_A - a) of eq. (13) (dimensionless).
  double k() const { return k_; }
  double s() const { return s_; }

  /// gamma(phi), radians (see the file comment for the branch: continuous in phi).
  template <class S>
  S gamma(const S& phi) const {
    using std::atan;
    using std::tanh;
    const S T = tanh(phi * (0.5 * k_));
    if (branch_ == Branch::inner) return pi - 2.0 * atan(T / s_);
    return 2.0 * atan(T * s_);
  }
  /// A(phi) = r_A (cos phi, sin phi), eq. (10).
  template <class S>
  Point2<S> A(const S& phi) const {
    using std::cos;
    using std::sin;
    return {rA_ * cos(phi), rA_ * sin(phi)};
  }
  /// B(phi) = r_A + a, eqs. (9)-(11).
  template <class S>
  Point2<S> B(const S& phi) const {
    using std::cos;
    using std::sin;
    const S g = phi - gamma(phi);
    return {rA_ * cos(phi) + a_ * cos(g), rA_ * sin(phi) + a_ * sin(g)};
  }
  /// B as a curve callable (for plane_curve.hpp).
  auto curve() const {
    return [self = *this](const auto& phi) { return self.B(phi); };
  }

  /// Signed radius of curvature of B's path at phi (metres), by AD of eqs. (9)-(13); 0 at the cusp
  /// of the inner branch (phi = 0).
  double rho(double phi) const;
  /// First evolute (eqs. 21-22; = the fixed centrode of the drawbar) at phi, metres. Computed as
  /// the instant centre I(phi) (bresse.hpp), so it is defined at the cusp too.
  Vec2 first_evolute(double phi) const;
  /// Second evolute (eqs. 23-24; the evolute of the fixed centrode) at phi, metres: the AD centre
  /// of curvature of I(phi). Non-finite where the centrode has an inflection.
  Vec2 second_evolute(double phi) const;

 private:
  double a_, rA_;
  Branch branch_;
  double b_ = 0, k_ = 0, s_ = 0;
};

/// Linear tractrix conveniences: the signed radius of curvature of B(s) by AD (0 at s = 0, the
/// cusp), the first and second evolutes (metres; through the instant centre, as for the circular
/// ones, so defined at the cusp).
double linear_rho_ad(double a, double s);
Vec2 linear_first_evolute(double a, double s);
Vec2 linear_second_evolute(double a, double s);

}  // namespace offtrack::geom::tractrix

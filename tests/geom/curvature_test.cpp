// geom.curvature: the closed forms of Figliolini 2023 as oracles for the AD machinery
// (plane_curve.hpp, tractrix_curves.hpp, bresse.hpp), property tests of the Bresse circles, and
// the instant centre cross-checked against the solver.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "geom/oracles.hpp"
#include "geom/vehicles.hpp"
#include "offtrack/geom/core/plane_curve.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/theory/bresse.hpp"
#include "offtrack/geom/theory/tractrix_curves.hpp"

using namespace offtrack::geom;
using offtrack::test::figliolini_circular_B;
using offtrack::test::figliolini_linear_y;
using tractrix::Branch;
using tractrix::CircularTractrix;

namespace {

constexpr double a_fig = 2.85;  // Figliolini's drawbar (Figs. 11-12), metres

// Independent transcriptions of Figliolini 2023 (checked as printed).
struct GammaDerivs {
  double g1, g2, g3;
};
GammaDerivs figliolini_gamma_derivs(double a, double rA, double phi, bool inner) {
  const double b = std::sqrt(rA * rA - a * a), k = b / a, s = b / (rA - a);
  const double e = std::exp(k * phi), e2 = e * e, e3 = e2 * e, e4 = e2 * e2;
  if (inner) {
    const double D = s * s * (e + 1) * (e + 1) + (e - 1) * (e - 1);
    return {-4 * s * k * e / D,                                    // (17)
            4 * s * k * k * (1 + s * s) * e * (e2 - 1) / (D * D),  // (18)
            4 * s * k * k * k * (1 + s * s) * e / (D * D * D) *    // (31)
                ((s * s + 1) * (-e4 + 6 * e2 - 1) + 2 * (s * s - 1) * (e3 + e))};
  }
  const double D = s * s * (e - 1) * (e - 1) + (e + 1) * (e + 1);
  return {4 * s * k * e / D,                                      // (19)
          -4 * s * k * k * (1 + s * s) * e * (e2 - 1) / (D * D),  // (20)
          -4 * s * k * k * k * (1 + s * s) * e / (D * D * D) *    // (33)
              ((s * s + 1) * (-e4 + 6 * e2 - 1) + 2 * (1 - s * s) * (e3 + e))};
}

// Figliolini (15)-(17) [the second (16)/(17) pair are x'', y''], (14), (21)-(22).
struct CircularClosed {
  double rho;
  Vec2 evolute;
};
CircularClosed figliolini_circular_closed(double a, double rA, double phi, double gamma,
                                          bool inner) {
  const GammaDerivs g = figliolini_gamma_derivs(a, rA, phi, inner);
  const double p = phi - gamma, w = 1 - g.g1;
  const double x = rA * std::cos(phi) + a * std::cos(p), y = rA * std::sin(phi) + a * std::sin(p);
  const double x1 = -rA * std::sin(phi) - a * w * std::sin(p);
  const double y1 = rA * std::cos(phi) + a * w * std::cos(p);
  const double x2 = -rA * std::cos(phi) - a * (-g.g2 * std::sin(p) + w * w * std::cos(p));
  const double y2 = -rA * std::sin(phi) + a * (-g.g2 * std::cos(p) - w * w * std::sin(p));
  const double v2 = x1 * x1 + y1 * y1, cr = x1 * y2 - y1 * x2;
  const double H = v2 / cr;
  return {std::sqrt(v2 * v2 * v2) / cr, {x - y1 * H, y + x1 * H}};
}

double rel(const Vec2& got, const Vec2& ref) {
  return (got - ref).norm() / std::max(1.0, ref.norm());
}

}  // namespace

TEST_CASE("geom.curvature.linear_rho_eq2_vs_ad") {
  const double a = a_fig;
  const auto by_s = [a](const auto& s) { return tractrix::linear_B(a, s); };
  const auto by_x = [a](const auto& x) {
    using S = std::decay_t<decltype(x)>;
    return Point2<S>{x, tractrix::linear_y(a, x)};
  };
  double worst = 0;
  for (double s = -8; s <= 8; s += 0.125) {
    if (s == 0) continue;
    const double x = tractrix::linear_B(a, s).x;
    const double ref = tractrix::linear_rho(a, x);
    const double ad_s = radius_of_curvature(by_s, s);
    worst = std::max(worst, std::abs(std::abs(ad_s) - ref) / ref);
    CHECK(ad_s < 0);  // clockwise with s increasing, both branches
    CHECK(tractrix::linear_rho_ad(a, s) == ad_s);
    if (s > 0 && x < 0.999 * a) {  // eq. (1) as a graph over x (the s > 0 branch)
      const double ad_x = radius_of_curvature(by_x, x);
      CHECK(std::abs(std::abs(ad_x) - ref) < 1e-13 * ref / (1 - x / a));
      CHECK(std::abs(tractrix::linear_B(a, s).y - figliolini_linear_y(a, x)) < 1e-13 * (1 + s));
    }
  }
  INFO("worst relative |rho_AD| - rho_(2): " << worst);
  CHECK(worst < 1e-13);
  CHECK(tractrix::linear_rho_ad(a, 0.0) == 0.0);  // the cusp
  CHECK(tractrix::linear_rho(a, a) == 0.0);
}

TEST_CASE("geom.curvature.linear_evolute_is_the_catenary_eq3") {
  const double a = a_fig;
  const auto B = [a](const auto& s) { return tractrix::linear_B(a, s); };
  double worst = 0;
  for (double s = -6; s <= 6; s += 0.25) {
    const Vec2 cat = to_vec(tractrix::catenary(a, s));
    if (s != 0) worst = std::max(worst, rel(center_of_curvature(B, s), cat));
    CHECK(rel(tractrix::linear_first_evolute(a, s), cat) < 1e-15);  // through I, also at the cusp
    if (s > 0) CHECK(std::abs(cat.y() - tractrix::catenary_y(a, cat.x())) < 1e-14 * (1 + s));
    CHECK(cat.y() == s);  // Omega is level with A (README)
  }
  INFO("worst relative |AD evolute - catenary|: " << worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("geom.curvature.catenary_evolute_eq4_vs_ad_second_evolute") {
  const double a = a_fig;
  const auto B = [a](const auto& s) { return tractrix::linear_B(a, s); };
  const auto cat = [a](const auto& s) { return tractrix::catenary(a, s); };
  double worst_nested = 0, worst_eq4 = 0;
  for (double s = 0.25; s <= 6; s += 0.25) {
    const Vec2 e_cat = center_of_curvature(cat, s);   // evolute of the closed-form catenary (3)
    const Vec2 e_nested = point(evolute_n<2>(B), s);  // evolute of the AD evolute of the tractrix
    const Vec2 e_lib = tractrix::linear_second_evolute(a, s);
    worst_nested = std::max({worst_nested, rel(e_nested, e_cat), rel(e_lib, e_cat)});
    const double y4 = tractrix::catenary_evolute_y(a, e_cat.x());
    worst_eq4 = std::max(worst_eq4, std::abs(y4 - e_cat.y()) / std::max(1.0, std::abs(y4)));
  }
  INFO("AD second evolute vs evolute of (3): " << worst_nested << "; eq. (4): " << worst_eq4);
  CHECK(worst_nested < 1e-13);
  // (4) loses digits near its vertex x_e = 2a (sqrt(x_e^2 - 4a^2)) and by cancellation.
  CHECK(worst_eq4 < 1e-13);
}

TEST_CASE("geom.curvature.catenary_family_envelope_eqs5_8") {
  const double t = tractrix::envelope_parameter();
  CHECK(std::abs(t * std::tanh(t) - 1) < 3e-16);  // 1 ulp
  const double m = tractrix::envelope_slope();
  CHECK(m == Approx(0.6627).margin(5e-5));
  CHECK(std::abs(tractrix::envelope_residual(1.0, m)) < 1e-15);   // eq. (8) on the line
  CHECK(std::abs(tractrix::envelope_residual(1.0, 0.7)) > 1e-3);  // and not off it
  for (double x : {0.5, 2.0, 7.3}) {
    const double y = m * x;
    const double a = tractrix::envelope_a(x, y);  // eq. (7)
    using J = Jet<double, 2>;
    const J F = tractrix::catenary_family(J(x), J(y), J::variable(a));  // eq. (5) with a jet in a
    INFO("x = " << x << " F = " << F[0] << " dF/da = " << F[1]);
    CHECK(std::abs(F[0]) < 1e-15);      // the catenary of that a passes through the point
    CHECK(std::abs(F[1] * a) < 1e-14);  // eq. (6): tangency
    CHECK(F.derivative(2) > 0);         // an envelope touching from one side
    // The catenary of drawbar a is tangent to the line there: its slope (1/sinh) equals m.
    const double sl = 1 / std::sinh(y / a);
    CHECK(sl == Approx(m).epsilon(1e-14));
  }
}

TEST_CASE("geom.curvature.circular_gamma_derivatives_vs_eqs17_20_31_33") {
  using J = Jet<double, 3>;
  double worst = 0;
  for (double ratio : {1.05, 5.0 / 2.85, 3.0, 8.0}) {
    const double rA = ratio * a_fig;
    for (bool inner : {true, false}) {
      const CircularTractrix c(a_fig, rA, inner ? Branch::inner : Branch::outer);
      for (double phi = -2.0; phi <= 6.0; phi += 0.1) {
        if (std::abs(phi) < 1e-9)
          continue;  // (17)-(20), (31), (33) are fine at 0 too, but (13) is not
        const J g = c.gamma(J::variable(phi));
        const GammaDerivs ref = figliolini_gamma_derivs(a_fig, rA, phi, inner);
        const double scale = std::max({1.0, std::abs(ref.g1), std::abs(ref.g2), std::abs(ref.g3)});
        worst = std::max({worst, std::abs(g.derivative(1) - ref.g1) / scale,
                          std::abs(g.derivative(2) - ref.g2) / scale,
                          std::abs(g.derivative(3) - ref.g3) / scale});
        // B from the printed (13) (oracles.hpp) vs the singularity-free rewrite.
        CHECK(rel(to_vec(c.B(phi)), figliolini_circular_B(a_fig, rA, phi, inner)) < 1e-13);
      }
    }
  }
  INFO("worst relative error of gamma', gamma'', gamma''': " << worst);
  CHECK(worst < 1e-13);  // measured 3.5e-14 (r_A/a = 1.05: (13) cancels near r_A = a)
}

TEST_CASE("geom.curvature.circular_rho_eq14_and_first_evolute_eqs21_22") {
  double worst_rho = 0, worst_ev = 0, worst_I = 0;
  for (double ratio : {1.05, 5.0 / 2.85, 3.0}) {
    const double rA = ratio * a_fig;
    for (bool inner : {true, false}) {
      const CircularTractrix c(a_fig, rA, inner ? Branch::inner : Branch::outer);
      const auto B = c.curve();
      for (double phi = -2.0; phi <= 6.0; phi += 0.1) {
        if (std::abs(phi) < 1e-9) continue;  // the cusp
        const CircularClosed ref = figliolini_circular_closed(a_fig, rA, phi, c.gamma(phi), inner);
        // Relative to max(|rho|, a): near the cusp rho -> 0 and both sides cancel.
        worst_rho = std::max(worst_rho,
                             std::abs(c.rho(phi) - ref.rho) / std::max(std::abs(ref.rho), a_fig));
        worst_ev = std::max(worst_ev, rel(center_of_curvature(B, phi), ref.evolute));
        worst_I = std::max(worst_I, rel(c.first_evolute(phi), ref.evolute));
      }
      CHECK(std::abs(c.rho(0.0)) < 1e-14 * rA);  // the cusp (B' = 0 up to rounding)
    }
  }
  INFO("rho (14): " << worst_rho << "; evolute (21)-(22): " << worst_ev << "; via I: " << worst_I);
  CHECK(worst_rho < 1e-13);
  CHECK(worst_ev < 1e-13);
  CHECK(worst_I < 1e-13);
}

TEST_CASE("geom.curvature.circular_second_evolute_two_ad_routes_agree") {
  // Evolute of the AD evolute of B (nested jets) vs the AD centre of curvature of I(phi).
  double worst = 0;
  for (bool inner : {true, false}) {
    const CircularTractrix c(a_fig, 5.0, inner ? Branch::inner : Branch::outer);
    for (double phi = 0.1; phi <= 5.0; phi += 0.1) {
      const Vec2 nested = point(evolute_n<2>(c.curve()), phi);
      worst = std::max(worst, rel(nested, c.second_evolute(phi)));
    }
  }
  INFO("worst: " << worst);
  CHECK(worst < 1e-11);
}

TEST_CASE("geom.curvature.bresse_properties_linear") {
  const double a = a_fig;
  for (double s = -5; s <= 5; s += 0.25) {
    const DrawbarInvariants r = linear_drawbar(a, s);
    INFO("s = " << s);
    const double D = r.inflection_diameter, tol = 1e-13 * std::max(1.0, D);
    // The instant centre is the tractrix's centre of curvature (moving centrode = rear axle line).
    CHECK((r.instant_center - r.tractrix_center).norm() < tol);
    // Omega of lambda coincides with the cuspidal pole R.
    CHECK((r.centrode_center - r.cuspidal_pole).norm() < tol);
    // Euler–Savary with rho_l = inf: |rho_lambda| = Delta (Figliolini: rho_lambda = -Delta).
    CHECK(std::abs(std::abs(r.rho_lambda) - D) < tol);
    // The two circles have equal diameters (rolling without slipping).
    CHECK(std::abs(r.return_diameter - D) < tol);
    // A moves on a straight line: it lies on the inflection circle, and A' = A.
    CHECK(std::abs((r.A - r.inflection_center).norm() - 0.5 * D) < tol);
    CHECK((r.inflection_point_A - r.A).norm() < tol);
    // B' is along AB (the rolling condition the construction assumes).
    const auto B = [a](const auto& t) { return tractrix::linear_B(a, t); };
    if (s != 0) CHECK(std::abs(cross(velocity(B, s), r.A - r.B)) < 1e-14 * a);
  }
}

TEST_CASE("geom.curvature.bresse_properties_circular_and_eqs35_43") {
  double worst_scaled = 0;
  for (double ratio : {1.05, 5.0 / 2.85, 3.0}) {
    const double rA = ratio * a_fig;
    for (bool inner : {true, false}) {
      const CircularTractrix c(a_fig, rA, inner ? Branch::inner : Branch::outer);
      const auto A = [c](const auto& t) { return c.A(t); };
      const auto B = [c](const auto& t) { return c.B(t); };
      const auto l = moving_centrode(A, B);
      for (double phi = -1.5; phi <= 5.0; phi += 0.125) {
        const DrawbarInvariants r = circular_drawbar(c, phi);
        const double D = r.inflection_diameter;
        // Near gamma = pi/2 (outer branch with s > 1) the normals at A and B become parallel and
        // I runs off to infinity; the error grows like |I|^2 / a there (the conditioning of the
        // intersection), hence the second factor.
        const double scale = std::max({1.0, D, r.instant_center.norm()});
        const double tol = 1e-13 * scale * (1 + scale / a_fig);
        worst_scaled = std::max(worst_scaled, (r.centrode_center - r.cuspidal_pole).norm() /
                                                  (scale * (1 + scale / a_fig)));
        INFO("rA/a = " << ratio << (inner ? " inner" : " outer") << " phi = " << phi);
        CHECK((r.centrode_center - r.cuspidal_pole).norm() < tol);
        CHECK(std::abs(std::abs(r.rho_lambda) - D) < tol);
        CHECK(std::abs(r.return_diameter - D) < tol);
        CHECK((r.instant_center - r.tractrix_center).norm() < tol);
        CHECK(std::abs(to_vec(l(phi)).x()) < tol);  // the moving centrode is the rear-axle line
        const double gamma = c.gamma(phi);
        // (39): I on line OA at r_A + a / cos(gamma).
        CHECK((figliolini_instant_center(a_fig, rA, phi, gamma) - r.instant_center).norm() < tol);
        // (35)-(36) as oriented segments on line OA: A - A' = (|IA|^2 / r_A) (A - O)/r_A.
        const Vec2 IA = r.A - r.instant_center;
        CHECK((r.A - r.inflection_point_A - IA.squaredNorm() / (rA * rA) * r.A).norm() < tol);
        // A' is on the inflection circle.
        CHECK(std::abs((r.inflection_point_A - r.inflection_center).norm() - 0.5 * D) < tol);
        // (37): rho_lambda = IA' / cos(pi - gamma): equals the AD radius, sign included.
        const double rho37 = figliolini_rho_lambda(r.instant_center, r.inflection_point_A, gamma);
        CHECK(std::abs(rho37 - r.rho_lambda) < tol);
        // (38)-(43) as printed: circles of radius |rho_lambda| = Delta (diameter 2 Delta). With
        // rho_lambda / 2 their centres are the two circle centres of the kinematics (which one is
        // which depends on the sign convention of rho_lambda; see the report in bresse.hpp).
        const auto printed = figliolini_circles(rho37, phi, gamma, r.instant_center, false);
        CHECK(std::abs(printed.radius - D) < tol);
        const auto halved = figliolini_circles(rho37, phi, gamma, r.instant_center, true);
        const bool same = (halved.inflection_center - r.inflection_center).norm() < tol &&
                          (halved.return_center - r.return_center).norm() < tol;
        const bool swapped = (halved.inflection_center - r.return_center).norm() < tol &&
                             (halved.return_center - r.inflection_center).norm() < tol;
        CHECK((same || swapped));
        CHECK(std::abs(halved.radius - 0.5 * D) < tol);
      }
    }
  }
  INFO("worst |Omega_lambda - R| / (scale (1 + scale/a)): " << worst_scaled);
  CHECK(worst_scaled < 1e-13);  // measured 3.1e-14
}

TEST_CASE("geom.curvature.instant_center_matches_the_solver") {
  const double a = a_fig;
  // Instant centre from a solved state: normal to the path at A meets the rear-axle line.
  const auto solver_I = [](const VehicleState& st) {
    const Vec2 A = st.lead.position, B = st.rear[0];
    const Vec2 nA = left_normal(st.lead.heading), nB = left_normal(st.theta[0]);
    const double v = cross(A - B, nA) / cross(nB, nA);  // B + v nB on the line A + u nA
    return Vec2(B + v * nB);
  };
  SolveOptions o;
  o.method = Method::exact;
  {
    o.initial_headings = {pi};  // B starts at (a, 0), A runs up +Y
    const Trajectory t =
        solve(offtrack::test::single(a), Path({{0, 0}, pi / 2}, {make_straight(10)}), o);
    for (double s = 0.25; s <= 10; s += 0.25) {
      const VehicleState st = t.at(s);
      const DrawbarInvariants r = linear_drawbar(a, s);
      INFO("linear s = " << s);
      CHECK((st.rear[0] - r.B).norm() < 1e-13);
      CHECK(rel(solver_I(st), r.instant_center) < 1e-12);
    }
  }
  const double rA = 5.0;
  for (bool inner : {true, false}) {
    o.initial_headings = {inner ? 0.0 : pi};
    const Trajectory t =
        solve(offtrack::test::single(a), Path({{rA, 0}, pi / 2}, {make_arc(rA, 2 * pi, true)}), o);
    const CircularTractrix c(a, rA, inner ? Branch::inner : Branch::outer);
    for (double phi = 0.1; phi <= 2 * pi; phi += 0.1) {
      const VehicleState st = t.at(phi * rA);
      const DrawbarInvariants r = circular_drawbar(c, phi);
      INFO((inner ? "inner" : "outer") << " phi = " << phi);
      CHECK((st.rear[0] - r.B).norm() < 1e-13);
      CHECK(rel(solver_I(st), r.instant_center) < 1e-11);
    }
  }
}

TEST_CASE("geom.curvature.plane_curve_degenerate_cases") {
  // An inflection: y = x^3 at x = 0 has rho = inf and a centre of curvature at infinity.
  const auto cubic = [](const auto& x) {
    using S = std::decay_t<decltype(x)>;
    return Point2<S>{x, x * x * x};
  };
  CHECK(curvature(cubic, 0.0) == 0.0);
  CHECK(std::isinf(radius_of_curvature(cubic, 0.0)));
  CHECK(!std::isfinite(center_of_curvature(cubic, 0.0).norm()));
  // A cusp: (t^2, t^3) at t = 0 has no tangent.
  const auto cusp = [](const auto& t) {
    using S = std::decay_t<decltype(t)>;
    return Point2<S>{t * t, t * t * t};
  };
  CHECK(std::isnan(tangent(cusp, 0.0).x()));
  CHECK(std::isnan(curvature(cusp, 0.0)));
  // A vertex of an ellipse: the derivative of the curvature vanishes there.
  const auto ellipse = [](const auto& t) {
    using std::cos;
    using std::sin;
    using S = std::decay_t<decltype(t)>;
    return Point2<S>{2.0 * cos(t), sin(t)};
  };
  const auto k = curvature_of(ellipse)(Jet<double, 1>::variable(0.0));
  CHECK(k[0] == Approx(2.0));  // a / b^2
  CHECK(std::abs(k[1]) < 1e-15);
  CHECK(normal(ellipse, 0.0).x() == Approx(-1));
  // The evolute of the ellipse at t = 0: (a - b^2/a, 0) = (1.5, 0).
  CHECK(center_of_curvature(ellipse, 0.0).x() == Approx(1.5).epsilon(1e-15));
}

TEST_CASE("geom.curvature.bad_parameters_throw") {
  CHECK_THROWS_WITH(CircularTractrix(2.0, 2.0, Branch::inner),
                    Catch::Contains("the closed forms need r_A > a"));
  CHECK_THROWS_WITH(CircularTractrix(0.0, 5.0, Branch::outer), Catch::Contains("positive"));
  CHECK_THROWS(CircularTractrix(NAN, 5.0, Branch::outer));
  CHECK_THROWS(CircularTractrix(1.0, NAN, Branch::outer));
}

// geom.euler_savary_point: the Euler–Savary construction (Figliolini 2023 Fig. 2, eqs. (35)-(36))
// against an independent oracle, the centre of curvature of each body point's own path computed
// by automatic differentiation of the rigid-body motion P(t) = B + x u + y J u.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "offtrack/geom/core/plane_curve.hpp"
#include "offtrack/geom/theory/bresse.hpp"
#include "offtrack/geom/theory/euler_savary_point.hpp"
#include "offtrack/geom/theory/tractrix_curves.hpp"

using namespace offtrack::geom;
using tractrix::Branch;
using tractrix::CircularTractrix;

namespace {

// The path of the body point (x, y) (drawbar frame: origin B, x along B -> A, y to its left).
template <class FA, class FB>
auto body_point_path(FA A, FB B, double x, double y) {
  return [A, B, x, y](const auto& t) {
    using S = std::decay_t<decltype(t)>;
    using std::sqrt;
    const Point2<S> a = A(t), b = B(t);
    const S dx = a.x - b.x, dy = a.y - b.y, n = sqrt(dx * dx + dy * dy);
    const S ux = dx / n, uy = dy / n;
    return Point2<S>{b.x + x * ux - y * uy, b.y + x * uy + y * ux};
  };
}

// Checks the construction for a grid of body points at one configuration; returns the worst
// |Omega_P(Euler–Savary) - Omega_P(AD)| / (|Omega_P - P| + |P - I|).
template <class FA, class FB>
double worst_for(FA A, FB B, const DrawbarInvariants& r, double a) {
  double worst = 0;
  for (double x = -1.0; x <= 2.01; x += 0.25)
    for (double y = -1.5; y <= 1.51; y += 0.25) {
      const auto path = body_point_path(A, B, x * a, y * a);
      const Vec2 P = drawbar_point(r, x * a, y * a);
      REQUIRE((P - point(path, r.t)).norm() < 1e-12 * a * 10);
      const EulerSavaryPoint es = euler_savary_point(r, P);
      const double dist = (es.inflection - P).norm();
      // Skip points within 5 % of the inflection circle or of I (the centre recedes to infinity
      // or the line IP is undefined: the construction's own degenerate cases).
      if (dist < 0.05 * a || (P - r.instant_center).norm() < 0.05 * a) continue;
      const Vec2 oracle = center_of_curvature(path, r.t);
      const double scale = (oracle - P).norm() + (P - r.instant_center).norm();
      worst = std::max(worst, (es.centre - oracle).norm() / scale);
      // P' lies on the inflection circle and on line IP.
      CHECK(std::abs((es.inflection - r.inflection_center).norm() - 0.5 * r.inflection_diameter) <
            1e-12 * std::max(a, r.inflection_diameter));
      CHECK(std::abs(cross(es.inflection - r.instant_center, P - r.instant_center)) <
            1e-12 * scale * scale);
    }
  return worst;
}

}  // namespace

TEST_CASE("geom.euler_savary_point.centres_of_curvature_match_ad_of_each_point_s_path_linear") {
  const double a = 1.0;
  const auto A = [a](const auto& t) { return tractrix::linear_A(a, t); };
  const auto B = [a](const auto& t) { return tractrix::linear_B(a, t); };
  double worst = 0;
  for (double s : {-2.0, -0.6, 0.3, 0.8, 1.2, 2.5}) {
    INFO("s = " << s);
    const DrawbarInvariants r = linear_drawbar(a, s);
    worst = std::max(worst, worst_for(A, B, r, a));
    // A runs on a straight line: it is its own inflection point (on the inflection circle).
    const EulerSavaryPoint ea = euler_savary_point(r, r.A);
    CHECK((ea.inflection - r.A).norm() < 1e-13);
    CHECK_FALSE(std::abs(ea.rho) < 1e6);
    // B is on the pole tangent (the rear-axle line): P' = I and Omega_B = I (Figliolini: the
    // instant centre is the tractrix's centre of curvature).
    const EulerSavaryPoint eb = euler_savary_point(r, r.B);
    CHECK((eb.centre - r.instant_center).norm() < 1e-13 * (1 + r.instant_center.norm()));
    CHECK((eb.centre - r.tractrix_center).norm() < 1e-12 * (1 + r.instant_center.norm()));
  }
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-11);
}

TEST_CASE("geom.euler_savary_point.centres_of_curvature_match_ad_circular_and_eq35") {
  double worst = 0;
  for (Branch branch : {Branch::inner, Branch::outer}) {
    const CircularTractrix c(1.0, 3.0, branch);
    const auto A = [c](const auto& t) { return c.A(t); };
    const auto B = [c](const auto& t) { return c.B(t); };
    for (double phi : {0.2, 0.5, 0.9, 1.6, 3.0}) {
      INFO((branch == Branch::inner ? "inner" : "outer") << " phi = " << phi);
      const DrawbarInvariants r = circular_drawbar(c, phi);
      worst = std::max(worst, worst_for(A, B, r, 1.0));
      // Figliolini (35)-(36): A's inflection point is bresse.hpp's A', and A's centre of
      // curvature is O (A runs on the circle r_A): rho = (Omega_A A) = r_A along IA when I is
      // inside the circle, -r_A when outside.
      const EulerSavaryPoint ea = euler_savary_point(r, r.A);
      CHECK((ea.inflection - r.inflection_point_A).norm() < 1e-12);
      CHECK(ea.centre.norm() < 1e-11);
      CHECK(std::abs(std::abs(ea.rho) - 3.0) < 1e-11);
    }
  }
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-11);
}

TEST_CASE("geom.euler_savary_point.degenerate_points_give_ieee_values") {
  const DrawbarInvariants r = linear_drawbar(1.0, 0.8);
  const EulerSavaryPoint at_I = euler_savary_point(r, r.instant_center);
  CHECK(std::isnan(at_I.centre.x()));
  const EulerSavaryPoint at_W = euler_savary_point(r, r.inflection_pole);
  CHECK_FALSE(std::isfinite(at_W.rho));
}

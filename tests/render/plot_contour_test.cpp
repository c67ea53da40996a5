// render.plot_contour: marching squares and superlevel regions (render/contour.hpp), the
// greyscale-safe colour map (render/colour_map.hpp) and the contour-map plot (plot.hpp).
// Oracles: fields that are linear in x and y (the contour is then exactly a line and the region
// exactly a clipped half-plane: Sutherland–Hodgman and the shoelace formula, written here);
// linear interpolation along each edge recomputed independently; CIE L* from sRGB by the
// standard formulas (not the library's).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "offtrack/render/colour_map.hpp"
#include "offtrack/render/contour.hpp"
#include "offtrack/render/plot.hpp"
#include "offtrack/render/style.hpp"
#include "tools.hpp"

using namespace offtrack::render;

namespace {

ScalarGrid sample(const std::function<double(double, double)>& f, double x0, double x1, int nx,
                  double y0, double y1, int ny) {
  ScalarGrid g;
  for (int i = 0; i < nx; ++i) g.xs.push_back(x0 + (x1 - x0) * i / (nx - 1));
  for (int j = 0; j < ny; ++j) g.ys.push_back(y0 + (y1 - y0) * j / (ny - 1));
  for (const double y : g.ys)
    for (const double x : g.xs) g.values.push_back(f(x, y));
  return g;
}

double area(const std::vector<Vec2>& ring) {
  double a = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2& p = ring[k];
    const Vec2& q = ring[(k + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// The rectangle [x0,x1] x [y0,y1] clipped to a x + b y + c >= 0 (Sutherland–Hodgman).
std::vector<Vec2> clipped_rectangle(double x0, double x1, double y0, double y1, double a, double b,
                                    double c) {
  const std::vector<Vec2> rect{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  std::vector<Vec2> out;
  auto s = [&](const Vec2& p) { return a * p.x() + b * p.y() + c; };
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 p = rect[k], q = rect[(k + 1) % 4];
    if (s(p) >= 0) out.push_back(p);
    if ((s(p) >= 0) != (s(q) >= 0)) out.push_back(p + s(p) / (s(p) - s(q)) * (q - p));
  }
  return out;
}

}  // namespace

TEST_CASE("render.plot_contour.linear_field_the_contour_is_the_exact_line_high_side_left") {
  const auto f = [](double x, double y) { return 2 * x - 3 * y + 1; };
  const ScalarGrid g = sample(f, 0, 1, 11, 0, 2, 15);
  const auto lines = contour_polylines(g, 0.5);
  REQUIRE(lines.size() == 1);
  REQUIRE(lines[0].size() >= 3);
  for (const Vec2& p : lines[0]) CHECK(f(p.x(), p.y()) == Approx(0.5).margin(1e-14));
  for (std::size_t k = 1; k < lines[0].size(); ++k) {
    const Vec2 d = lines[0][k] - lines[0][k - 1];
    CHECK(-d.y() * 2 + d.x() * -3 > 0);  // left normal . gradient
  }
}

TEST_CASE("render.plot_contour.linear_field_the_superlevel_region_has_the_exact_area") {
  const ScalarGrid g =
      sample([](double x, double y) { return 2 * x - 3 * y + 1; }, 0, 1, 11, 0, 2, 15);
  for (const double level : {-4.0, -1.2, 0.5, 2.9, 3.5}) {
    double sum = 0;
    for (const auto& ring : superlevel_rings(g, level)) {
      CHECK(area(ring) > 0);  // counter-clockwise
      sum += area(ring);
    }
    CHECK(sum == Approx(area(clipped_rectangle(0, 1, 0, 2, 2, -3, 1 - level))).margin(1e-13));
  }
}

TEST_CASE("render.plot_contour.crossings_interpolate_exactly_along_grid_edges") {
  const auto f = [](double x, double y) { return x * x + y * y; };
  const ScalarGrid g = sample(f, -1.5, 1.5, 31, -1.5, 1.5, 31);
  const auto lines = contour_polylines(g, 1.0);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].front().x() == lines[0].back().x());  // closed
  CHECK(lines[0].front().y() == lines[0].back().y());
  const double h = 0.1;
  for (const Vec2& p : lines[0]) {
    // On a vertical grid line x = x_i (or a horizontal one): linear interpolation of the two
    // samples of that edge gives the level.
    const double fi = (p.x() + 1.5) / h, fj = (p.y() + 1.5) / h;
    const bool on_x = std::abs(fi - std::round(fi)) < 1e-9,
               on_y = std::abs(fj - std::round(fj)) < 1e-9;
    REQUIRE((on_x || on_y));
    double za, zb, t;
    if (on_x) {
      const double x = g.xs[static_cast<std::size_t>(std::lround(fi))];
      const double ya = -1.5 + h * std::floor(fj), yb = ya + h;
      za = f(x, ya), zb = f(x, yb), t = (p.y() - ya) / h;
    } else {
      const double y = g.ys[static_cast<std::size_t>(std::lround(fj))];
      const double xa = -1.5 + h * std::floor(fi), xb = xa + h;
      za = f(xa, y), zb = f(xb, y), t = (p.x() - xa) / h;
    }
    CHECK(za + t * (zb - za) == Approx(1.0).margin(1e-13));
    CHECK(std::hypot(p.x(), p.y()) == Approx(1).margin(h * h));  // chord error of the circle
  }
}

TEST_CASE("render.plot_contour.lines_are_the_boundaries_of_the_regions_saddles_included") {
  const ScalarGrid g =
      sample([](double x, double y) { return x * y + 0.05 * x; }, -1, 1, 5, -1, 1, 5);
  for (const double level : {-0.3, 0.0, 0.02, 0.4}) {
    const auto rings = superlevel_rings(g, level);
    for (const auto& line : contour_polylines(g, level))
      for (std::size_t k = 1; k < line.size(); ++k) {
        bool found = false;
        for (const auto& r : rings)
          for (std::size_t m = 0; m < r.size() && !found; ++m)
            found = r[m] == line[k - 1] && r[(m + 1) % r.size()] == line[k];
        CHECK(found);
      }
  }
}

TEST_CASE("render.plot_contour.colour_map_lightness_is_monotone_survives_greyscale") {
  // CIE L* by the standard sRGB -> Y -> L* formulas.
  auto lstar = [](const Rgba& c) {
    auto lin = [](int u) {
      const double v = u / 255.0;
      return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    const double Y = 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
    return Y > 216.0 / 24389.0 ? 116 * std::cbrt(Y) - 16 : Y * 24389.0 / 27.0;
  };
  for (const Style& s :
       {default_style(), test::style_named("report"), test::style_named("aashto")}) {
    double last = -1;
    for (int k = 0; k < colour_map_size; ++k) {
      const RoleStyle& r = s.role(colour_map_role(k));
      REQUIRE(r.fill.has_value());
      const double L = lstar(*r.fill);
      CHECK(L == Approx(lightness(*r.fill)).margin(1e-12));
      CHECK(L == Approx(42 + 54.0 * k / (colour_map_size - 1)).margin(0.5));
      CHECK(L > last + 3);
      last = L;
    }
  }
  for (double t = 0; t <= 1; t += 0.01)
    CHECK(lstar(sequential_colour(t)) == Approx(42 + 54 * t).margin(0.5));
}

TEST_CASE("render.plot_contour.levels_cover_the_data") {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {-0.37, 5.2}, {0, 1}, {-12.5, -3.1}, {1e-4, 3e-4}, {-90, 90}}) {
    const auto v = contour_levels(lo, hi, 12);
    CHECK(v.front() <= lo);
    CHECK(v.back() >= hi);
    CHECK(v.size() <= static_cast<std::size_t>(colour_map_size) + 1);
    CHECK(v.size() >= 3);
  }
  CHECK(contour_levels(2, 2).size() == 3);
}

TEST_CASE("render.plot_contour.plot_bands_labelled_lines_colour_bar_reproducible") {
  auto build = [] {
    PlotOptions o;
    o.width_mm = 100;
    o.height_mm = 80;
    o.equal_aspect = false;
    o.colour_bar_mm = 16;
    o.colour_bar_label = "z";
    Plot plot(o);
    const ScalarGrid g =
        sample([](double x, double y) { return std::sin(x) * std::cos(y); }, 0, 3, 61, 0, 3, 61);
    plot.view(0, 3, 0, 3);
    const auto levels = contour_levels(-1, 1, 10);
    plot.contour_fill(g, levels);
    plot.contour_lines(g, levels);
    plot.colour_bar(levels);
    return plot.finish();
  };
  const Figure a = build(), b = build();
  const Layer* data = a.scene.find("data");
  REQUIRE(data != nullptr);
  int fills = 0, lines = 0;
  for (const Item& it : data->items) {
    if (it.role.starts_with("colour_map_")) ++fills;
    if (it.role == "contour") ++lines;
  }
  CHECK(fills >= 8);
  CHECK(lines >= 8);
  const Layer* bar = a.scene.find("colour_bar");
  REQUIRE(bar != nullptr);
  const Layer* labels = a.scene.find("contour_labels");
  REQUIRE(labels != nullptr);
  int contour_labels = 0;
  for (const Item& it : labels->items) contour_labels += it.role == "contour_label";
  CHECK(contour_labels >= 5);
  CHECK(a.scene.layers.size() == b.scene.layers.size());
  CHECK(std::get<Polygon>(data->items.front().shape).rings.front() ==
        std::get<Polygon>(b.scene.find("data")->items.front().shape).rings.front());
  // Bad input.
  Plot p({});
  p.view(0, 1, 0, 1);
  const ScalarGrid g = sample([](double x, double) { return x; }, 0, 1, 3, 0, 1, 3);
  CHECK_THROWS_AS(p.contour_fill(g, {1.0}), std::invalid_argument);
  CHECK_THROWS_AS(p.contour_fill(g, {1.0, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(p.colour_bar({0, 1}), std::invalid_argument);  // no room reserved
  ScalarGrid bad = g;
  bad.values[4] = NAN;
  CHECK_THROWS_AS(p.contour_fill(bad, {0, 1}), std::invalid_argument);
}

// A scene that exercises every primitive, shaped like a turning template: used by the output
// tests and rendered to PNG for looking at.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "offtrack/render/scene.hpp"

namespace offtrack::render::test {

inline std::vector<Vec2> arc_points(Vec2 c, double r, double a0, double a1, int n = 90) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) pts.push_back(c + r * geom::unit(a0 + (a1 - a0) * i / n));
  return pts;
}

inline std::vector<Vec2> rectangle(Vec2 centre, double length, double width, double heading) {
  const Vec2 u = geom::unit(heading), v = geom::left_normal(heading);
  const double a = length / 2, b = width / 2;
  return {centre + a * u + b * v, centre - a * u + b * v, centre - a * u - b * v,
          centre + a * u - b * v};
}

/// World: a 90 degree left turn about the origin (radii in metres), like a swept-path sheet.
/// Paper: a title block and a scale bar in the bottom-right corner of a `w` x `h` mm page.
inline Scene demo_scene(double page_w_mm, double page_h_mm) {
  using geom::pi;
  Scene s;
  const Vec2 c(0, 0);
  const double r_in = 5.5, r_out = 14.0;

  // Envelope: an annulus sector with a small hole (tests even-odd), then the paths.
  Ring outer = arc_points(c, r_out, -pi / 2, 0.0);
  Ring inner = arc_points(c, r_in, 0.0, -pi / 2);
  outer.insert(outer.end(), inner.begin(), inner.end());
  Ring hole = rectangle(c + 9.5 * geom::unit(-pi / 4), 1.5, 1.0, -pi / 4);
  s.layer("envelope").add(Polygon{{outer, hole}, FillRule::even_odd}, "envelope_fill");
  s.layer("envelope")
      .add(Hatch{{rectangle(Vec2(-6, -12), 3, 2, 0)}, FillRule::even_odd, geom::rad(45), 1.0},
           "angle_marks");

  auto& paths = s.layer("paths");
  paths.add(Polyline{arc_points(c, r_out, -pi / 2, 0.0)}, "front_overhang_path");
  paths.add(Polyline{arc_points(c, 12.8, -pi / 2, 0.0)}, "outer_front_wheel_path");
  paths.add(Polyline{arc_points(c, r_in, -pi / 2, 0.0)}, "inner_rear_wheel_path");
  paths.add(Polyline{arc_points(c, 9.0, -pi / 2, 0.0)}, "wheel_paths");
  paths.add(Polyline{arc_points(c, 11.5, -pi / 2, 0.0)}, "lead_path");
  paths.add(Polyline{{Vec2(-2, -16), Vec2(-2, 4)}}, "centreline");

  auto& marks = s.layer("marks");
  marks.add(Polyline{{Vec2(-0.6, 0), Vec2(0.6, 0)}}, "turn_centre");
  marks.add(Polyline{{Vec2(0, -0.6), Vec2(0, 0.6)}}, "turn_centre");
  marks.add(Circle{c, 0.3}, "turn_centre");
  for (int deg = 0; deg <= 90; deg += 30) {
    const double a = -pi / 2 + geom::rad(deg);
    marks.add(Polyline{{c + (r_out + 0.3) * geom::unit(a), c + (r_out + 1.3) * geom::unit(a)}},
              "angle_marks");
    marks.add(Text{c + (r_out + 1.8) * geom::unit(a), std::to_string(deg) + "°", HAlign::centre,
                   VAlign::middle, a + pi / 2, std::nullopt},
              "angle_marks");
  }
  marks.add(Arc{c, 3.0, -pi / 2, 0.0}, "angle_marks");
  marks.add(Arc{c, 2.5, 0.0, -pi / 2}, "circle");

  auto& dims = s.layer("dimensions");
  dims.add(RadialDimension{c, 12.8, geom::rad(-60), "R 12.80 m"}, "radii_dimensions");
  dims.add(RadialDimension{c, r_out, geom::rad(-20), "R 14.00 m"}, "radii_dimensions");
  dims.add(RadialDimension{c, r_in, geom::rad(-35), "R 5.50"}, "radii_dimensions");
  dims.add(Dimension{Vec2(r_in, 0), Vec2(r_out, 0), "8.50 m", 6.0}, "radii_dimensions");
  dims.add(Dimension{Vec2(-2, -16), Vec2(-2, -14.5), "1.5", -4.0}, "radii_dimensions");

  auto& veh = s.layer("vehicle");
  for (int deg = 0; deg <= 90; deg += 45) {
    const double a = -pi / 2 + geom::rad(deg);
    const Vec2 p = 10.5 * geom::unit(a);
    veh.add(Polygon{{rectangle(p, 6.0, 2.4, a + pi / 2)}}, "vehicle_outline");
    for (double f : {-1.8, 1.8})
      for (double side : {-1.0, 1.0})
        veh.add(Polygon{{rectangle(p + f * geom::unit(a + pi / 2) + side * 1.05 * geom::unit(a),
                                   0.9, 0.3, a + pi / 2)}},
                "vehicle_wheels");
  }
  veh.add(Text{Vec2(-1, -17), "START", HAlign::left, VAlign::top, 0, std::nullopt}, "legend");

  auto& paper = s.layer("sheet", Space::paper);
  const double x1 = page_w_mm - 10, y0 = 10, bw = 90, bh = 28;
  paper.add(Polygon{{{Vec2(x1 - bw, y0), Vec2(x1, y0), Vec2(x1, y0 + bh), Vec2(x1 - bw, y0 + bh)}}},
            "title_block");
  paper.add(Polyline{{Vec2(x1 - bw, y0 + 18), Vec2(x1, y0 + 18)}}, "title_block");
  paper.add(Text{Vec2(x1 - bw + 3, y0 + 23), "WB-67 INTERSTATE SEMITRAILER", HAlign::left,
                 VAlign::middle, 0, std::nullopt},
            "title_text");
  paper.add(Text{Vec2(x1 - bw + 3, y0 + 15), "Minimum turning path, 90°\nScale 1:200   Paper A4",
                 HAlign::left, VAlign::top, 0, std::nullopt},
            "title_block");
  paper.add(Text{Vec2(x1 - 3, y0 + 3), "offtrack 0.1.0", HAlign::right, VAlign::bottom, 0, 6.0},
            "legend");
  // Scale bar: 0-10 m at 1:200 = 50 mm, alternate filled blocks.
  for (int i = 0; i < 5; ++i) {
    const double x = 15 + 10 * i;
    Ring r{Vec2(x, 14), Vec2(x + 10, 14), Vec2(x + 10, 16), Vec2(x, 16)};
    paper.add(Polygon{{r}}, i % 2 == 0 ? "scale_bar" : "title_block");
    paper.add(
        Text{Vec2(x, 17), std::to_string(2 * i), HAlign::centre, VAlign::baseline, 0, std::nullopt},
        "legend");
  }
  paper.add(Text{Vec2(65, 17), "10 m", HAlign::centre, VAlign::baseline, 0, std::nullopt},
            "legend");
  paper.add(
      Text{Vec2(page_w_mm / 2, page_h_mm - 12), "WARNING: steering lock exceeded at s = 12.3 m",
           HAlign::centre, VAlign::top, 0, std::nullopt},
      "warning");
  return s;
}

}  // namespace offtrack::render::test

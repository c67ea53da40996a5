#include "offtrack/compose/vehicle_sketch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "offtrack/compose/vehicle_drawing.hpp"
#include "offtrack/geom/core/vec.hpp"

namespace offtrack::compose {
namespace {

using geom::Vec2;
using namespace render;

std::string value(double metres, Units u) {
  const double v = metres / metres_per(u);
  return u == Units::ft ? fmt::format("{:.1f}", v) : fmt::format("{:.2f}", v);
}

// Estimated width of a label, mm (0.6 em a glyph: DejaVu Sans' digits are 0.64 em).
double text_width(const std::string& text, double size_pt) {
  std::size_t glyphs = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++glyphs;
  return 0.62 * size_pt * render::mm_per_pt * static_cast<double>(glyphs);
}

}  // namespace

double add_vehicle_sketch(Layer& drawing, Layer& dims, Layer& labels, const geom::Vehicle& v,
                          Units u, const PaperRect& box, const Style& style) {
  // The vehicle straight, facing -x (front on the left, as the exhibits draw it), its lead point
  // at the origin: x grows rearward.
  const geom::VehicleState st = straight_state(v, Vec2(0, 0), geom::pi);
  double front = 0, rear = 0, half_width = 0;
  for (std::size_t j = 0; j < v.size(); ++j) {
    const geom::Unit& un = v.units[j];
    // Unit axis from the rear axle R_j forward; forward is -x here.
    const double rx = st.rear[j].x();
    front = std::min(front, rx - un.body_front_x());
    rear = std::max(rear, rx - un.body_rear_x());
    half_width = std::max({half_width, 0.5 * un.width, 0.5 * un.track});
  }
  const double length = rear - front;

  // The pieces dimensioned along the axis, below: front overhang, each wheelbase (and hitch
  // offset), rear overhang (vehicle x, grows rearward).
  struct Piece {
    double a, b;
    std::string text;
  };
  std::vector<Piece> pieces;
  const double steer_x = st.front[0].x();
  const geom::Unit& first = v.units.front();
  if (std::abs(first.front_overhang) > 1e-9)
    pieces.push_back(
        {st.rear[0].x() - first.body_front_x(), steer_x, value(std::abs(first.front_overhang), u)});
  for (std::size_t j = 0; j < v.size(); ++j) {
    const geom::Unit& un = v.units[j];
    pieces.push_back({st.front[j].x(), st.rear[j].x(), value(un.wheelbase, u)});
    if (j + 1 < v.size() && std::abs(un.hitch) > 1e-9)
      pieces.push_back({st.rear[j].x(), st.front[j + 1].x(), value(std::abs(un.hitch), u)});
  }
  const geom::Unit& last = v.units.back();
  const double rear_overhang = -last.body_rear_x();  // behind the last effective axle
  if (std::abs(rear_overhang) > 1e-9)
    pieces.push_back({st.rear.back().x(), st.rear.back().x() + rear_overhang,
                      value(std::abs(rear_overhang), u)});

  const double dim_pt = style.role("radii_dimensions").font_size_pt;
  const double arrow = style.role("radii_dimensions").arrow_mm;
  const double row = dim_pt * render::mm_per_pt * 1.6 + 1.5;  // one row of dimensions, mm
  const double caption_h = style.role("legend").font_size_pt * render::mm_per_pt * 1.5;
  // Rows of the pieces at scale k (mm per vehicle unit), greedily: a piece goes on the first row
  // where its label fits inside its own span (row 0 only) and clears the labels already on that
  // row by 1 mm, so neighbours never collide. Empty when `rows` rows are not enough.
  auto assign_rows = [&](double k, std::size_t rows) {
    std::vector<std::size_t> out;
    std::vector<double> row_end(rows, -1e9);  // paper x where each row's last label ends
    for (const Piece& p : pieces) {
      const double xa = k * std::min(p.a, p.b), xb = k * std::max(p.a, p.b);
      const double tw = text_width(p.text, dim_pt), mid = 0.5 * (xa + xb);
      const bool inside = tw + 2 * arrow < xb - xa;
      std::size_t r = inside || rows == 1 ? 0 : 1;
      while (r < rows && mid - 0.5 * tw < row_end[r] + 1.0) ++r;
      if (r == rows) return std::vector<std::size_t>{};
      row_end[r] = std::max(mid + 0.5 * tw, xb);
      out.push_back(r);
    }
    return out;
  };
  // Rows: the caption and the overall length above; the rows of pieces below; width and track at
  // the ends. The sketch takes the largest scale at which its pieces fit in the fewest rows (one
  // to three), so a short vehicle is not drawn small to leave room for rows it does not need.
  const double left_room = row + 2, right_room = row + 2;
  auto below_for = [&](std::size_t rows) { return (2.4 + 1.2 * (rows - 1)) * row; };
  auto scale_for = [&](std::size_t rows) {
    return std::min((box.width - left_room - right_room) / length,
                    (box.height - caption_h - 1.6 * row - below_for(rows)) / (2 * half_width));
  };
  std::size_t rows = 1;
  std::vector<std::size_t> row_of;
  for (; rows <= 3; ++rows) {
    row_of = assign_rows(scale_for(rows), rows);
    if (!row_of.empty() || pieces.empty()) break;
  }
  if (rows > 3) {  // even three rows crowd: stack the pieces one a row, cycling
    rows = 3;
    row_of.clear();
    for (std::size_t i = 0; i < pieces.size(); ++i) row_of.push_back(i % 3);
  }
  const double k = scale_for(rows);
  const double below = below_for(rows);
  const double height = caption_h + 1.6 * row + 2 * half_width * k + below;
  const double x0 = box.x + left_room - front * k;   // paper x of vehicle x = 0
  const double yc = box.y + below + half_width * k;  // the vehicle's axis
  auto P = [&](const Vec2& m) { return Vec2(x0 + k * m.x(), yc + k * m.y()); };

  // Line work: the sketch of the straight vehicle, mapped to paper.
  Layer world;
  world.name = "sketch-world";
  add_vehicle_outline(world, v, st);
  for (const Item& item : world.items) {
    if (const auto* pl = std::get_if<Polyline>(&item.shape)) {
      Polyline q = *pl;
      for (Vec2& p : q.points) p = P(p);
      drawing.add(q, item.role);
    } else if (const auto* pg = std::get_if<Polygon>(&item.shape)) {
      Polygon q = *pg;
      for (Ring& r : q.rings)
        for (Vec2& p : r) p = P(p);
      drawing.add(q, item.role);
    }
  }

  const double top = yc + half_width * k, bottom = yc - half_width * k;
  // The labels stay where the rows put them (not movable: the placer would undo the rows).
  auto horizontal = [&](double xa, double xb, double y, const std::string& text) {
    dims.add(Dimension{Vec2(x0 + k * xa, y), Vec2(x0 + k * xb, y), text, 0.0, false},
             "radii_dimensions");
  };
  // Overall length, above.
  horizontal(front, rear, top + 0.8 * row, value(length, u));
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    horizontal(std::min(p.a, p.b), std::max(p.a, p.b), bottom - (1.0 + 1.2 * row_of[i]) * row,
               p.text);
  }

  // Width of the widest body at the left end, track of the last unit at the right end.
  double width = 0;
  for (const geom::Unit& un : v.units) width = std::max(width, un.width);
  const double xl = x0 + k * front - 0.6 * row, xr = x0 + k * rear + 0.6 * row;
  dims.add(Dimension{Vec2(xl, yc - 0.5 * width * k), Vec2(xl, yc + 0.5 * width * k),
                     value(width, u), 0.0},
           "radii_dimensions");
  dims.add(Dimension{Vec2(xr, yc + 0.5 * last.track * k), Vec2(xr, yc - 0.5 * last.track * k),
                     value(last.track, u), 0.0},
           "radii_dimensions");

  labels.add(Text{Vec2(box.x, box.y + height - 0.5 * caption_h),
                  fmt::format("Design vehicle, {} (not to scale)", unit_symbol(u)), HAlign::left,
                  VAlign::middle, 0, std::nullopt},
             "legend");
  return height;
}

}  // namespace offtrack::compose

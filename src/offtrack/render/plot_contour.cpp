// Plot: filled contour maps, labelled iso-lines and the colour bar (declared in plot.hpp; the
// contouring itself is contour.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "offtrack/render/colour_map.hpp"
#include "offtrack/render/plot.hpp"

namespace offtrack::render {

namespace {

constexpr double bar_gap = 2.5, bar_width = 3.5;

void check_levels(const std::vector<double>& levels, const char* what) {
  if (levels.size() < 2 || levels.size() > static_cast<std::size_t>(colour_map_size) + 1)
    throw std::invalid_argument(fmt::format("plot: {} needs 2 to {} levels (got {})", what,
                                            colour_map_size + 1, levels.size()));
  for (std::size_t k = 0; k < levels.size(); ++k)
    if (!std::isfinite(levels[k]) || (k > 0 && !(levels[k] > levels[k - 1])))
      throw std::invalid_argument(
          fmt::format("plot: {} levels must be finite and increasing", what));
}

double smallest_step(const std::vector<double>& levels) {
  double step = INFINITY;
  for (std::size_t k = 1; k < levels.size(); ++k) step = std::min(step, levels[k] - levels[k - 1]);
  return std::isfinite(step) ? step : 1.0;
}

}  // namespace

std::vector<double> contour_levels(double lo, double hi, int target) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
    throw std::invalid_argument("contour_levels: need finite lo <= hi");
  if (lo == hi) {
    const double h = lo == 0 ? 1.0 : 0.5 * std::abs(lo);
    return {lo - h, lo, lo + h};
  }
  for (int t = std::max(2, target);; --t) {
    std::vector<double> v = nice_ticks(lo, hi, t);
    const double step = v.size() > 1 ? v[1] - v[0] : hi - lo;
    if (v.empty() || v.front() > lo) v.insert(v.begin(), (v.empty() ? hi : v.front()) - step);
    while (v.back() < hi) v.push_back(v.back() + step);
    if (v.size() <= static_cast<std::size_t>(colour_map_size) + 1 || t <= 2) return v;
  }
}

void Plot::contour_fill(const ScalarGrid& grid, const std::vector<double>& levels) {
  if (!has_view_) throw std::logic_error("plot: view() before contour_fill()");
  check_levels(levels, "contour_fill");
  validate(grid);
  const int bands = static_cast<int>(levels.size()) - 1;
  for (int k = 0; k < bands; ++k) {
    Polygon poly{{}, FillRule::nonzero};
    for (const auto& ring : superlevel_rings(grid, levels[static_cast<std::size_t>(k)])) {
      Ring r;
      r.reserve(ring.size());
      for (const Vec2& p : ring) r.push_back(to_paper(p));
      poly.rings.push_back(std::move(r));
    }
    if (!poly.rings.empty()) data_.add(std::move(poly), colour_map_band_role(k, bands));
  }
}

void Plot::contour_lines(const ScalarGrid& grid, const std::vector<double>& levels,
                         const std::string& role, const std::string& label_role) {
  if (!has_view_) throw std::logic_error("plot: view() before contour_lines()");
  validate(grid);
  const double step = smallest_step(levels);
  for (const double level : levels) {
    if (!std::isfinite(level)) throw std::invalid_argument("plot: contour levels must be finite");
    auto lines = contour_polylines(grid, level);
    // The longest line on paper carries the label.
    std::size_t longest = lines.size();
    double best = 0;
    for (std::size_t l = 0; l < lines.size(); ++l) {
      double len = 0;
      for (std::size_t k = 1; k < lines[l].size(); ++k)
        len += (to_paper(lines[l][k]) - to_paper(lines[l][k - 1])).norm();
      if (len > best) best = len, longest = l;
    }
    const std::string text = tick_label(level, step);
    const double half = 0.5 * 0.55 * 6.0 * mm_per_pt * static_cast<double>(text.size()) + 0.8;
    Vec2 anchor{NAN, NAN}, along{1, 0};
    if (!label_role.empty() && longest < lines.size() && best > 6 * half) {
      const auto& line = lines[longest];
      double run = 0;
      for (std::size_t k = 1; k < line.size(); ++k) {
        const Vec2 a = to_paper(line[k - 1]), b = to_paper(line[k]);
        const double seg = (b - a).norm();
        if (run + seg >= 0.5 * best && seg > 0) {
          anchor = a + (0.5 * best - run) / seg * (b - a);
          along = (b - a) / seg;
          break;
        }
        run += seg;
      }
    }
    for (std::size_t l = 0; l < lines.size(); ++l) {
      if (l != longest || !std::isfinite(anchor.x())) {
        curve(lines[l], role);
        continue;
      }
      // Break the labelled line where the label sits (points within `half` mm dropped).
      std::vector<Vec2> piece;
      for (const Vec2& p : lines[l]) {
        if ((to_paper(p) - anchor).norm() < half) {
          curve(piece, role);
          piece.clear();
        } else {
          piece.push_back(p);
        }
      }
      curve(piece, role);
    }
    if (std::isfinite(anchor.x()) && !label_role.empty()) {
      double angle = std::atan2(along.y(), along.x());
      if (angle > 0.5 * std::numbers::pi) angle -= std::numbers::pi;
      if (angle <= -0.5 * std::numbers::pi) angle += std::numbers::pi;
      contour_labels_.add(Text{anchor, text, HAlign::centre, VAlign::middle, angle, std::nullopt},
                          label_role);
    }
  }
}

void Plot::colour_bar(const std::vector<double>& levels) {
  check_levels(levels, "colour_bar");
  if (!(o_.colour_bar_mm > bar_gap + bar_width))
    throw std::invalid_argument("plot: colour_bar() needs PlotOptions::colour_bar_mm > 6");
  bar_levels_ = levels;
}

Layer Plot::colour_bar_layer() const {
  Layer bar{"colour_bar", Space::paper, {}};
  const std::vector<double>& lv = bar_levels_;
  const double x0 = box_.x + box_.width + bar_gap, x1 = x0 + bar_width;
  auto y_of = [&](double v) {
    return box_.y + (v - lv.front()) / (lv.back() - lv.front()) * box_.height;
  };
  const int bands = static_cast<int>(lv.size()) - 1;
  for (int k = 0; k < bands; ++k) {
    const double ya = y_of(lv[static_cast<std::size_t>(k)]);
    const double yb = y_of(lv[static_cast<std::size_t>(k) + 1]);
    bar.add(Polygon{{{{x0, ya}, {x1, ya}, {x1, yb}, {x0, yb}}}, FillRule::nonzero},
            colour_map_band_role(k, bands));
  }
  bar.add(
      Polyline{{{x0, box_.y}, {x1, box_.y}, {x1, box_.y + box_.height}, {x0, box_.y + box_.height}},
               true},
      "axes");
  // Every level ticked; labels every m-th level so that they stand >= 3 mm apart.
  const double spacing = box_.height / bands;
  const std::size_t every = static_cast<std::size_t>(std::max(1.0, std::ceil(3.0 / spacing)));
  const double step = smallest_step(lv);
  for (std::size_t k = 0; k < lv.size(); ++k) {
    const double y = y_of(lv[k]);
    bar.add(Polyline{{{x1, y}, {x1 + 0.8, y}}, false}, "axes");
    if (k % every == 0)
      bar.add(Text{{x1 + 1.3, y},
                   tick_label(lv[k], step),
                   HAlign::left,
                   VAlign::middle,
                   0,
                   std::nullopt},
              "tick_labels");
  }
  if (!o_.colour_bar_label.empty())
    bar.add(Text{{box_.x + box_.width + o_.colour_bar_mm - 0.3, box_.y + 0.5 * box_.height},
                 o_.colour_bar_label,
                 HAlign::centre,
                 VAlign::bottom,
                 0.5 * std::numbers::pi,
                 std::nullopt},
            "tick_labels");
  return bar;
}

}  // namespace offtrack::render

// Benchmark (not a test): for every AASHTO template, the time to solve + sweep + analyze, to build
// the sheet, and to render it to PDF, SVG and PNG (150 dpi); the whole set; and, for comparison,
// the time Cairo alone takes to stroke and fill the same primitives (no styles, no text layout,
// no placement logic), so the renderer's overhead is visible.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "offtrack/compose/style_file.hpp"
#include "offtrack/compose/template_sheet.hpp"
#include "offtrack/geom/solve/solve.hpp"
#include "offtrack/geom/swept/metrics.hpp"
#include "offtrack/geom/swept/swept.hpp"
#include "offtrack/io/template_file.hpp"
#include "offtrack/render/render.hpp"

using namespace offtrack;
using clock_type = std::chrono::steady_clock;

namespace {

double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

// Median of `reps` runs of f, in ms.
template <class F>
double median_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = clock_type::now();
    f();
    t.push_back(ms_since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

cairo_status_t discard(void*, const unsigned char*, unsigned int) {
  return CAIRO_STATUS_SUCCESS;
}

// Cairo alone: every polyline, polygon and hatch ring of the scene's world layers, stroked (and
// polygons filled) with one line width, through the same world -> paper transform.
void cairo_alone(const render::Scene& scene, const render::PageSetup& page,
                 const render::Placement& pl, render::Format f) {
  const double w = page.width_mm() / 25.4 * 72, h = page.height_mm() / 25.4 * 72;
  cairo_surface_t* s = nullptr;
  if (f == render::Format::pdf) s = cairo_pdf_surface_create_for_stream(discard, nullptr, w, h);
  if (f == render::Format::svg) s = cairo_svg_surface_create_for_stream(discard, nullptr, w, h);
  if (f == render::Format::png)
    s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(w / 72 * 150),
                                   static_cast<int>(h / 72 * 150));
  cairo_t* cr = cairo_create(s);
  if (f == render::Format::png) cairo_scale(cr, 150.0 / 72, 150.0 / 72);
  const double k = 72 / 25.4;
  auto move = [&](const geom::Vec2& p, bool first) {
    const geom::Vec2 q = pl.to_paper(p) * k;
    first ? cairo_move_to(cr, q.x(), h - q.y()) : cairo_line_to(cr, q.x(), h - q.y());
  };
  cairo_set_line_width(cr, 0.25 * k);
  for (const auto& layer : scene.layers) {
    if (layer.space != render::Space::world) continue;
    for (const auto& item : layer.items) {
      if (const auto* pl_ = std::get_if<render::Polyline>(&item.shape)) {
        for (std::size_t i = 0; i < pl_->points.size(); ++i) move(pl_->points[i], i == 0);
        if (pl_->closed) cairo_close_path(cr);
        cairo_stroke(cr);
      } else if (const auto* pg = std::get_if<render::Polygon>(&item.shape)) {
        for (const auto& ring : pg->rings) {
          for (std::size_t i = 0; i < ring.size(); ++i) move(ring[i], i == 0);
          cairo_close_path(cr);
        }
        cairo_fill_preserve(cr);
        cairo_stroke(cr);
      }
    }
  }
  cairo_destroy(cr);
  if (f == render::Format::png) {
    cairo_surface_write_to_png_stream(s, discard, nullptr);
  }
  cairo_surface_finish(s);
  cairo_surface_destroy(s);
}

}  // namespace

int main() {
  const std::string root = OFFTRACK_SOURCE_DIR;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(root + "/templates/aashto"))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const render::Style style = compose::read_style(root + "/styles/aashto.toml");
  const int reps = 5;

  fmt::print(
      "Per template (median of {} runs, ms). analyze = solve + sweep (5 mm) + metrics;\n"
      "sheet = scene + furniture; pdf/svg/png = render to memory (png at 150 dpi);\n"
      "cairo = Cairo alone stroking the same world primitives, per format.\n\n",
      reps);
  fmt::print("{:<18} {:>8} {:>7} {:>7} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "template",
             "analyze", "sheet", "pdf", "svg", "png", "cairo-p", "cairo-s", "cairo-i", "total");
  double sum_total = 0;
  const auto t_set = clock_type::now();
  for (const std::string& f : files) {
    const io::TemplateFile t = io::read_template(f);
    geom::Trajectory traj = geom::solve(t.vehicle.vehicle, t.path);
    geom::SweptPath swept = geom::sweep(traj);
    geom::Metrics metrics = geom::analyze(traj, swept);
    const double analyze_ms = median_ms(reps, [&] {
      traj = geom::solve(t.vehicle.vehicle, t.path);
      swept = geom::sweep(traj);
      metrics = geom::analyze(traj, swept);
    });
    compose::SheetInput in;
    in.trajectory = &traj;
    in.swept = &swept;
    in.metrics = &metrics;
    in.title = t.title;
    in.maneuver = "180 deg";
    in.source = t.vehicle.vehicle.source;
    in.units = t.units;
    for (double s = 0; s < t.path.length(); s += t.path.length() / 6) in.outline_s.push_back(s);
    render::PageSetup page;
    page.paper = render::parse_paper(t.units == offtrack::Units::ft ? "ANSI B" : "A3");
    render::Scene scene;
    render::Placement pl;
    const double sheet_ms = median_ms(reps, [&] {
      scene = compose::template_drawing(in, style);
      const render::PageSetup d = compose::drawing_page(page);
      const auto sys = t.units == offtrack::Units::ft ? render::Scale::System::us_engineering
                                                      : render::Scale::System::metric;
      pl = render::place_centred(render::world_bounds(scene),
                                 *render::fit_scale(render::world_bounds(scene), d, sys),
                                 d.drawable());
      compose::add_sheet_furniture(scene, in, page, pl, style);
    });
    double fmt_ms[3], cairo_ms[3];
    const render::Format formats[3] = {render::Format::pdf, render::Format::svg,
                                       render::Format::png};
    for (int k = 0; k < 3; ++k) {
      render::RenderOptions ro;
      ro.dpi = 150;
      fmt_ms[k] = median_ms(
          reps, [&] { (void)render::render_to_memory(scene, style, page, pl, formats[k], ro); });
      cairo_ms[k] = median_ms(reps, [&] { cairo_alone(scene, page, pl, formats[k]); });
    }
    const double total = analyze_ms + sheet_ms + fmt_ms[0];
    sum_total += total;
    fmt::print(
        "{:<18} {:>8.2f} {:>7.2f} {:>7.2f} {:>7.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f}\n",
        std::filesystem::path(f).stem().string(), analyze_ms, sheet_ms, fmt_ms[0], fmt_ms[1],
        fmt_ms[2], cairo_ms[0], cairo_ms[1], cairo_ms[2], total);
  }
  fmt::print(
      "\nwhole set ({} templates): {:.1f} ms for analyze + sheet + PDF (sum of medians); "
      "{:.1f} ms wall for this whole benchmark\n",
      files.size(), sum_total, ms_since(t_set));
  return 0;
}

// Drawing scales and the placement of a world drawing on a page.
//
// A Scale is a ratio paper : world = 1 : N. Metric scales are written "1:500"; US engineering
// scales "1 in = 40 ft" (also "1in=40ft", "1\"=40'"), which is 1 : 480 (12 N). World lengths are
// metres, paper lengths mm: paper_mm = world_m * mm_per_m(), mm_per_m() = 1000 / N.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/render/paper.hpp"
#include "offtrack/render/scene.hpp"

namespace offtrack::render {

struct Scale {
  enum class System { metric, us_engineering };
  System system = System::metric;
  /// metric: N of 1:N; us_engineering: feet per inch (N of 1 in = N ft). Finite, > 0.
  double value = 500;

  /// N of the ratio 1:N (us_engineering: 12 x feet per inch).
  double ratio() const;
  /// Paper millimetres per world metre (1000 / ratio()).
  double mm_per_m() const { return 1000.0 / ratio(); }
  /// "1:500" or "1 in = 40 ft" (shortest round-trip numbers).
  std::string label() const;

  static Scale metric(double n) { return {System::metric, n}; }
  static Scale feet_per_inch(double n) { return {System::us_engineering, n}; }
};

/// Standard scales, largest (most detailed) first: metric 1:1 ... 1:10000; US engineering 1 in =
/// 10, 20, 30, 40, 50, 60, 100 ft and their multiples of 10 up to 1000 ft.
const std::vector<Scale>& standard_scales(Scale::System system);

/// Parses "1:500", "1 : 500", "1in=40ft", "1 in = 40 ft", "1\"=40'". N must be finite and > 0.
/// Throws InputError at `where`/`key` otherwise.
Scale parse_scale(std::string_view text, const Location& where = {}, const std::string& key = {});

/// World -> paper: paper = paper_origin + (world - world_origin) * scale.mm_per_m(). World metres,
/// paper mm (bottom-left origin, y up). No rotation, no mirror.
struct Placement {
  Scale scale;
  Vec2 world_origin{0, 0};  ///< metres
  Vec2 paper_origin{0, 0};  ///< mm

  Vec2 to_paper(const Vec2& world) const {
    return paper_origin + (world - world_origin) * scale.mm_per_m();
  }
  /// A world length (m) on paper (mm).
  double to_paper(double length_m) const { return length_m * scale.mm_per_m(); }
};

/// Places `world` (metres) at `scale` with its centre at the centre of `area` (mm).
Placement place_centred(const Box& world, const Scale& scale, const PaperRect& area);

/// Whether a world box fits a page's drawable area at a scale, and what would fit instead.
struct FitReport {
  bool fits = false;
  double needed_width_mm = 0, needed_height_mm = 0;  ///< the drawing's size on paper
  double over_width_mm = 0, over_height_mm = 0;      ///< excess over the drawable area, >= 0
  /// Smallest standard paper of the same family (either orientation, the same one preferred)
  /// with the same margins that holds the drawing at this scale; nullopt if none does.
  std::optional<PageSetup> paper_that_fits;
  /// Largest standard scale (same system) at which the drawing fits this page; nullopt if none.
  std::optional<Scale> scale_that_fits;

  /// One sentence for an error message: "the drawing is 312.4 x 198 mm at 1:500 but A4 landscape
  /// leaves 277 x 190 mm (35.4 mm too wide, 8 mm too tall); use A3 landscape or 1:1000 (--fit)".
  std::string message(const Scale& scale, const PageSetup& page) const;
};

FitReport check_fit(const Box& world, const Scale& scale, const PageSetup& page);

/// The largest standard scale of `system` at which `world` fits `page`; nullopt if none.
std::optional<Scale> fit_scale(const Box& world, const PageSetup& page, Scale::System system);

}  // namespace offtrack::render

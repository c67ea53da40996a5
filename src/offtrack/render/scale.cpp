#include "offtrack/render/scale.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

namespace offtrack::render {

namespace {

/// Parses all of `text` as a number; nullopt otherwise.
std::optional<double> to_number(std::string_view text) {
  double x = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return x;
}

bool strip_prefix(std::string_view& s, std::string_view p) {
  if (!s.starts_with(p)) return false;
  s.remove_prefix(p.size());
  return true;
}

bool strip_suffix(std::string_view& s, std::string_view p) {
  if (!s.ends_with(p)) return false;
  s.remove_suffix(p.size());
  return true;
}

// Size tolerance for "fits": far below anything printable.
constexpr double fit_epsilon_mm = 1e-9;

}  // namespace

double Scale::ratio() const {
  return system == System::metric ? value : 12.0 * value;
}

std::string Scale::label() const {
  return system == System::metric ? fmt::format("1:{}", value) : fmt::format("1 in = {} ft", value);
}

const std::vector<Scale>& standard_scales(Scale::System system) {
  static const std::vector<Scale> metric = [] {
    std::vector<Scale> v;
    for (double n :
         {1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 1250, 2000, 2500, 5000, 10000})
      v.push_back(Scale::metric(n));
    return v;
  }();
  static const std::vector<Scale> us = [] {
    std::vector<Scale> v;
    for (double n : {10, 20, 30, 40, 50, 60, 100, 200, 300, 400, 500, 600, 1000})
      v.push_back(Scale::feet_per_inch(n));
    return v;
  }();
  return system == Scale::System::metric ? metric : us;
}

Scale parse_scale(std::string_view text, const Location& where, const std::string& key) {
  std::string compact;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c)))
      compact += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string_view s = compact;

  const auto fail = [&](std::string message) -> InputError {
    return InputError(where, key, std::move(message),
                      "write a metric scale as \"1:500\" or a US engineering scale as "
                      "\"1in=40ft\" (or 1\"=40')");
  };

  std::optional<Scale> scale;
  std::string_view number;
  if (strip_prefix(s, "1:")) {
    number = s;
    if (auto n = to_number(number)) scale = Scale::metric(*n);
  } else if (strip_prefix(s, "1inch=") || strip_prefix(s, "1in=") || strip_prefix(s, "1\"=")) {
    if (strip_suffix(s, "feet") || strip_suffix(s, "foot") || strip_suffix(s, "ft") ||
        strip_suffix(s, "'")) {
      number = s;
      if (auto n = to_number(number)) scale = Scale::feet_per_inch(*n);
    }
  }
  if (!scale) throw fail(fmt::format("not a scale: \"{}\"", text));
  if (!(std::isfinite(scale->value) && scale->value > 0))
    throw fail(fmt::format("scale must be positive and finite (got \"{}\")", text));
  return *scale;
}

Placement place_centred(const Box& world, const Scale& scale, const PaperRect& area) {
  Placement p;
  p.scale = scale;
  p.world_origin = world.empty ? Vec2(0, 0) : world.centre();
  p.paper_origin = Vec2(area.x + 0.5 * area.width, area.y + 0.5 * area.height);
  return p;
}

namespace {

bool fits_in(const Box& world, const Scale& scale, const PaperRect& area) {
  return world.width() * scale.mm_per_m() <= area.width + fit_epsilon_mm &&
         world.height() * scale.mm_per_m() <= area.height + fit_epsilon_mm;
}

}  // namespace

std::optional<Scale> fit_scale(const Box& world, const PageSetup& page, Scale::System system) {
  for (const Scale& s : standard_scales(system))
    if (fits_in(world, s, page.drawable())) return s;
  return std::nullopt;
}

FitReport check_fit(const Box& world, const Scale& scale, const PageSetup& page) {
  FitReport r;
  const PaperRect area = page.drawable();
  r.needed_width_mm = world.width() * scale.mm_per_m();
  r.needed_height_mm = world.height() * scale.mm_per_m();
  r.over_width_mm = std::max(0.0, r.needed_width_mm - area.width);
  r.over_height_mm = std::max(0.0, r.needed_height_mm - area.height);
  r.fits = fits_in(world, scale, area);
  if (r.fits) return r;

  const Orientation other =
      page.orientation == Orientation::portrait ? Orientation::landscape : Orientation::portrait;
  for (const Paper& p : standard_papers()) {
    if (p.family != page.paper.family) continue;
    for (Orientation o : {page.orientation, other}) {
      PageSetup candidate{p, o, page.margins};
      const PaperRect a = candidate.drawable();
      if (a.width > 0 && a.height > 0 && fits_in(world, scale, a)) {
        r.paper_that_fits = candidate;
        break;
      }
    }
    if (r.paper_that_fits) break;
  }
  r.scale_that_fits = fit_scale(world, page, scale.system);
  return r;
}

std::string FitReport::message(const Scale& scale, const PageSetup& page) const {
  const auto orient = [](Orientation o) {
    return o == Orientation::portrait ? "portrait" : "landscape";
  };
  const PaperRect a = page.drawable();
  const auto mm = [](double x) { return std::round(x * 10) / 10; };
  if (fits)
    return fmt::format("the drawing ({} x {} mm at {}) fits {} {}", mm(needed_width_mm),
                       mm(needed_height_mm), scale.label(), page.paper.name,
                       orient(page.orientation));
  std::string over;
  if (over_width_mm > 0) over = fmt::format("{} mm too wide", mm(over_width_mm));
  if (over_height_mm > 0)
    over += fmt::format("{}{} mm too tall", over.empty() ? "" : ", ", mm(over_height_mm));
  std::string out = fmt::format(
      "the drawing is {} x {} mm at {} but {} {} leaves {} x {} mm inside the margins ({})",
      mm(needed_width_mm), mm(needed_height_mm), scale.label(), page.paper.name,
      orient(page.orientation), mm(a.width), mm(a.height), over);
  std::string options;
  if (paper_that_fits)
    options = fmt::format("paper {} {}", paper_that_fits->paper.name,
                          orient(paper_that_fits->orientation));
  if (scale_that_fits)
    options +=
        fmt::format("{}scale {} (--fit)", options.empty() ? "" : " or ", scale_that_fits->label());
  if (!options.empty()) out += "; use " + options;
  return out;
}

}  // namespace offtrack::render

// The placer's ink raster. See ink_raster.hpp.
#include "offtrack/render/ink_raster.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "offtrack/render/cairo_painter.hpp"

namespace offtrack::render::detail {

namespace {

/// `in` moved by `s` cells (s > 0: towards higher columns), ORed into `out`; cells moved off
/// either end are dropped.
void or_shifted(const std::uint64_t* in, std::uint64_t* out, int words, int s) {
  if (s == 0) {
    for (int w = 0; w < words; ++w) out[w] |= in[w];
    return;
  }
  const int n = std::abs(s), q = n >> 6, r = n & 63;
  for (int w = 0; w < words; ++w) {
    // Cell c of out comes from cell c - s of in.
    const int src = s > 0 ? w - q : w + q;
    std::uint64_t v = 0;
    if (src >= 0 && src < words) v = s > 0 ? in[src] << r : in[src] >> r;
    if (r != 0) {
      const int next = s > 0 ? src - 1 : src + 1;  // the word whose bits spill over
      if (next >= 0 && next < words) v |= s > 0 ? in[next] >> (64 - r) : in[next] << (64 - r);
    }
    out[w] |= v;
  }
}

}  // namespace

InkRaster::InkRaster(int width, int height, double px_per_mm)
    : width_(std::max(width, 0)),
      height_(std::max(height, 0)),
      words_((std::max(width, 0) + 63) / 64),
      px_per_mm_(px_per_mm),
      rows_(static_cast<std::size_t>(height_)),
      blank_(static_cast<std::size_t>(words_), 0) {}

InkRaster::InkRaster(const InkRaster& other)
    : width_(other.width_),
      height_(other.height_),
      words_(other.words_),
      px_per_mm_(other.px_per_mm_),
      rows_(other.rows_.size()),
      blank_(other.blank_) {
  for (std::size_t y = 0; y < rows_.size(); ++y)
    if (other.rows_[y]) {
      rows_[y] = std::make_unique<std::uint64_t[]>(static_cast<std::size_t>(words_));
      std::copy_n(other.rows_[y].get(), words_, rows_[y].get());
    }
}

InkRaster& InkRaster::operator=(const InkRaster& other) {
  if (this != &other) *this = InkRaster(other);
  return *this;
}

std::uint64_t* InkRaster::row(int y) {
  Row& r = rows_[static_cast<std::size_t>(y)];
  if (!r) r = std::make_unique<std::uint64_t[]>(static_cast<std::size_t>(words_));  // zeroed
  return r.get();
}

void InkRaster::clear() {
  for (Row& r : rows_) r.reset();
}

int InkRaster::rows_stored() const {
  return static_cast<int>(
      std::count_if(rows_.begin(), rows_.end(), [](const Row& r) { return r != nullptr; }));
}

void InkRaster::trim(std::uint64_t* r) const {
  if (words_ > 0 && (width_ & 63) != 0) r[words_ - 1] &= (std::uint64_t{1} << (width_ & 63)) - 1;
}

void InkRaster::dilate(double radius_px) {
  const int reach = static_cast<int>(std::ceil(radius_px));
  if (!(reach >= 0) || width_ == 0) return;
  // half[dy + reach]: the largest dx with dx^2 + dy^2 <= r^2 (+1e-9 for a radius of whole
  // cells), or -1 when the disc misses row dy.
  std::vector<int> half(static_cast<std::size_t>(2 * reach + 1), -1);
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = 0; dx <= reach; ++dx)
      if (dx * dx + dy * dy <= radius_px * radius_px + 1e-9) half[dy + reach] = dx;
  // Each row widened once per run half-width (a few distinct ones), then stacked.
  std::vector<int> widths;
  for (const int hw : half)
    if (hw >= 0 && std::find(widths.begin(), widths.end(), hw) == widths.end())
      widths.push_back(hw);
  const auto width_index = [&](int hw) {
    return static_cast<std::size_t>(std::find(widths.begin(), widths.end(), hw) - widths.begin());
  };
  // In place, a row at a time: output row v takes the input rows v - reach .. v + reach, so the
  // widened input rows of that window are kept in a ring (slot y mod span), each made before its
  // row is overwritten (row v + reach is made at step v, and overwritten at step v + reach).
  const int span = 2 * reach + 1;
  const std::size_t words = static_cast<std::size_t>(words_);
  std::vector<std::uint64_t> ring(widths.size() * static_cast<std::size_t>(span) * words, 0);
  std::vector<char> ring_blank(static_cast<std::size_t>(span), 1);
  const auto slot = [&](std::size_t i, int y) {
    return ring.data() +
           (i * static_cast<std::size_t>(span) + static_cast<std::size_t>(y % span)) * words;
  };
  const auto widen = [&](int y) {
    const bool blank = !rows_[static_cast<std::size_t>(y)];
    ring_blank[static_cast<std::size_t>(y % span)] = blank ? 1 : 0;
    if (blank) return;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      std::uint64_t* o = slot(i, y);
      std::fill(o, o + words, 0);
      for (int s = -widths[i]; s <= widths[i]; ++s) or_shifted(row(y), o, words_, s);
      trim(o);
    }
  };
  for (int y = 0; y < std::min(reach, height_); ++y) widen(y);
  std::vector<std::uint64_t> out(words, 0);
  for (int v = 0; v < height_; ++v) {
    if (v + reach < height_) widen(v + reach);
    std::fill(out.begin(), out.end(), 0);
    bool inked = false;
    for (int dy = -reach; dy <= reach; ++dy) {
      const int y = v - dy, hw = half[static_cast<std::size_t>(dy + reach)];
      if (hw < 0 || y < 0 || y >= height_ || ring_blank[static_cast<std::size_t>(y % span)])
        continue;
      const std::uint64_t* in = slot(width_index(hw), y);
      for (std::size_t w = 0; w < words; ++w) out[w] |= in[w];
      inked = true;
    }
    Row& r = rows_[static_cast<std::size_t>(v)];
    if (!inked) {
      r.reset();
      continue;
    }
    std::copy(out.begin(), out.end(), row(v));
  }
}

void InkRaster::or_row(int y, const std::vector<std::uint64_t>& columns) {
  std::uint64_t* r = row(y);
  for (int w = 0; w < words_; ++w) r[w] |= columns[w];
  trim(r);
}

void InkRaster::fill_row(int y) {
  std::uint64_t* r = row(y);
  std::fill(r, r + words_, ~std::uint64_t{0});
  trim(r);
}

bool InkRaster::any(int x0, int y0, int x1, int y1) const {
  const int w0 = x0 >> 6, w1 = x1 >> 6;
  const std::uint64_t first = ~std::uint64_t{0} << (x0 & 63);
  const std::uint64_t last =
      (x1 & 63) == 63 ? ~std::uint64_t{0} : (std::uint64_t{1} << ((x1 & 63) + 1)) - 1;
  for (int y = y0; y <= y1; ++y) {
    if (!rows_[static_cast<std::size_t>(y)]) continue;  // blank
    const std::uint64_t* r = row(y);
    if (w0 == w1) {
      if (r[w0] & first & last) return true;
      continue;
    }
    if ((r[w0] & first) || (r[w1] & last)) return true;
    for (int w = w0 + 1; w < w1; ++w)
      if (r[w]) return true;
  }
  return false;
}

InkRaster rasterize_ink(const std::vector<LaidLayer>& layers, const Style& style,
                        const PageSetup& page, const Placement& placement, double px_per_mm,
                        double dark_below, int band_rows) {
  const double w = page.width_mm(), h = page.height_mm();
  InkRaster r(static_cast<int>(std::ceil(w * px_per_mm)),
              static_cast<int>(std::ceil(h * px_per_mm)), px_per_mm);
  if (r.width() == 0 || r.height() == 0) return r;
  const int band = std::clamp(band_rows, 1, r.height());
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, r.width(), band));
  check(cairo_surface_status(surface.get()), "image surface");
  // The whole page's extents in user space, as Cairo reports a page-sized surface's clip (the
  // inverse scale applied to its size in pixels): far arcs are judged against the page, whatever
  // band is drawn.
  const double inverse = 1 / px_per_mm;
  const UserBox view{0, 0, r.width() * inverse, r.height() * inverse};
  const FontOptions fo = font_options();
  const double limit = dark_below * 255.0;
  const auto luminance = [](std::uint32_t px) {
    return 0.299 * ((px >> 16) & 0xff) + 0.587 * ((px >> 8) & 0xff) + 0.114 * (px & 0xff);
  };
  // Most of the page is white paper: skipped without the arithmetic when white is not dark.
  const bool white_is_clear = !(luminance(0xffffff) < limit);
  for (int y0 = 0; y0 < r.height(); y0 += band) {
    {
      Context cr(cairo_create(surface.get()));
      check(cairo_status(cr.get()), "context");
      cairo_set_source_rgb(cr.get(), 1, 1, 1);
      cairo_paint(cr.get());
      // Device pixel (x, y - y0) is the page's (x, y): a shift by whole pixels, so every band
      // is drawn exactly as that part of a page-sized surface would be.
      cairo_translate(cr.get(), 0, -y0);
      cairo_scale(cr.get(), px_per_mm, px_per_mm);
      cairo_set_font_options(cr.get(), fo.get());
      paint_layers(cr.get(), layers, style, h, placement, Paint::ink, view);
      check(cairo_status(cr.get()), "drawing");
    }
    cairo_surface_flush(surface.get());
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    const int rows = std::min(band, r.height() - y0);
    constexpr std::uint64_t kWhitePair = 0x00ffffff00ffffffull;  // RGB24: top bytes unused
    for (int y = 0; y < rows; ++y) {
      const unsigned char* line = data + static_cast<std::ptrdiff_t>(y) * stride;
      for (int x = 0; x < r.width(); ++x) {
        if (white_is_clear && x + 1 < r.width()) {  // two pixels of white paper at once
          std::uint64_t pair;
          std::memcpy(&pair, line + 4 * x, 8);
          if ((pair & kWhitePair) == kWhitePair) {
            ++x;
            continue;
          }
        }
        std::uint32_t px;
        std::memcpy(&px, line + 4 * x, 4);
        px &= 0xffffff;
        if (px == 0xffffff && white_is_clear) continue;
        if (luminance(px) < limit) r.set(x, y0 + y);
      }
    }
  }
  return r;
}

}  // namespace offtrack::render::detail

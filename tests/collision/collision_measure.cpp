// The label-collision measure of issue 7, as a command for the tests:
//
//   collision_measure LABELS.png OTHERS.png [--max-percent P] [--dpi D] [--radius-mm R]
//                     [--region X0,Y0,X1,Y1]
//
// LABELS.png is the sheet rendered with only the layer `labels` (`--layers labels`), OTHERS.png
// the same sheet with every other layer (`--hide labels`), both at the same size and DPI (default
// 200). A pixel is DARK when, composited over white, its luminance (Rec. 601 weights) is below
// 50 % grey. The measure is the percentage of the label image's dark pixels that lie within
// R mm (default 0.25 mm, centre to centre) of a dark pixel of the other image. Prints
// "collision P.PPP % (N of M label pixels)" and exits 0 if it is at most P (default 1), 1 if
// more, 2 on bad input. --region (mm from the top-left corner) counts label pixels inside it only.
//
// Exact on the pixel grid: each label pixel is tested against every pixel whose centre lies
// within R of its centre (at 200 dpi, 0.25 mm = 1.97 px: the 3 x 3 block around it).
//
// The PNGs are read row by row with libpng, with the transforms and the premultiplication of
// Cairo's own reader (cairo_image_surface_create_from_png, cairo-png.c), so a pixel's colour is
// what it would be in a Cairo image surface; only the dark/not-dark mask is kept (one byte a
// pixel instead of Cairo's four, and no copy of the whole image: a 200-dpi ANSI C sheet is
// 15 Mpx). Interlaced PNGs (which Cairo never writes) are refused.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Mask {
  int width = 0, height = 0;
  std::vector<unsigned char> dark;
};

/// Cairo's premultiplication of an 8-bit channel by alpha (cairo-png.c, multiply_alpha): the
/// rounded c * a / 255.
int premultiply(int alpha, int colour) {
  const int t = alpha * colour + 0x80;
  return (t + (t >> 8)) >> 8;
}

/// libpng reports errors through longjmp; the message is printed here.
void png_failed(png_structp png, png_const_charp message) {
  std::fprintf(stderr, "collision_measure: %s\n", message);
  png_longjmp(png, 1);
}

bool load(const char* path, Mask& m) {
  std::FILE* file = std::fopen(path, "rb");
  if (file == nullptr) {
    std::fprintf(stderr, "collision_measure: cannot read PNG '%s'\n", path);
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_failed, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<unsigned char> row;
  // Volatile: read after the longjmp of a libpng error.
  volatile bool ok = false;
  if (info != nullptr && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file);
    png_read_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    const int type = png_get_color_type(png, info);
    const int depth = png_get_bit_depth(png, info);
    if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE)
      png_error(png, "interlaced PNGs are not read (Cairo writes none)");
    if (width > 100000 || height > 100000) png_error(png, "image over 100000 px a side");
    // Cairo's transforms: palette and low-bit grey expanded, tRNS to alpha, 16 bits to 8, grey
    // to RGB, and an opaque alpha for RGB: every row is then R, G, B, A bytes.
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_strip_16(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != 4 * static_cast<std::size_t>(width))
      png_error(png, "unexpected row layout");
    m.width = static_cast<int>(width);
    m.height = static_cast<int>(height);
    m.dark.assign(static_cast<std::size_t>(width) * height, 0);
    row.resize(4 * static_cast<std::size_t>(width));
    for (png_uint_32 y = 0; y < height; ++y) {
      png_read_row(png, row.data(), nullptr);
      unsigned char* dark = m.dark.data() + static_cast<std::size_t>(y) * width;
      for (png_uint_32 x = 0; x < width; ++x) {
        const unsigned char* px = row.data() + 4 * x;
        const int a = px[3];
        // Premultiplied as in a Cairo surface (a transparent pixel is 0), then over white:
        // c + (255 - a).
        double r = 255, g = 255, b = 255;
        if (a != 0) {
          r = (a == 0xff ? px[0] : premultiply(a, px[0])) + (255.0 - a);
          g = (a == 0xff ? px[1] : premultiply(a, px[1])) + (255.0 - a);
          b = (a == 0xff ? px[2] : premultiply(a, px[2])) + (255.0 - a);
        }
        const double luminance = 0.299 * r + 0.587 * g + 0.114 * b;
        dark[x] = luminance < 127.5 ? 1 : 0;
      }
    }
    ok = true;
  }
  if (!ok) std::fprintf(stderr, "collision_measure: cannot read PNG '%s'\n", path);
  png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr);
  std::fclose(file);
  return ok;
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "collision_measure: %s\nusage: collision_measure LABELS.png OTHERS.png "
               "[--max-percent P] [--dpi D] [--radius-mm R] [--region X0,Y0,X1,Y1]\n",
               why);
  std::exit(2);
}

double number(const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < 0) usage("bad number");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) usage("two PNG files are required");
  double max_percent = 1, dpi = 200, radius_mm = 0.25;
  double region[4] = {0, 0, 1e9, 1e9};
  for (int i = 3; i < argc; ++i) {
    const std::string opt = argv[i];
    if (i + 1 >= argc) usage("option without a value");
    if (opt == "--max-percent") {
      max_percent = number(argv[++i]);
    } else if (opt == "--dpi") {
      dpi = number(argv[++i]);
    } else if (opt == "--radius-mm") {
      radius_mm = number(argv[++i]);
    } else if (opt == "--region") {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf,%lf", &region[0], &region[1], &region[2],
                      &region[3]) != 4)
        usage("--region takes X0,Y0,X1,Y1 (mm)");
    } else {
      usage("unknown option");
    }
  }
  Mask labels, others;
  if (!load(argv[1], labels) || !load(argv[2], others)) return 2;
  if (labels.width != others.width || labels.height != others.height)
    usage("the two PNGs differ in size");
  const double px_per_mm = dpi / 25.4;
  const double r_px = radius_mm * px_per_mm;
  const int reach = static_cast<int>(std::floor(r_px));
  std::vector<std::pair<int, int>> disc;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (dx * dx + dy * dy <= r_px * r_px) disc.emplace_back(dx, dy);
  // Clamped in double before the conversion (the default region is unbounded).
  const auto cell = [&](double mm, int limit, bool up) {
    const double c = up ? std::ceil(mm * px_per_mm) : std::floor(mm * px_per_mm);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(limit)));
  };
  const int x0 = cell(region[0], labels.width, false), y0 = cell(region[1], labels.height, false);
  const int x1 = cell(region[2], labels.width, true), y1 = cell(region[3], labels.height, true);
  long total = 0, touching = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      if (!labels.dark[static_cast<std::size_t>(y) * labels.width + x]) continue;
      ++total;
      for (const auto& [dx, dy] : disc) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= others.width || v >= others.height) continue;
        if (others.dark[static_cast<std::size_t>(v) * others.width + u]) {
          ++touching;
          break;
        }
      }
    }
  const double percent = total ? 100.0 * touching / total : 0.0;
  std::printf("collision %.3f %% (%ld of %ld label pixels)\n", percent, touching, total);
  return percent <= max_percent ? 0 : 1;
}

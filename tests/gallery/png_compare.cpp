// Compares a rendered PNG with the committed gallery PNG, with a pixel tolerance, so that a Cairo,
// pixman or FreeType upgrade that moves anti-aliasing by a shade does not fail the suite while a
// changed drawing does:
//
//   png_compare EXPECTED.png ACTUAL.png [--diff DIFF.png] [--max-percent P] [--threshold T]
//
// Both images must have the same size. Each pixel is composited over white; it DIFFERS when any
// of its R, G, B channels differs by more than T (default 48 of 255: a shade of anti-aliasing is
// below it, a line, a glyph or a fill that moved or changed is above it). The images match when
// at most P percent (default 0.05 %) of the pixels differ. Prints "differ N of M pixels (P %),
// largest channel difference D" and exits 0 on a match, 1 on a mismatch (writing DIFF.png: the
// expected image faded to 20 % with the differing pixels in red), 2 on bad input.
#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< over white, 3 bytes a pixel, rows top to bottom
};

bool load(const char* path, Image& image) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    std::fprintf(stderr, "png_compare: cannot read PNG '%s'\n", path);
    cairo_surface_destroy(s);
    return false;
  }
  cairo_surface_flush(s);
  image.width = cairo_image_surface_get_width(s);
  image.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
      // Cairo's ARGB32 is premultiplied: over white, c + (255 - a).
      const int a = format == CAIRO_FORMAT_RGB24 ? 255 : static_cast<int>(px >> 24);
      std::uint8_t* out = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
      for (int c = 0; c < 3; ++c) {
        const int value = static_cast<int>((px >> (16 - 8 * c)) & 0xff);
        out[c] = static_cast<std::uint8_t>(std::min(255, value + 255 - a));
      }
    }
  }
  cairo_surface_destroy(s);
  return true;
}

bool write_diff(const char* path, const Image& expected, const std::vector<bool>& differs) {
  cairo_surface_t* s =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, expected.width, expected.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * expected.width + x;
      std::uint32_t px = 0xffff0000u;  // red
      if (!differs[i]) {
        const std::uint8_t* c = &expected.rgb[i * 3];
        const auto fade = [](std::uint8_t v) { return static_cast<std::uint32_t>(204 + v / 5); };
        px = 0xff000000u | fade(c[0]) << 16 | fade(c[1]) << 8 | fade(c[2]);
      }
      std::memcpy(data + static_cast<std::size_t>(y) * stride + 4 * x, &px, 4);
    }
  }
  cairo_surface_mark_dirty(s);
  const bool ok = cairo_surface_write_to_png(s, path) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(s);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: png_compare EXPECTED.png ACTUAL.png [--diff DIFF.png] [--max-percent P] "
                 "[--threshold T]\n");
    return 2;
  }
  const char* diff_path = nullptr;
  double max_percent = 0.05;
  int threshold = 48;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--diff") {
      diff_path = argv[i + 1];
    } else if (key == "--max-percent") {
      max_percent = std::atof(argv[i + 1]);
    } else if (key == "--threshold") {
      threshold = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "png_compare: unknown option '%s'\n", argv[i]);
      return 2;
    }
  }
  Image expected, actual;
  if (!load(argv[1], expected) || !load(argv[2], actual)) return 2;
  if (expected.width != actual.width || expected.height != actual.height) {
    std::printf("size differs: expected %d x %d, got %d x %d pixels\n", expected.width,
                expected.height, actual.width, actual.height);
    return 1;
  }
  const std::size_t n = static_cast<std::size_t>(expected.width) * expected.height;
  std::vector<bool> differs(n, false);
  std::size_t count = 0;
  int largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(expected.rgb[i * 3 + c] - actual.rgb[i * 3 + c]));
    largest = std::max(largest, d);
    if (d > threshold) {
      differs[i] = true;
      ++count;
    }
  }
  const double percent = n ? 100.0 * static_cast<double>(count) / static_cast<double>(n) : 0.0;
  std::printf("differ %zu of %zu pixels (%.4f %%), largest channel difference %d\n", count, n,
              percent, largest);
  if (percent <= max_percent) return 0;
  if (diff_path && !write_diff(diff_path, expected, differs)) {
    std::fprintf(stderr, "png_compare: cannot write '%s'\n", diff_path);
  }
  return 1;
}

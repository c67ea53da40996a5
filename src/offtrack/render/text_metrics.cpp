// FreeType metrics of the DejaVu faces. See text_metrics.hpp.
#include "offtrack/render/text_metrics.hpp"

#include "offtrack/render/math_text.hpp"

#include <fmt/format.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace offtrack::render {

namespace {

class Faces {
 public:
  Faces() {
    if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("FreeType: cannot initialise");
    for (FontFace f : {FontFace::regular, FontFace::bold, FontFace::mono, FontFace::serif,
                       FontFace::serif_italic}) {
      const std::string path = fmt::format("{}/{}", OFFTRACK_FONT_DIR, font_file(f));
      FT_Face face = nullptr;
      if (FT_New_Face(library_, path.c_str(), 0, &face) != 0)
        throw std::runtime_error(fmt::format(
            "cannot load font {} (install fonts-dejavu-core and fonts-dejavu-extra)", path));
      faces_[static_cast<std::size_t>(f)] = face;
    }
  }
  ~Faces() {
    for (FT_Face f : faces_)
      if (f) FT_Done_Face(f);
    FT_Done_FreeType(library_);
  }
  Faces(const Faces&) = delete;
  Faces& operator=(const Faces&) = delete;

  FT_Face face(FontFace f) const { return faces_[static_cast<std::size_t>(f)]; }
  std::mutex& mutex() { return mutex_; }

 private:
  FT_Library library_ = nullptr;
  std::array<FT_Face, 5> faces_{};
  std::mutex mutex_;
};

Faces& faces() {
  static Faces f;
  return f;
}

}  // namespace

const char* font_file(FontFace face) {
  switch (face) {
    case FontFace::bold:
      return "DejaVuSans-Bold.ttf";
    case FontFace::mono:
      return "DejaVuSansMono.ttf";
    case FontFace::serif:
      return "DejaVuSerif.ttf";
    case FontFace::serif_italic:
      return "DejaVuSerif-Italic.ttf";
    case FontFace::regular:
      break;
  }
  return "DejaVuSans.ttf";
}

namespace {

/// Shapes `cps` in `which` at `size_mm` from pen position `pen`, baseline `dy`, appending to
/// `line`; returns the pen after the last glyph. The caller holds the faces' mutex.
double shape_run(FT_Face face, FontFace which, const std::vector<char32_t>& cps, double size_mm,
                 double pen, double dy, ShapedLine& line) {
  const double k = size_mm / face->units_per_EM;
  const bool kerning = FT_HAS_KERNING(face);
  FT_UInt previous = 0;
  for (char32_t cp : cps) {
    const FT_UInt index = FT_Get_Char_Index(face, cp);
    if (kerning && previous && index) {
      FT_Vector delta{};
      if (FT_Get_Kerning(face, previous, index, FT_KERNING_UNSCALED, &delta) == 0)
        pen += delta.x * k;
    }
    ShapedGlyph g;
    g.index = index;
    g.x = pen;
    g.font = which;
    g.size_mm = size_mm;
    g.dy = dy;
    g.cp = cp;
    if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) == 0) {
      const FT_Glyph_Metrics& m = face->glyph->metrics;
      if (m.width > 0 && m.height > 0) {
        g.ink_x0 = pen + m.horiBearingX * k;
        g.ink_x1 = g.ink_x0 + m.width * k;
        g.ink_y1 = dy + m.horiBearingY * k;
        g.ink_y0 = g.ink_y1 - m.height * k;
      }
      pen += m.horiAdvance * k;
    }
    line.glyphs.push_back(g);
    previous = index;
  }
  return pen;
}

}  // namespace

ShapedLine shape_line(FontFace which, const std::string& utf8, double size_mm) {
  Faces& all = faces();
  const std::lock_guard<std::mutex> lock(all.mutex());
  ShapedLine line;
  line.advance = shape_run(all.face(which), which, decode_utf8(utf8), size_mm, 0, 0, line);
  return line;
}

ShapedLine shape_markup(FontFace which, const std::string& utf8, double size_mm) {
  if (!has_markup(utf8)) return shape_line(which, utf8, size_mm);
  const std::vector<MarkupChar> chars = parse_markup(utf8);
  Faces& all = faces();
  const std::lock_guard<std::mutex> lock(all.mutex());
  // The face of each character: the text face, or a math face that has the glyph (else Sans).
  auto face_of = [&](const MarkupChar& c) {
    if (c.cls == MathClass::text) return which;
    const FontFace f = c.cls == MathClass::italic ? FontFace::serif_italic : FontFace::serif;
    if (FT_Get_Char_Index(all.face(f), c.cp) != 0) return f;
    return FontFace::regular;
  };
  ShapedLine line;
  double pen = 0;
  bool after_italic = false;  // the last glyph set was italic at the base of this level
  double overhang = 0;        // its ink beyond its advance, mm
  for (std::size_t i = 0; i < chars.size();) {
    // One run: consecutive characters in the same face, size and shift.
    const FontFace f = face_of(chars[i]);
    std::size_t j = i + 1;
    while (j < chars.size() && !chars[j].script_start && face_of(chars[j]) == f &&
           chars[j].scale == chars[i].scale && chars[j].shift == chars[i].shift)
      ++j;
    std::vector<char32_t> cps;
    for (std::size_t k = i; k < j; ++k) cps.push_back(chars[k].cp);
    const bool italic = f == FontFace::serif_italic;
    const bool subscript = chars[i].script_start && !chars[i].superscript;
    if (after_italic && !italic && !subscript) pen += overhang;
    const std::size_t first = line.glyphs.size();
    // Scripts never below kMinScriptPt (the print minimum), nor above their line's size.
    const double size =
        chars[i].scale == 1.0
            ? size_mm
            : std::max(size_mm * chars[i].scale, std::min(size_mm, kMinScriptPt * 25.4 / 72.0));
    pen = shape_run(all.face(f), f, cps, size, pen, chars[i].shift * size_mm, line);
    after_italic = italic;
    overhang = 0;
    if (italic && line.glyphs.size() > first) {
      const ShapedGlyph& last = line.glyphs.back();
      if (last.ink_x1 > last.ink_x0) overhang = std::max(0.0, last.ink_x1 - pen);
    }
    i = j;
  }
  line.advance = std::max(pen, pen + overhang);
  return line;
}

FaceMetrics face_metrics(FontFace which, double size_mm) {
  Faces& all = faces();
  const std::lock_guard<std::mutex> lock(all.mutex());
  FT_Face face = all.face(which);
  const double k = size_mm / face->units_per_EM;
  FaceMetrics m;
  m.ascent = face->ascender * k;
  m.descent = -face->descender * k;
  const FT_UInt h = FT_Get_Char_Index(face, 'H');
  if (h && FT_Load_Glyph(face, h, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) == 0)
    m.cap_height = face->glyph->metrics.horiBearingY * k;
  return m;
}

}  // namespace offtrack::render

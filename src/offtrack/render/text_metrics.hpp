// Real font metrics for the layout stage: the DejaVu faces the Cairo backend draws with, read by
// FreeType from the same files, so what is measured is what is printed.
//
// Units: every length is in mm at the requested size (the em), y up from the baseline. Metrics are
// read unscaled (FT_LOAD_NO_SCALE: font units / units_per_EM, no hinting), so they are exact and
// independent of the output resolution; advances include the font's pair kerning ('kern' table,
// when the face has one). Characters the face lacks map to glyph 0 (.notdef), as in Cairo.
//
// Thread safety: the faces are shared; every call takes an internal mutex.
#pragma once

#include <string>
#include <vector>

#include "offtrack/render/style.hpp"

namespace offtrack::render {

/// One glyph of a shaped line: its index in the face, its pen position along the baseline and
/// the box of its ink, all in mm relative to the line's origin (y up). A blank glyph (space) has
/// an empty ink box (x0 >= x1).
struct ShapedGlyph {
  unsigned index = 0;
  double x = 0;  ///< pen position of the glyph origin
  double ink_x0 = 0, ink_y0 = 0, ink_x1 = 0, ink_y1 = 0;
  FontFace font = FontFace::regular;  ///< the face the glyph index belongs to
  double size_mm = 0;                 ///< its em (smaller in sub/superscripts)
  double dy = 0;                      ///< its baseline above the line's baseline, mm
  char32_t cp = 0;                    ///< the character it sets
};

struct ShapedLine {
  std::vector<ShapedGlyph> glyphs;
  double advance = 0;  ///< pen position after the last glyph (the line's width for alignment)
};

/// Vertical metrics of a face, mm at the given size, positive numbers.
struct FaceMetrics {
  double cap_height = 0;  ///< top of "H" above the baseline
  double ascent = 0;      ///< the face's ascender
  double descent = 0;     ///< the face's descender (below the baseline)
};

/// Lays out one line of UTF-8 text (no newlines) at `size_mm` (the em) in `face`.
ShapedLine shape_line(FontFace face, const std::string& utf8, double size_mm);

/// Lays out one line of marked-up text (math_text.hpp): the text outside `$` in `face`, the
/// mathematics in DejaVu Serif (Italic for letters), scripts smaller and shifted; every glyph's
/// advance and ink box is the face's own at its size and shift, so the ink boxes are exact. A
/// character a math face lacks is set in DejaVu Sans (e.g. script capitals), one the text face
/// lacks stays .notdef (as in shape_line). Italic correction: after an italic glyph whose ink
/// overhangs its advance, an upright glyph or a superscript starts past the overhang (subscripts
/// tuck in, as in print). Without markup the result equals shape_line(face, utf8, size_mm).
ShapedLine shape_markup(FontFace face, const std::string& utf8, double size_mm);

FaceMetrics face_metrics(FontFace face, double size_mm);

/// The font file of `face` (in the DejaVu directory), e.g. "DejaVuSans.ttf".
const char* font_file(FontFace face);

}  // namespace offtrack::render

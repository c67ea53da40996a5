// The math markup (render/math_text.hpp): the parser's classes, scales and shifts, the plain form
// for DXF, and the metrics of shape_markup against the faces' own glyph metrics (the ink boxes
// the placer uses must be exact).
#include <catch2/catch.hpp>

#include <string>
#include <variant>
#include <vector>

#include "offtrack/render/layout.hpp"
#include "offtrack/render/math_text.hpp"
#include "offtrack/render/plot.hpp"
#include "offtrack/render/text_metrics.hpp"

using namespace offtrack::render;

namespace {

std::u32string cps(const std::vector<MarkupChar>& v) {
  std::u32string s;
  for (const auto& c : v) s += c.cp;
  return s;
}

}  // namespace

TEST_CASE("render.math_text.plain_text_passes_through") {
  for (const char* s : {"START 90°", "a $ b", "", "x_y outside math", "A₀ ≡ O"}) {
    CHECK(plain_text(s) == s);
    CHECK_FALSE(has_markup(s));
    for (const MarkupChar& c : parse_markup(s)) {
      CHECK(c.cls == MathClass::text);
      CHECK(c.scale == 1.0);
      CHECK(c.shift == 0.0);
    }
  }
  CHECK(cps(parse_markup("a $ b")) == U"a $ b");  // a lone dollar is literal
}

TEST_CASE("render.math_text.classes") {
  const auto v = parse_markup("path $r_A = 2(x-1)'$ m");
  CHECK(cps(v) == U"path rA = 2(x\u22121)\u2032 m");
  REQUIRE(v.size() == 19);
  CHECK(v[0].cls == MathClass::text);      // p
  CHECK(v[5].cls == MathClass::italic);    // r
  CHECK(v[6].cls == MathClass::italic);    // A (subscript)
  CHECK(v[8].cls == MathClass::upright);   // =
  CHECK(v[10].cls == MathClass::upright);  // 2
  CHECK(v[11].cls == MathClass::upright);  // (
  CHECK(v[12].cls == MathClass::italic);   // x
  CHECK(v[13].cls == MathClass::upright);  // minus
  CHECK(v[17].cls == MathClass::text);     // space after the math
  CHECK(v[18].cls == MathClass::text);     // m
  // Greek letters are variables too.
  const auto g = parse_markup("$\u03c1_T$");
  REQUIRE(g.size() == 2);
  CHECK(g[0].cls == MathClass::italic);
  CHECK(g[1].cls == MathClass::italic);
  // \mathrm: a name inside mathematics.
  const auto r = parse_markup("$s_{\\mathrm{max}}$");
  REQUIRE(r.size() == 4);
  CHECK(r[0].cls == MathClass::italic);
  for (int i = 1; i < 4; ++i) CHECK(r[i].cls == MathClass::upright);
}

TEST_CASE("render.math_text.scripts") {
  const auto v = parse_markup("$x_{ab}^2y$");
  REQUIRE(v.size() == 5);
  CHECK(v[0].scale == 1.0);
  CHECK(v[1].scale == Approx(kScriptScale));
  CHECK(v[1].shift == Approx(-kSubShiftEm));
  CHECK(v[1].script_start);
  CHECK_FALSE(v[2].script_start);
  CHECK(v[2].shift == Approx(-kSubShiftEm));
  CHECK(v[3].shift == Approx(kSupShiftEm));
  CHECK(v[3].superscript);
  CHECK(v[3].script_start);
  CHECK(v[4].scale == 1.0);
  CHECK(v[4].shift == 0.0);
  // Nested: a subscript of a subscript is smaller and lower still.
  const auto n = parse_markup("$a_{b_c}$");
  REQUIRE(n.size() == 3);
  CHECK(n[2].scale == Approx(kScriptScale * kScriptScale));
  CHECK(n[2].shift == Approx(-kSubShiftEm - kSubShiftEm * kScriptScale));
  // An unclosed group or a script at the end is literal.
  CHECK(cps(parse_markup("$x_$")) == U"x_");
  CHECK(cps(parse_markup("$x_{ab$")) == U"xab");
}

TEST_CASE("render.math_text.escapes_and_plain_form") {
  CHECK(cps(parse_markup("costs \\$5")) == U"costs $5");
  CHECK(plain_text("costs \\$5") == "costs $5");
  CHECK(plain_text("$r_A$") == "r_A");
  CHECK(plain_text("circle $r_A$ [m]") == "circle r_A [m]");
  CHECK(plain_text("$s_{max}$") == "s_max");
  CHECK(plain_text("$x^{n+1}$") == "x^(n+1)");
  CHECK(plain_text("$\u03c1_T$ [m]") == "\u03c1_T [m]");
  CHECK(plain_text("$a-b$") == "a\u2212b");
  CHECK(plain_text("$\\$$") == "$");
  CHECK(plain_text("$Y_{\\mathrm{min}}$ ($W = 0$)") == "Y_min (W = 0)");
}

TEST_CASE("render.math_text.metrics_are_the_faces_own") {
  const double em = 4.0;  // mm (11.3 pt: its scripts, 7.9 pt, are above the 6 pt floor)
  // Without markup: exactly shape_line.
  const ShapedLine a = shape_markup(FontFace::regular, "B\u2080 (A)", em);
  const ShapedLine b = shape_line(FontFace::regular, "B\u2080 (A)", em);
  REQUIRE(a.glyphs.size() == b.glyphs.size());
  CHECK(a.advance == b.advance);
  for (std::size_t i = 0; i < a.glyphs.size(); ++i) {
    CHECK(a.glyphs[i].index == b.glyphs[i].index);
    CHECK(a.glyphs[i].x == b.glyphs[i].x);
    CHECK(a.glyphs[i].ink_y1 == b.glyphs[i].ink_y1);
  }
  // "l $r_A$": the sans l, then r in serif italic at the em, A in serif italic at 70 % lowered.
  const ShapedLine m = shape_markup(FontFace::regular, "l $r_A$", em);
  REQUIRE(m.glyphs.size() == 4);
  const ShapedLine l = shape_line(FontFace::regular, "l ", em);
  const ShapedLine r = shape_line(FontFace::serif_italic, "r", em);
  const ShapedLine sub = shape_line(FontFace::serif_italic, "A", kScriptScale * em);
  CHECK(m.glyphs[0].font == FontFace::regular);
  CHECK(m.glyphs[2].font == FontFace::serif_italic);
  CHECK(m.glyphs[2].index == r.glyphs[0].index);
  CHECK(m.glyphs[2].x == Approx(l.advance));
  CHECK(m.glyphs[2].size_mm == em);
  CHECK(m.glyphs[2].ink_x1 - m.glyphs[2].ink_x0 == Approx(r.glyphs[0].ink_x1 - r.glyphs[0].ink_x0));
  // The subscript: its own glyph at 70 %, its baseline kSubShiftEm below, ink shifted with it,
  // starting at r's advance (subscripts take no italic correction).
  const ShapedGlyph& s = m.glyphs[3];
  CHECK(s.font == FontFace::serif_italic);
  CHECK(s.size_mm == Approx(kScriptScale * em));
  CHECK(s.dy == Approx(-kSubShiftEm * em));
  CHECK(s.x == Approx(l.advance + r.advance));
  CHECK(s.ink_y1 == Approx(sub.glyphs[0].ink_y1 - kSubShiftEm * em));
  CHECK(s.ink_y0 == Approx(sub.glyphs[0].ink_y0 - kSubShiftEm * em));
  CHECK(s.ink_x1 - s.ink_x0 == Approx(sub.glyphs[0].ink_x1 - sub.glyphs[0].ink_x0));
  CHECK(m.advance >= s.x + sub.advance - 1e-12);
  // Digits and signs upright serif; a superscript after an italic letter clears its overhang.
  const ShapedLine f = shape_markup(FontFace::regular, "$f^2$", em);
  REQUIRE(f.glyphs.size() == 2);
  CHECK(f.glyphs[1].font == FontFace::serif);
  CHECK(f.glyphs[1].x >= f.glyphs[0].ink_x1 - 1e-12);
  CHECK(f.glyphs[1].dy == Approx(kSupShiftEm * em));
  // The print floor: a 7 pt label's subscript is 6 pt, not 4.9 pt; a 5 pt one's stays 5 pt.
  const double pt = 25.4 / 72;
  CHECK(shape_markup(FontFace::regular, "$r_A$", 7 * pt).glyphs[1].size_mm ==
        Approx(kMinScriptPt * pt));
  CHECK(shape_markup(FontFace::regular, "$r_A$", 5 * pt).glyphs[1].size_mm == Approx(5 * pt));
  // "l" (a letter, italic serif) and "I" differ: different glyphs and widths.
  const ShapedLine li = shape_markup(FontFace::regular, "$l$ $I$", em);
  REQUIRE(li.glyphs.size() == 3);
  CHECK(li.glyphs[0].index != li.glyphs[2].index);
}

TEST_CASE("render.math_text.laid_run_carries_the_plain_form") {
  // The layout stage's glyph run of a marked-up label: one run, glyphs from the sans and the
  // serif italic, and the plain form that the DXF backend writes as its TEXT.
  PlotOptions o;
  Plot plot(o);
  plot.view(0, 1, 0, 1);
  plot.label({0.5, 0.5}, "circle $r_A$ [m]");
  const Figure f = plot.finish();
  const Layout laid = lay_out(f.scene, default_style(), f.page, f.placement);
  int found = 0;
  for (const LaidLayer& l : laid.layers)
    for (const LaidItem& it : l.items)
      if (const auto* g = std::get_if<GlyphRun>(&it.shape); g && g->text == "circle r_A [m]") {
        ++found;
        CHECK(l.name == kLabelsLayer);
        bool italic = false;
        for (const RunGlyph& q : g->glyphs) italic = italic || q.font == FontFace::serif_italic;
        CHECK(italic);
      }
  CHECK(found == 1);
}

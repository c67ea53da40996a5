// Paper sizes and the page a drawing is placed on. All lengths in mm on paper.
//
// ISO 216 A0-A6 (A4 = 210 x 297 mm) and ANSI/ASME Y14.1 A-E (ANSI A = 8.5 x 11 in = 215.9 x 279.4
// mm; 1 in = 25.4 mm exactly), with the aliases Letter (= ANSI A) and Tabloid / Ledger (= ANSI B).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "offtrack/base/error.hpp"

namespace offtrack::render {

struct Paper {
  std::string name;     ///< canonical name: "A4", "ANSI D", "Letter"
  double short_mm = 0;  ///< short side, mm, > 0
  double long_mm = 0;   ///< long side, mm, >= short_mm
  enum class Family { iso, ansi } family = Family::iso;
};

/// Every standard paper, smallest first within each family (ISO, then ANSI); aliases excluded.
const std::vector<Paper>& standard_papers();

/// Parses a paper name, case-insensitively, ignoring ' ', '-' and '_' ("A3", "a3", "ansi-d",
/// "ANSI D", "letter", "tabloid", "ledger"). Throws InputError at `where`/`key` listing the
/// known names (and the closest one) for anything else.
Paper parse_paper(std::string_view text, const Location& where = {}, const std::string& key = {});

enum class Orientation { portrait, landscape };

/// Parses "portrait" / "landscape" (case-insensitive); InputError otherwise.
Orientation parse_orientation(std::string_view text, const Location& where = {},
                              const std::string& key = {});

/// Margins, mm, each >= 0.
struct Margins {
  double left = 10, right = 10, bottom = 10, top = 10;
};

/// A rectangle on the sheet, mm, origin at the bottom-left corner of the oriented page, y up.
struct PaperRect {
  double x = 0, y = 0, width = 0, height = 0;
};

struct PageSetup {
  Paper paper;
  Orientation orientation = Orientation::landscape;
  Margins margins;

  double width_mm() const;   ///< oriented page width
  double height_mm() const;  ///< oriented page height
  /// The page less its margins (may have width or height <= 0 when margins are too large).
  PaperRect drawable() const;
};

/// Validates a page: margins finite and >= 0 and leaving a positive drawable area. Throws
/// InputError at `where` otherwise.
void validate(const PageSetup& page, const Location& where = {});

}  // namespace offtrack::render

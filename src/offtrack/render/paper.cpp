#include "offtrack/render/paper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "offtrack/base/error.hpp"

namespace offtrack::render {

namespace {

std::string normalise(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == ' ' || c == '-' || c == '_') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

struct Alias {
  const char* key;  ///< normalised spelling
  const char* canonical;
};

// Spellings that are not a canonical name's normalised form.
constexpr Alias aliases[] = {
    {"letter", "ANSI A"}, {"usletter", "ANSI A"}, {"tabloid", "ANSI B"}, {"ledger", "ANSI B"}};

}  // namespace

const std::vector<Paper>& standard_papers() {
  using F = Paper::Family;
  static const std::vector<Paper> papers = {
      {"A6", 105, 148, F::iso},
      {"A5", 148, 210, F::iso},
      {"A4", 210, 297, F::iso},
      {"A3", 297, 420, F::iso},
      {"A2", 420, 594, F::iso},
      {"A1", 594, 841, F::iso},
      {"A0", 841, 1189, F::iso},
      // Inches x 25.4, written as the decimal mm (8.5 * 25.4 in doubles is not 215.9).
      {"ANSI A", 215.9, 279.4, F::ansi},   // 8.5 x 11 in
      {"ANSI B", 279.4, 431.8, F::ansi},   // 11 x 17 in
      {"ANSI C", 431.8, 558.8, F::ansi},   // 17 x 22 in
      {"ANSI D", 558.8, 863.6, F::ansi},   // 22 x 34 in
      {"ANSI E", 863.6, 1117.6, F::ansi},  // 34 x 44 in
  };
  return papers;
}

Paper parse_paper(std::string_view text, const Location& where, const std::string& key) {
  const std::string k = normalise(text);
  std::string wanted;
  for (const Alias& a : aliases)
    if (k == a.key) wanted = a.canonical;
  for (const Paper& p : standard_papers()) {
    if (normalise(p.name) == k || p.name == wanted) {
      Paper out = p;
      if (k == "letter" || k == "usletter") out.name = "Letter";
      if (k == "tabloid") out.name = "Tabloid";
      if (k == "ledger") out.name = "Ledger";
      return out;
    }
  }
  std::vector<std::string> names;
  for (const Paper& p : standard_papers()) names.push_back(p.name);
  names.insert(names.end(), {"Letter", "Tabloid", "Ledger"});
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  const std::string near = closest_match(text, names);
  throw InputError(where, key,
                   fmt::format("unknown paper size \"{}\"{}", text,
                               near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)),
                   "known sizes: " + list);
}

Orientation parse_orientation(std::string_view text, const Location& where,
                              const std::string& key) {
  const std::string k = normalise(text);
  if (k == "portrait") return Orientation::portrait;
  if (k == "landscape") return Orientation::landscape;
  throw InputError(where, key, fmt::format("unknown orientation \"{}\"", text),
                   "use \"portrait\" or \"landscape\"");
}

double PageSetup::width_mm() const {
  return orientation == Orientation::portrait ? paper.short_mm : paper.long_mm;
}

double PageSetup::height_mm() const {
  return orientation == Orientation::portrait ? paper.long_mm : paper.short_mm;
}

PaperRect PageSetup::drawable() const {
  return {margins.left, margins.bottom, width_mm() - margins.left - margins.right,
          height_mm() - margins.bottom - margins.top};
}

void validate(const PageSetup& page, const Location& where) {
  const Margins& m = page.margins;
  for (double x : {m.left, m.right, m.bottom, m.top})
    if (!(std::isfinite(x) && x >= 0))
      throw InputError(where, "margins",
                       fmt::format("margins must be finite and >= 0 mm (got {})", x));
  const PaperRect d = page.drawable();
  if (!(d.width > 0 && d.height > 0))
    throw InputError(where, "margins",
                     fmt::format("margins leave no drawable area on {} ({} x {} mm)",
                                 page.paper.name, page.width_mm(), page.height_mm()));
}

}  // namespace offtrack::render

// Pre-checks of an ASCII DXF before dxflib reads it. See dxf_scan.hpp.
#include "offtrack/io/dxf_scan.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "offtrack/base/error.hpp"

namespace offtrack::io::detail {

namespace {

constexpr std::string_view hint_resave = "the file is damaged: save the drawing again as ASCII DXF";

std::string_view trim(std::string_view l) {
  while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t'))
    l.remove_suffix(1);
  while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
  return l;
}

/// Real-valued group codes (DXF reference, "Group code value types").
bool real_code(long c) {
  return (c >= 10 && c <= 59) || (c >= 110 && c <= 149) || (c >= 210 && c <= 239) ||
         (c >= 460 && c <= 469) || (c >= 1010 && c <= 1059);
}

/// Groups that declare how many items follow, for which dxflib (or a reader after it) reserves
/// storage: LWPOLYLINE 90 vertices; SPLINE 72 knots, 73 control and 74 fit points; LEADER 76
/// vertices; HATCH 91 loops, 93 edges or vertices, 97 source objects, 98 seed points, 78 pattern
/// lines, 79 dash items; POLYLINE 71/72 mesh vertex counts; MLINE 72, 73, 74; MESH 91-95.
bool count_group(std::string_view entity, long c) {
  if (entity == "LWPOLYLINE") return c == 90;
  if (entity == "SPLINE") return c == 72 || c == 73 || c == 74;
  if (entity == "LEADER") return c == 76;
  if (entity == "HATCH" || entity == "MPOLYGON")
    return c == 91 || c == 93 || c == 97 || c == 98 || c == 78 || c == 79;
  if (entity == "POLYLINE") return c == 71 || c == 72;
  if (entity == "MLINE") return c == 72 || c == 73 || c == 74;
  if (entity == "MESH") return c >= 91 && c <= 95;
  return false;
}

}  // namespace

void scan_dxf(const std::string& file, const std::string& text) {
  // A binary DXF starts with this sentinel (DXF reference, "Binary DXF Files").
  constexpr std::string_view binary = "AutoCAD Binary DXF";
  if (std::string_view(text).substr(0, binary.size()) == binary)
    throw InputError(Location{file, 1, 1}, "", "this is a binary DXF, which offtrack cannot read",
                     "save the drawing as ASCII DXF (DXFOUT, or Save As ... DXF with the binary "
                     "option off)");
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view raw(text.data() + at, end - at);
    if (raw.size() > max_dxf_line)
      throw InputError(
          Location{file, static_cast<int>(lines.size() + 1), static_cast<int>(max_dxf_line + 1)},
          "",
          fmt::format("a DXF line of {} characters, more than the {} a line may hold", raw.size(),
                      max_dxf_line),
          "DXF writes one group code or value a line: shorten the text on this line, "
          "or save the drawing again as ASCII DXF");
    if (raw.find('\0') != std::string_view::npos)
      throw InputError(Location{file, static_cast<int>(lines.size() + 1), 1}, "",
                       "a NUL byte in a DXF line: this is not an ASCII DXF",
                       std::string(hint_resave));
    lines.push_back(trim(raw));
    at = end + 1;
  }
  const double groups = static_cast<double>(lines.size() / 2);
  // Codes and counts read as dxflib reads them (atoi: "90.0" is code 90, "3e9" is 3).
  const auto integer = [](std::string_view v) {
    return std::strtol(std::string(v).c_str(), nullptr, 10);
  };
  std::string_view entity;
  for (std::size_t i = 0; i + 1 < lines.size(); i += 2) {
    const long code = integer(lines[i]);
    const std::string_view value = lines[i + 1];
    const Location at{file, static_cast<int>(i + 2), 1};
    if (code == 0) {
      entity = value;
      continue;
    }
    if (real_code(code)) {
      // One finite number and nothing else: dxflib would read "nan", "1,5" or "" as 0 (or
      // what its stream makes of it), drawing the entity through a point the file never gave.
      const std::string v(value);
      char* end = nullptr;
      const double x = v.empty() ? 0.0 : std::strtod(v.c_str(), &end);  // overflow: inf
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x))
        throw InputError(at, "",
                         fmt::format("group {} of {} must be a finite number (got '{}')", code,
                                     entity.empty() ? std::string_view("the header") : entity,
                                     value.substr(0, 40)),
                         "a coordinate, bulge or other real value must be a decimal number; " +
                             std::string(hint_resave));
      continue;
    }
    if (count_group(entity, code) && static_cast<double>(integer(value)) > groups)
      throw InputError(at, "",
                       fmt::format("{} declares {} (group {}), more than the whole file holds",
                                   std::string(entity), integer(value), code),
                       std::string(hint_resave));
  }
}

}  // namespace offtrack::io::detail

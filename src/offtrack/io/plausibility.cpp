// Doubts about valid input. See plausibility.hpp.
#include "offtrack/io/plausibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace offtrack::io {

namespace {

/// `metres` in the file's unit, 4 significant digits: "2.1 ft", "0.64 m".
std::string in_units(double metres, Units units) {
  return fmt::format("{:.4g} {}", metres / metres_per(units), unit_symbol(units));
}

/// Adds the doubt "a metric file labelled feet" (or the reverse) once, at the unit concerned.
void unit_label_doubt(const geom::Vehicle& v, Units units, const std::vector<Table>& tables,
                      std::vector<InputWarning>& out) {
  if (units == Units::ft) {
    // The widest unit narrower than 3.5 ft (a metric 2.6 m truck read as feet is 0.79 m wide;
    // the narrowest unit of a real vehicle, a converter dolly's frame, is ~4 ft), or any
    // wheelbase under 3 ft.
    const double ft = metres_per(Units::ft);
    std::size_t widest = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v.units[i].width > v.units[widest].width) widest = i;
    std::optional<std::size_t> at;
    bool by_width = true;
    if (v.units[widest].width < doubt::min_width_ft * ft) {
      at = widest;
    } else {
      by_width = false;
      for (std::size_t i = 0; i < v.size() && !at; ++i)
        if (v.units[i].wheelbase < doubt::min_wheelbase_ft * ft) at = i;
    }
    if (!at) return;
    const geom::Unit& u = v.units[*at];
    const Table& t = tables[*at];
    const char* key = by_width ? "width" : "wheelbase";
    out.push_back({t.location(key), t.path_of(key),
                   fmt::format("{} in a feet file (units = \"ft\") is smaller than any road "
                               "vehicle's, the numbers look like metres",
                               in_units(by_width ? u.width : u.wheelbase, units)),
                   "if the file is in metres, write units = \"m\""});
    return;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v.units[i].width > doubt::max_width_m)) continue;
    const Table& t = tables[i];
    out.push_back({t.location("width"), t.path_of("width"),
                   fmt::format("{} in a metre file (units = \"m\") is wider than any road "
                               "vehicle, the numbers look like feet",
                               in_units(v.units[i].width, units)),
                   "if the file is in feet, write units = \"ft\""});
    return;
  }
}

/// A converter dolly: a towed unit between two others that starts at its coupling (no body
/// ahead of its front point); its frame is narrower than its axle.
bool is_dolly(const geom::Vehicle& v, std::size_t i) {
  return i > 0 && i + 1 < v.size() && v.units[i].front_overhang <= 0;
}

void hitch_doubts(const geom::Vehicle& v, Units units, const std::vector<Table>& tables,
                  std::vector<InputWarning>& out) {
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const geom::Unit& u = v.units[i];
    const geom::Unit& next = v.units[i + 1];
    const Table& t = tables[i];
    const std::string key = t.path_of("hitch");
    const std::string next_overhang =
        fmt::format("{}.front_overhang = {}", tables[i + 1].key_path(),
                    fmt::format("{:g}", next.front_overhang / metres_per(units)));
    if (std::abs(u.hitch) > doubt::max_hitch) {
      out.push_back(
          {t.location("hitch"), key,
           fmt::format("the coupling is {} {} the rear axle; a fifth wheel, hitch ball "
                       "or pintle hook is rarely more than {} from it",
                       in_units(std::abs(u.hitch), units), u.hitch > 0 ? "ahead of" : "behind",
                       in_units(doubt::max_hitch, units)),
           "hitch is measured from this unit's effective rear axle (+ forward); the "
           "distance from the kingpin to the trailer's axle is the next unit's "
           "wheelbase"});
      continue;
    }
    // The next unit's front, measured forward from this unit's rear axle.
    const double next_front = u.hitch + next.front_overhang;
    if (u.hitch < -doubt::hitch_sign_slack && next_front > doubt::hitch_sign_slack) {
      out.push_back({t.location("hitch"), key,
                     fmt::format("is {} ({} behind the rear axle), yet the next unit's body "
                                 "reaches {} ahead of that axle ({}): only a semitrailer over a "
                                 "fifth wheel does that, and a fifth wheel sits over or ahead of "
                                 "the axle",
                                 in_units(u.hitch, units), in_units(-u.hitch, units),
                                 in_units(next_front, units), next_overhang),
                     "hitch is + forward of the rear axle (Sayers' convention): is the sign "
                     "flipped?"});
    } else if (next.front_overhang < 0 && u.hitch > doubt::hitch_sign_slack) {
      out.push_back({t.location("hitch"), key,
                     fmt::format("is {} ({} ahead of the rear axle), but the next unit starts "
                                 "behind the coupling ({}), as a trailer on a ball, pintle hook "
                                 "or joint, which sits behind the rear axle",
                                 in_units(u.hitch, units), in_units(u.hitch, units), next_overhang),
                     "hitch is + forward of the rear axle, - behind it: is the sign flipped?"});
    }
  }
}

void track_doubts(const geom::Vehicle& v, Units units, const std::vector<Table>& tables,
                  std::vector<InputWarning>& out) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geom::Unit& u = v.units[i];
    if (!(u.track > u.width) || is_dolly(v, i)) continue;
    const Table& t = tables[i];
    out.push_back({t.location("track"), t.path_of("track"),
                   fmt::format("is {}, wider than the body (width = {}): the wheel paths would "
                               "run outside the body",
                               in_units(u.track, units), in_units(u.width, units)),
                   "track is the axle's width over the outer tyre faces; width is the body's; "
                   "are the two swapped?"});
  }
}

}  // namespace

std::vector<InputWarning> vehicle_doubts(const geom::Vehicle& vehicle, Units units,
                                         const std::vector<Table>& unit_tables) {
  std::vector<InputWarning> out;
  if (unit_tables.size() != vehicle.size()) return out;
  unit_label_doubt(vehicle, units, unit_tables, out);
  track_doubts(vehicle, units, unit_tables, out);
  hitch_doubts(vehicle, units, unit_tables, out);
  return out;
}

double laid_out_length(const geom::Vehicle& v) {
  double front = 0, rear = 0, x = 0;  // x: the current unit's front point (0: the lead's)
  for (const geom::Unit& u : v.units) {
    front = std::max(front, x + u.front_overhang);
    rear = std::min(rear, x + u.front_overhang - u.length);
    x -= u.wheelbase - u.hitch;  // the next unit's front point: this unit's coupling
  }
  return front - rear;
}

std::optional<InputWarning> path_length_doubt(double path_m, const geom::Vehicle& vehicle,
                                              Units units, const std::string& path_file) {
  const double length = laid_out_length(vehicle);
  if (!(path_m < length)) return std::nullopt;
  return InputWarning{{path_file, 0, 0},
                      "",
                      fmt::format("the path is {} long, shorter than the vehicle '{}' ({}): the "
                                  "swept path shows only part of the maneuver",
                                  in_units(path_m, units), vehicle.name, in_units(length, units)),
                      "add straights before and after the turn (at least the vehicle's length)"};
}

}  // namespace offtrack::io

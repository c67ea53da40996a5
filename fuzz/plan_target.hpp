// The plan targets' common body (plan_fuzz: DXF and GeoJSON; geojson_fuzz: GeoJSON only): the
// plan readers (io/dxf_plan_reader, io/geojson_plan_reader, through read_plan) on arbitrary bytes.
// A plan may be refused only with offtrack::InputError; every vertex and bulge of an accepted plan
// must be finite, with one bulge per vertex.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/io/plan.hpp"

namespace offtrack::fuzz {

inline std::filesystem::path plan_file() {
  static const std::filesystem::path file = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("offtrack-fuzz-plan-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d / "plan";
  }();
  return file;
}

/// One input: byte 0 the mode (bit 0 GeoJSON, bit 1 units given), the rest the file.
/// `geojson` forces bit 0.
inline int run_plan_input(const std::uint8_t* data, std::size_t size, bool geojson) {
  if (size == 0) return 0;
  const unsigned mode = data[0] | (geojson ? 1u : 0u);
  const std::string_view body = text_of(data + 1, size - 1);
  {
    std::ofstream out(plan_file(), std::ios::binary | std::ios::trunc);
    if (mode & 1) out << '{';  // GeoJSON: read_plan dispatches on a leading '{'
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  const std::optional<std::string> units =
      (mode & 2) ? std::optional<std::string>("ft") : std::nullopt;
  try {
    const offtrack::io::Plan plan = offtrack::io::read_plan(plan_file().string(), units);
    require_finite(plan.origin.x(), "origin x");
    require_finite(plan.origin.y(), "origin y");
    for (const auto& s : plan.shapes) {
      if (s.bulges.size() != s.points.size()) std::abort();
      for (const auto& p : s.points) {
        require_finite(p.x(), "vertex x");
        require_finite(p.y(), "vertex y");
      }
      for (double b : s.bulges) require_finite(b, "bulge");
    }
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

}  // namespace offtrack::fuzz

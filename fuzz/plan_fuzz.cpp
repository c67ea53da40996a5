// libFuzzer target: the plan readers (io/dxf_plan_reader, io/geojson_plan_reader, through
// read_plan) on arbitrary bytes. The first byte chooses the form: a DXF (the bytes after it are
// the file) or GeoJSON (the bytes after it follow a leading '{'), and whether units are given.
// A plan may be refused only with offtrack::InputError; every vertex and bulge of an accepted plan
// must be finite, with one bulge per vertex.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/io/plan.hpp"

namespace {

std::filesystem::path plan_file() {
  static const std::filesystem::path file = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("offtrack-fuzz-plan-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d / "plan";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned mode = data[0];
  const std::string_view body = offtrack::fuzz::text_of(data + 1, size - 1);
  {
    std::ofstream out(plan_file(), std::ios::binary | std::ios::trunc);
    if (mode & 1) out << '{';  // GeoJSON: read_plan dispatches on a leading '{'
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  const std::optional<std::string> units =
      (mode & 2) ? std::optional<std::string>("ft") : std::nullopt;
  try {
    const offtrack::io::Plan plan = offtrack::io::read_plan(plan_file().string(), units);
    offtrack::fuzz::require_finite(plan.origin.x(), "origin x");
    offtrack::fuzz::require_finite(plan.origin.y(), "origin y");
    for (const auto& s : plan.shapes) {
      if (s.bulges.size() != s.points.size()) std::abort();
      for (const auto& p : s.points) {
        offtrack::fuzz::require_finite(p.x(), "vertex x");
        offtrack::fuzz::require_finite(p.y(), "vertex y");
      }
      for (double b : s.bulges) offtrack::fuzz::require_finite(b, "bulge");
    }
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

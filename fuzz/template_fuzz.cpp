// libFuzzer target: the template reader on arbitrary bytes. The template is written into a private
// directory beside an ordinary vehicle and path file (v.toml, p.toml) that it may name.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/io/template_file.hpp"

namespace {

std::filesystem::path directory() {
  static const std::filesystem::path dir =
      [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("offtrack-fuzz-template-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::ofstream(d / "v.toml")
            << "name = 'v'\nunits = 'm'\nsource = 's'\n[[unit]]\nwheelbase = 6\n"
               "hitch = -1\nwidth = 2.5\nfront_overhang = 1\nlength = 8\n"
               "track = 2.5\n[[unit]]\nwheelbase = 12\nwidth = 2.5\n"
               "front_overhang = 1\nlength = 14\ntrack = 2.5\n";
        std::ofstream(d / "p.toml") << "units = 'm'\nstart = { x = 0, y = 0, heading_deg = 90 }\n"
                                       "[[segment]]\nstraight = 10\n[[segment]]\n"
                                       "arc = { radius = 15, angle_deg = 90, turn = 'right' }\n";
        return d;
      }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = directory() / "t.toml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto t = offtrack::io::read_template(file.string());
    offtrack::fuzz::require_finite(t.path.length(), "path length");
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

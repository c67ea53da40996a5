// libFuzzer target: the path reader on arbitrary bytes, then every boundary pose of the path.
#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/io/path_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto pf = offtrack::io::read_path_string(offtrack::fuzz::text_of(data, size), "p.toml");
    for (std::size_t i = 0; i <= pf.path.size(); ++i) {
      const auto& pose = pf.path.segment_start_pose(i);
      offtrack::fuzz::require_finite(pose.position.x(), "x");
      offtrack::fuzz::require_finite(pose.position.y(), "y");
      offtrack::fuzz::require_finite(pose.heading, "heading");
    }
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

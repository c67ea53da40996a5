// libFuzzer target: the style reader on arbitrary bytes.
#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/compose/style_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)offtrack::compose::read_style_string(offtrack::fuzz::text_of(data, size), "s.toml");
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

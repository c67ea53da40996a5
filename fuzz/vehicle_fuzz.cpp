// libFuzzer target: the vehicle reader on arbitrary bytes.
#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/io/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto vf =
        offtrack::io::read_vehicle_string(offtrack::fuzz::text_of(data, size), "v.toml");
    for (const auto& u : vf.vehicle.units) {
      offtrack::fuzz::require_finite(u.wheelbase, "wheelbase");
      offtrack::fuzz::require_finite(u.hitch, "hitch");
    }
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

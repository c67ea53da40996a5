// libFuzzer target: the bicycle parameter reader (io/bicycle_params_file) on arbitrary bytes. An
// accepted file must give finite parameters that pass the engine's own validation.
#include <cstdlib>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "offtrack/base/error.hpp"
#include "offtrack/geom/bicycle/params.hpp"
#include "offtrack/io/bicycle_params_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto f =
        offtrack::io::read_bicycle_params_string(offtrack::fuzz::text_of(data, size), "b.toml");
    const offtrack::geom::BicycleParams& p = f.params;
    for (double x : {p.w, p.c, p.lambda, p.R_r, p.r_r, p.R_f, p.r_f, p.d()})
      offtrack::fuzz::require_finite(x, "bicycle parameter");
    try {
      offtrack::geom::validate(p);
    } catch (const std::invalid_argument&) {
      std::abort();  // the reader accepted what the engine refuses
    }
  } catch (const offtrack::InputError&) {
  }
  return 0;
}

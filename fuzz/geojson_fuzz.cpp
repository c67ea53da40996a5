// libFuzzer target: the GeoJSON plan reader (io/geojson_plan_reader, through read_plan) on
// arbitrary bytes after a leading '{' (plan_target.hpp; byte 0: bit 1 says whether units are
// given). Mutations are structure-aware (plan_mutator.hpp): nesting, numbers, repeated elements.
#include "plan_mutator.hpp"
#include "plan_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return offtrack::fuzz::run_plan_input(data, size, true);
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned seed) {
  return offtrack::fuzz::mutate_plan(data, size, max_size, seed);
}

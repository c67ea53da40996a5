// libFuzzer target: the plan readers on arbitrary bytes (plan_target.hpp). The first byte chooses
// the form: a DXF (the bytes after it are the file) or GeoJSON (the bytes after it follow a leading
// '{'), and whether units are given. Mutations are structure-aware (plan_mutator.hpp).
#include "plan_mutator.hpp"
#include "plan_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return offtrack::fuzz::run_plan_input(data, size, false);
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned seed) {
  return offtrack::fuzz::mutate_plan(data, size, max_size, seed);
}

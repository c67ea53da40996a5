// Replays fuzz inputs through a libFuzzer target without libFuzzer: `replay_NAME FILE...` calls the
// target's LLVMFuzzerTestOneInput once per file, as libFuzzer does when given files, and exits 0
// when every call returned (a crash, an abort or a sanitizer report ends the process non-zero).
// Built with the ordinary compiler by fuzz/replay.cmake, so every file of fuzz/regressions/ runs
// as a ctest test on every build (tools/fuzz.sh still replays them under the sanitizers first).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

// A target with a custom mutator calls libFuzzer's mutator, which is not linked here; replaying
// never mutates, so the stand-in leaves the input as it is.
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* /*data*/, std::size_t size,
                                        std::size_t /*max_size*/) {
  return size;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE...\n", argv[0]);
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[i]);
      return 2;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::printf("replayed %s (%zu bytes)\n", argv[i], bytes.size());
  }
  return 0;
}

// Shared by the libFuzzer targets: the contract every target checks. An input may be refused only
// with offtrack::InputError or (from the engine's own argument checks, work caps included)
// std::invalid_argument; anything else escaping — another exception, a crash, a sanitizer report,
// a non-finite number in a result — is a bug, and libFuzzer records the input as a crasher.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace offtrack::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts (a crasher) when `x` is nan or inf: no result may hold one.
inline void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::fprintf(stderr, "non-finite %s: %g\n", what, x);
    std::abort();
  }
}

}  // namespace offtrack::fuzz

// Units the test files share (one definition, so test files can be compiled together).
#pragma once

namespace offtrack::test {

/// Metres per international foot.
inline constexpr double ft = 0.3048;

}  // namespace offtrack::test

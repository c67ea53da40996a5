// The date stamped into output files, from the environment (reproducible builds).
#pragma once

#include <cstdint>

namespace offtrack::io {

/// Seconds since 1970-01-01T00:00:00Z from SOURCE_DATE_EPOCH (https://reproducible-builds.org)
/// when it holds a non-negative decimal integer, else 946684800 (2000-01-01T00:00:00Z): output
/// never depends on the clock.
std::int64_t source_date_epoch();

}  // namespace offtrack::io

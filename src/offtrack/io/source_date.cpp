#include "offtrack/io/source_date.hpp"

#include <cstdlib>

namespace offtrack::io {

std::int64_t source_date_epoch() {
  constexpr std::int64_t fallback = 946684800;  // 2000-01-01T00:00:00Z
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (!env) return fallback;
  char* end = nullptr;
  const long long v = std::strtoll(env, &end, 10);
  return end != env && *end == '\0' && v >= 0 ? static_cast<std::int64_t>(v) : fallback;
}

}  // namespace offtrack::io

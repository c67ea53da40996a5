// Writing a whole file atomically (temp file in the same directory + rename).
#pragma once

#include <string>
#include <string_view>

namespace offtrack::render::detail {

/// Writes `bytes` to `path` through "<path>.XXXXXX.tmp" and rename(2); the new file has mode 0644.
/// On failure removes the temporary file, leaves `path` as it was, and throws io::InputError
/// naming `path` and the system's reason.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace offtrack::render::detail

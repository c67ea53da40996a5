// Writing a command's result: every output file goes through here (io::AtomicOutput).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace offtrack::cli {

/// Writes `bytes` to `path` ("-" = standard output) atomically: the destination is the old file
/// or the complete new one. `inputs` may not be overwritten. Throws InputError naming `option`.
void write_output(const std::string& path, std::string_view bytes,
                  const std::vector<std::string>& inputs, const std::string& option = "-o");

}  // namespace offtrack::cli

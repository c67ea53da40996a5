// The input-file policy, one for every reader: an input is a regular file (after following
// symlinks) or "-" for standard input, no larger than its cap; anything else — a directory, a
// FIFO that would block, a device like /dev/zero that never ends — is refused before a byte is
// read, with InputError naming the file and what it is.
#pragma once

#include <cstdint>
#include <string>

#include "offtrack/base/error.hpp"

namespace offtrack::io {

/// All of `path` ("-": standard input), at most `max_bytes` (limits.hpp: max_input_bytes for
/// TOML, max_plan_bytes for plans). Errors are located at `where` when it names a file (the key
/// that named this one), else at `path` itself.
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes,
                            const Location& where = {});

/// The file read by read_input_file() (this process, so far) that `path` names, through any
/// links (same device and inode as what `path` finally names), or "" when it names none or does
/// not exist. AtomicOutput refuses such a path as an output target: inputs are never outputs,
/// whichever option, key or followed file named them.
std::string input_named_by(const std::string& path);

}  // namespace offtrack::io

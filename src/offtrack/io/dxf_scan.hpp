// The checks an ASCII DXF passes before dxflib reads it (dxf_plan_reader.cpp). dxflib trusts its
// input: a line longer than its buffer never returns, a declared count is allocated before one
// item is read, and a coordinate that is not a number is read as 0. Each of these is refused
// here, at its line, so the reader's work and memory stay linear in the file's size.
#pragma once

#include <string>

namespace offtrack::io::detail {

/// dxflib reads a line into a buffer of DL_DXF_MAXLINE (1024) characters with the newline: a line
/// of 1024 characters or more (counting a '\r') leaves its stream failed and its loop spinning.
inline constexpr std::size_t max_dxf_line = 1023;

/// Refuses (InputError at file:line:col) a binary DXF, a line longer than max_dxf_line, a
/// real-valued group (codes 10-59, 110-149, 210-239, 460-469, 1010-1059) whose value is not one
/// finite number, and a count group (vertices, knots, loops, edges, ...) that declares more
/// items than the file has groups.
void scan_dxf(const std::string& file, const std::string& text);

}  // namespace offtrack::io::detail

// Better words for the command-line parser's (CLI11's) generic errors about a mistake users
// make: a length option given with a unit ("--radius 13.75m"). No CLI11 here: the function reads
// the parser's message text.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace offtrack::cli {

/// When `parser_message` is CLI11's conversion error for a value that is a number followed by a
/// unit ("Could not convert: --radius = 13.75m", "The value 13.75m is not an allowed value for
/// --radius"), the message that says so: "option '--radius': expects a number without units: use
/// --units or write 13.75 (got '13.75m')". Else nullopt.
std::optional<std::string> number_with_unit_message(std::string_view parser_message);

}  // namespace offtrack::cli

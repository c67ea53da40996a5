// Reading style sheets (styles/NAME.toml) into render::Style values.
//
// The format is documented in styles/README.md. Roles missing from a file take the file's
// [defaults] table, which takes render::default_style()'s values. Units as in render/style.hpp:
// mm on paper, pt for fonts, degrees in files (radians in the value). Unknown roles and keys are
// errors with file:line:column and a "did you mean" hint (InputError, exit code 2).
//
// This lives in compose, not render: render knows styles only as values, and io (below render)
// cannot construct render's types.
#pragma once

#include <string>
#include <string_view>

#include "offtrack/render/style.hpp"

namespace offtrack::compose {

/// Reads a style file. Throws InputError (file:line:col, key) for syntax errors, unknown
/// roles or keys (with a suggestion), malformed colours, non-positive or non-finite sizes.
render::Style read_style(const std::string& path);
/// The same for TOML text in memory; `name` stands for the file in messages.
render::Style read_style_string(std::string_view text, const std::string& name);

/// Finds a style by NAME (styles_dir/NAME.toml) or by PATH (anything containing '/' or ending in
/// ".toml"). Throws InputError if the file does not exist, listing the styles in styles_dir and
/// the closest name.
std::string find_style(const std::string& name_or_path, const std::string& styles_dir);

}  // namespace offtrack::compose

// Reading the geometric parameters of the toroidal-wheel bicycle (Wang 2016, Table 1) from TOML.
//
//   name = "..."              optional string
//   source = "..."            optional provenance text
//   wheelbase = 1.02          w, m, 1 cm ... 10 m
//   trail = 0.08              c, m, any sign, |c| <= 10 m
//   caster_deg = 18.0         lambda, degrees from the vertical, -90 < x < 90
//   rear_wheel_radius = 0.3   R_r, m, 1 cm ... 10 m
//   rear_crown_radius = 0.02  r_r, m, 0 (knife edge) or 0.1 mm ... 10 m, r_r < R_r
//   front_wheel_radius = 0.35 R_f, m, 1 cm ... 10 m
//   front_crown_radius = 0.015 r_f, m, 0 or 0.1 mm ... 10 m, r_f < R_f
//
// Every key but `name`/`source` is optional and defaults to Table 1 (the values shown). Lengths
// are in metres, checked against the physical ranges of io/limits.hpp. Unknown keys, wrong types,
// non-finite or out-of-range values are InputErrors naming file, line, column and key, with a hint.
#pragma once

#include <string>
#include <string_view>

#include "offtrack/base/error.hpp"
#include "offtrack/geom/bicycle/params.hpp"

namespace offtrack::io {

struct BicycleParamsFile {
  geom::BicycleParams params;  ///< validated, SI (radians)
  std::string name;            ///< "" if absent
  std::string source;          ///< "" if absent
};

/// Reads and validates the parameter file at `path`. Throws InputError.
BicycleParamsFile read_bicycle_params(const std::string& path);
/// The same for TOML text in memory; `name` stands for the file in messages.
BicycleParamsFile read_bicycle_params_string(std::string_view text, const std::string& name);

}  // namespace offtrack::io

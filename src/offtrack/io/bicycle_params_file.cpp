#include "offtrack/io/bicycle_params_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/limits.hpp"
#include "offtrack/io/toml_reader.hpp"

namespace offtrack::io {

namespace {

BicycleParamsFile params_from(const Table& t) {
  t.only({"name", "source", "wheelbase", "trail", "caster_deg", "rear_wheel_radius",
          "rear_crown_radius", "front_wheel_radius", "front_crown_radius"});
  BicycleParamsFile out;
  geom::BicycleParams& p = out.params;
  out.name = t.optional_string("name").value_or("");
  out.source = t.optional_string("source").value_or("");
  // Lengths are in metres and checked against their physical range (limits.hpp), like every
  // other reader's: a subnormal or an absurd value is refused at its key.
  if (t.has("wheelbase")) p.w = t.length("wheelbase", 1.0, limits::bicycle_length);
  if (t.has("trail")) p.c = t.offset("trail", 1.0, limits::max_bicycle_trail);
  if (t.has("caster_deg")) {
    const double deg = t.finite("caster_deg", "angle (degrees)");
    if (!(std::abs(deg) < 90))
      throw t.error("caster_deg", fmt::format("must lie in (-90, 90) degrees (got {})", deg),
                    "the caster angle is the steering axis' lean back from the vertical");
    p.lambda = geom::rad(deg);
  }
  if (t.has("rear_wheel_radius"))
    p.R_r = t.length("rear_wheel_radius", 1.0, limits::bicycle_length);
  if (t.has("front_wheel_radius"))
    p.R_f = t.length("front_wheel_radius", 1.0, limits::bicycle_length);
  auto crown = [&](std::string_view key, double wheel, std::string_view wheel_key) {
    const double r = t.finite(key, "length (m)");
    if (r != 0 && !limits::length_problem(r, 1.0, limits::bicycle_crown).empty())
      throw t.error(key,
                    fmt::format("must be 0 or a length of {} to {} (got {} m)",
                                limits::format_metres(limits::bicycle_crown.lo),
                                limits::format_metres(limits::bicycle_crown.hi), r),
                    "a crown radius is the tyre's cross-section radius; 0 is a knife edge");
    if (!(r < wheel))
      throw t.error(key,
                    fmt::format("must be smaller than the wheel radius {} = {} (got {})", wheel_key,
                                wheel, r),
                    "the wheel radius runs from the hub to the centre of the crown circle");
    return r;
  };
  if (t.has("rear_crown_radius"))
    p.r_r = crown("rear_crown_radius", p.R_r, "rear_wheel_radius");
  else if (!(p.r_r < p.R_r))
    throw t.error("rear_wheel_radius",
                  fmt::format("must exceed the default rear crown radius {}", p.r_r));
  if (t.has("front_crown_radius"))
    p.r_f = crown("front_crown_radius", p.R_f, "front_wheel_radius");
  else if (!(p.r_f < p.R_f))
    throw t.error("front_wheel_radius",
                  fmt::format("must exceed the default front crown radius {}", p.r_f));
  t.finish();
  try {
    geom::validate(p);
  } catch (const std::invalid_argument& e) {
    throw InputError(t.location(), "", e.what());  // backstop: the checks above come first
  }
  return out;
}

}  // namespace

BicycleParamsFile read_bicycle_params(const std::string& path) {
  return params_from(parse_file(path));
}

BicycleParamsFile read_bicycle_params_string(std::string_view text, const std::string& name) {
  return params_from(parse_string(text, name));
}

}  // namespace offtrack::io

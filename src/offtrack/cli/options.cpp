#include "offtrack/cli/options.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>

#include "offtrack/base/error.hpp"
#include "offtrack/base/number.hpp"
#include "offtrack/geom/swept/swept.hpp"

namespace offtrack::cli {

double require_positive(double value, std::string_view option, std::string_view what) {
  if (!(std::isfinite(value) && value > 0))
    throw InputError({}, std::string(option),
                     fmt::format("must be a positive, finite {} (got {})", what, value));
  return value;
}

double option_offset(double value, std::string_view option, double to_m, double max_abs,
                     std::string_view what) {
  const std::string problem = io::limits::offset_problem(value, to_m, max_abs);
  if (!problem.empty())
    throw InputError({}, std::string(option),
                     what.empty() ? problem : fmt::format("{}: {}", what, problem));
  return value * to_m;
}

double option_degrees(double degrees, std::string_view option) {
  if (!std::isfinite(degrees))
    throw InputError({}, std::string(option),
                     fmt::format("must be a finite angle in degrees (got {})", degrees));
  return io::limits::reduce_degrees(degrees);
}

Units choose_units(const std::string& text, Units fallback) {
  if (text.empty()) return fallback;
  if (auto u = parse_units(text)) return *u;
  throw InputError({}, "--units", fmt::format("must be m or ft (got {})", text));
}

void check_sample_count(double length_m, double step_m, Units units, bool step_given) {
  const double count = std::floor(length_m / step_m) + 2;
  if (count <= max_samples) return;
  const std::string n = count < 1e15 ? fmt::format("{:.0f}", count) : fmt::format("{:.3g}", count);
  const std::string length =
      fmt::format("the path is {} {} long", length_m / metres_per(units), unit_symbol(units));
  if (!step_given)
    throw InputError(
        {}, "",
        fmt::format("sample cap: the default step of {} {} needs {} samples, over the limit of "
                    "{:.0f}",
                    step_m / metres_per(units), unit_symbol(units), n, max_samples),
        length + "; give a larger --step");
  throw InputError(
      {}, "--step",
      fmt::format("step too small: {} samples exceed the limit of {:.0f}", n, max_samples), length);
}

double require_envelope_tolerance(double metres) {
  constexpr double min_tolerance_m = 10.0 / geom::kEnvelopeScale;
  constexpr double max_tolerance_m = 1.0;
  require_positive(metres, "--tolerance", "length in metres");
  if (metres < min_tolerance_m)
    throw InputError(
        {}, "--tolerance",
        fmt::format("must be at least {} m (got {})", format_number(min_tolerance_m), metres));
  if (metres > max_tolerance_m)
    throw InputError(
        {}, "--tolerance",
        fmt::format("must be at most {} m (got {})", format_number(max_tolerance_m), metres));
  return metres;
}

void add_swept_options(CLI::App* app, SweptArgs& args, const std::string& units_help) {
  add_maneuver_options(app, args);
  app->add_option("--units", args.units, units_help)->check(CLI::IsMember({"m", "ft"}));
  app->add_option("--tolerance", args.tolerance,
                  "envelope error bound, metres at full scale (default 0.005, at least 1e-5)");
  app->add_option("-o,--output", args.output, "output file ('-' or absent: standard output)");
}

std::string fixed(double x, int digits) {
  std::string t = fmt::format("{:.{}f}", x, digits);
  if (t.front() == '-' && t.find_first_not_of("-0.") == std::string::npos) t.erase(0, 1);
  return t;
}

}  // namespace offtrack::cli

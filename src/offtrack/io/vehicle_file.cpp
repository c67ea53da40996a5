#include "offtrack/io/vehicle_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "offtrack/geom/core/vec.hpp"
#include "offtrack/io/limits.hpp"
#include "offtrack/io/plausibility.hpp"
#include "offtrack/io/toml_reader.hpp"

namespace offtrack::io {

namespace {

Units read_units(const Table& t) {
  return *parse_units(t.choice("units", {"m", "ft"}));
}

// steer = { mode = "self", at = X, lock_deg = D } | { mode = "command", gain = k [, lock_deg] } |
// { mode = "rear", ratio = r [, lock_deg] } (vehicle_file.hpp).
geom::AxleSteer read_steer(const Table& unit, std::size_t index, double to_m) {
  const Table t = unit.table("steer");
  const std::string mode = t.choice("mode", {"self", "command", "rear"});
  geom::AxleSteer st;
  if (t.has("lock_deg")) {
    const double lock = t.number("lock_deg");
    if (!(lock > 0 && lock < 90))
      throw t.error("lock_deg",
                    fmt::format("must be an angle in degrees with 0 < x < 90 (got {})", lock),
                    "the steered axle's largest angle either way from the unit axis");
    st.lock = geom::rad(lock);
  }
  if (mode == "self") {
    t.only({"mode", "at", "lock_deg"});
    st.mode = geom::SteerMode::self;
    if (!t.has("lock_deg"))
      throw t.error("mode", "a self-steering (castor) axle needs lock_deg",
                    "castors follow freely up to their lock and are rigid beyond it");
    st.at = t.length("at", to_m, limits::axle);
    if (index == 0 && st.at == 0)
      throw t.error("at", "the first unit's front axle is already steered by the driver",
                    "give the castor axle's distance behind the front axle");
  } else {
    const char* key = mode == "command" ? "gain" : "ratio";
    t.only({"mode", key, "lock_deg"});
    st.mode = mode == "command" ? geom::SteerMode::command : geom::SteerMode::rear;
    if (mode == "command" && index == 0)
      throw t.error("mode",
                    "command steering follows the articulation of the unit's front coupling; "
                    "the first unit has none",
                    "steer the first unit's rear axle with mode = \"rear\"");
    if (mode == "rear" && index != 0)
      throw t.error("mode", "rear steering follows the driver's front steer: first unit only",
                    "steer a trailer axle with mode = \"command\"");
    st.gain = t.finite(key);
    if (!st.lock && std::abs(st.gain) >= 0.5)
      throw t.error(key,
                    fmt::format("{} = {} can steer the axle to 90 degrees (|{}| x 180 >= 90), "
                                "where the rolling constraint is singular",
                                key, st.gain, key),
                    "give lock_deg below 90, or |" + std::string(key) + "| < 0.5");
  }
  t.finish();
  return st;
}

geom::Unit read_unit(const Table& t, std::size_t index, std::size_t count, double to_m) {
  t.only({"name", "wheelbase", "hitch", "width", "front_overhang", "length", "track", "tyre_width",
          "axles", "max_steer_deg", "max_articulation_deg", "steer"});
  geom::Unit u;
  u.name = t.optional_string("name").value_or(fmt::format("unit {}", index + 1));
  // Every length is converted to metres first and then checked against its physical range
  // (limits.hpp), so a value that underflows or overflows in metres is refused at its key.
  u.wheelbase = t.length("wheelbase", to_m, limits::dimension);
  u.hitch = t.has("hitch") ? t.offset("hitch", to_m, limits::max_offset) : 0.0;
  u.width = t.length("width", to_m, limits::dimension);
  u.front_overhang = t.offset("front_overhang", to_m, limits::max_offset);
  u.length = t.length("length", to_m, limits::dimension);
  u.track = t.length("track", to_m, limits::dimension);
  if (t.has("tyre_width")) {
    // One tyre (or a dual set) across the axle, inward from the track's outer face.
    u.tyre_width = t.length("tyre_width", to_m, limits::dimension);
    if (*u.tyre_width > u.track / 2)
      throw t.error("tyre_width",
                    fmt::format("must be at most half the track ({} m; got {} m)", u.track / 2,
                                *u.tyre_width),
                    "the tyre width is one side's tyre (or dual set), measured across the axle");
  }
  if (auto axles = t.optional_numbers("axles")) {
    for (std::size_t i = 0; i < axles->size(); ++i) {
      const double x = (*axles)[i];
      const std::string problem = limits::length_problem(x, to_m, limits::axle);
      if (!problem.empty()) {
        throw InputError(t.location("axles"), fmt::format("{}[{}]", t.path_of("axles"), i + 1),
                         problem,
                         "axle positions are measured backwards from the unit's front point");
      }
      u.axles.push_back(x * to_m);
    }
  }
  if (auto steer = t.optional_number("max_steer_deg")) {
    if (index != 0) throw t.error("max_steer_deg", "allowed only on the first (steered) unit");
    if (!(*steer > 0 && *steer < 90))
      throw t.error("max_steer_deg",
                    fmt::format("must be an angle in degrees with 0 < x < 90 (got {})", *steer));
    u.max_steer = geom::rad(*steer);
  }
  if (auto art = t.optional_number("max_articulation_deg")) {
    if (index + 1 == count)
      throw t.error("max_articulation_deg", "not allowed on the last unit (it has no coupling)",
                    "the limit of a coupling belongs to the unit ahead of it");
    if (!(*art > 0 && *art <= 180))
      throw t.error("max_articulation_deg",
                    fmt::format("must be an angle in degrees with 0 < x <= 180 (got {})", *art));
    u.max_articulation = geom::rad(*art);
  }
  if (t.has("steer")) u.steer = read_steer(t, index, to_m);
  if (u.steer.mode == geom::SteerMode::self && u.steer.at == u.wheelbase)
    throw t.error("steer", "the castor axle sits at the effective rear axle",
                  "the wheelbase is measured to the fixed axles; give the castor's own position");
  t.finish();
  return u;
}

VehicleFile vehicle_from(const Table& root) {
  if (root.has("segment") && !root.has("unit"))
    throw root.error("segment", "this is a path file, not a vehicle file", "give it to --path");
  root.only({"name", "units", "source", "notes", "unit", "steer_rate_deg_s", "lock_to_lock_s",
             "edition", "table", "assumptions", "class"});
  VehicleFile out;
  out.vehicle.name = root.string("name");
  out.units = read_units(root);
  out.vehicle.source = root.string("source");
  out.notes = root.optional_string("notes").value_or("");
  out.provenance.edition = root.optional_string("edition").value_or("");
  out.provenance.table = root.optional_string("table").value_or("");
  out.provenance.assumptions = root.optional_string("assumptions").value_or("");
  if (root.has("class"))
    out.provenance.vehicle_class = root.choice("class", {"design", "checking"});
  if (!root.has("unit")) throw root.error("unit", "a vehicle needs at least one [[unit]]");
  const std::vector<Table> units = root.array_of_tables("unit");
  root.finish();
  if (units.size() > limits::max_units)
    throw InputError(units[limits::max_units].location(), units[limits::max_units].key_path(),
                     fmt::format("a vehicle has at most {} units (this one has {})",
                                 limits::max_units, units.size()));
  const double to_m = metres_per(out.units);
  for (std::size_t i = 0; i < units.size(); ++i)
    out.vehicle.units.push_back(read_unit(units[i], i, units.size(), to_m));
  if (root.has("steer_rate_deg_s") && root.has("lock_to_lock_s"))
    throw root.error("lock_to_lock_s", "give steer_rate_deg_s or lock_to_lock_s, not both");
  // Ranges (issue 25): a steer rate of 1e-300 deg/s made transitions of 1e300 m ("too short for
  // inf m") and hung analyze. Drivers turn the wheels at a few to a few hundred degrees per
  // second; lock to lock takes a second to a minute.
  if (root.has("steer_rate_deg_s")) {
    const double r = root.positive("steer_rate_deg_s", "rate in degrees per second");
    if (!(r >= 0.1 && r <= 1000))
      throw root.error("steer_rate_deg_s",
                       fmt::format("must be a steer rate of 0.1 to 1000 deg/s (got {})", r));
    out.steer_rate = geom::rad(r);
  }
  if (root.has("lock_to_lock_s")) {
    const double t = root.positive("lock_to_lock_s", "time in seconds");
    if (!(t >= 0.1 && t <= 600))
      throw root.error("lock_to_lock_s",
                       fmt::format("must be a time of 0.1 s to 600 s (got {})", t));
    if (!out.vehicle.units.front().max_steer)
      throw root.error("lock_to_lock_s", "needs the first unit's max_steer_deg",
                       "or give steer_rate_deg_s");
    out.steer_rate = 2 * *out.vehicle.units.front().max_steer / t;
  }
  try {
    geom::validate(out.vehicle);
  } catch (const std::invalid_argument& e) {
    // The checks above should catch everything; this is the engine's backstop.
    throw InputError(root.location(), "", e.what());
  }
  out.warnings = vehicle_doubts(out.vehicle, out.units, units);
  return out;
}

}  // namespace

VehicleFile read_vehicle(const std::string& path) {
  return vehicle_from(parse_file(path));
}

VehicleFile read_vehicle_string(std::string_view text, const std::string& name) {
  return vehicle_from(parse_string(text, name));
}

}  // namespace offtrack::io

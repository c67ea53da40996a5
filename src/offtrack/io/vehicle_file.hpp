// Reading a vehicle file (TOML; keys documented in templates/README.md).
//
//   name = "..."            required string
//   units = "m" | "ft"      required: the unit of every length in the file
//   source = "..."          required provenance text (where each number came from)
//   notes = "..."           optional: assumptions made, values that are not data
//   edition = "..."         optional: the edition of the source publication
//   table = "..."           optional: the table (figure, page) of the source the numbers are from
//   assumptions = "..."     optional: what the source does not give and was assumed
//   class = "design" | "checking"   optional: a design vehicle (the road is laid out for it) or a
//                           checking vehicle (it must get through, with encroachment) (Austroads)
//   [[unit]]                one per unit, lead (steered) unit first; at least one
//     name                  optional string (default "unit N")
//     wheelbase             > 0: front point (steered axle / hitch) to effective rear axle
//     hitch                 any sign, default 0: coupling to the next unit, + forward of rear axle
//     width, length, track  > 0: body width and length, axle width (outer tyre faces)
//     front_overhang        any sign: body front ahead of the front point (< 0: behind it)
//     axles                 optional list, each >= 0: physical axles behind the front point
//     max_steer_deg         optional, 0 < x < 90 degrees, first unit only
//     max_articulation_deg  optional, 0 < x <= 180 degrees, not on the last unit
//     steer                 optional inline table: the unit's effective rear axle is steered
//                           (geom/vehicle/kinematics.hpp gives each mode's rolling constraint):
//       { mode = "self", at = X, lock_deg = D }     castor X behind the front point, free up to
//                                                   its lock D, rigid there (any unit, X > 0)
//       { mode = "command", gain = k [, lock_deg] } angle k x articulation of the unit's front
//                                                   coupling, against it (units 2..)
//       { mode = "rear", ratio = r [, lock_deg] }   angle r x the front steer, against it (unit 1)
//                           without lock_deg, |k| or |r| must be < 0.5 (a 90-degree axle angle
//                           would make the chain singular)
//
// Lengths are converted to metres (1 ft = 0.3048 m exactly), angles to radians. Every error is an
// InputError naming file, line, column and key; implausible values are warnings (plausibility.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/base/units.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/io/warning.hpp"

namespace offtrack::io {

/// Where a vehicle's numbers come from (the shipped library carries every field:
/// templates/vehicles/README.md); empty when the file does not say.
struct Provenance {
  std::string edition, table, assumptions;
  std::string vehicle_class;  ///< "design", "checking" or ""
};

struct VehicleFile {
  geom::Vehicle vehicle;   ///< validated, SI
  Units units = Units::m;  ///< the file's length unit
  std::string notes;       ///< the optional `notes` text ("" if absent)
  Provenance provenance;   ///< edition, table, assumptions, class (each "" if absent)
  /// Steering rate, rad/s: `steer_rate_deg_s` (> 0), or 2 max_steer / `lock_to_lock_s` (> 0,
  /// needs max_steer_deg); for steering transitions (geom/path/plan_path.hpp). Absent: none.
  std::optional<double> steer_rate;
  /// Doubts about valid but implausible values (io/plausibility.hpp: a hitch sign that looks
  /// flipped, a metric file labelled feet, ...), in file order of the rules; the command prints
  /// them as warnings.
  std::vector<InputWarning> warnings;
};

/// Reads and validates the vehicle file at `path`. Throws InputError.
VehicleFile read_vehicle(const std::string& path);
/// The same for TOML text in memory; `name` stands for the file in messages.
VehicleFile read_vehicle_string(std::string_view text, const std::string& name);

}  // namespace offtrack::io

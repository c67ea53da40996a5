// Doubts about input that is valid but implausible: the mistakes users make with numbers that pass
// every range check (limits.hpp). Each is an InputWarning at the key concerned; the command prints
// it ("offtrack: warning: ...") and `--strict` turns it into exit code 1.
//
//   doubt                                     rule (SI after conversion)
//   a metric file labelled feet               units = "ft" and every unit narrower than 3.5 ft
//                                             (1.07 m), or a wheelbase < 3 ft: "look like
//                                             metres" (a dolly's frame, ~4 ft, is the narrowest
//                                             unit of a real vehicle)
//   a feet file labelled metres               units = "m" and a width > 6 m: "looks like feet"
//   track wider than the body                 track > width (not for a converter dolly: a towed
//                                             unit between two others starting at its coupling,
//                                             whose drawbar frame is narrower than its axle)
//   hitch sign flipped, fifth wheel           the hitch is more than 0.3 m behind the rear axle
//                                             (hitch < -0.3 m; + is forward), yet the next
//                                             unit's body reaches more than 0.3 m ahead of that
//                                             axle (hitch + its front_overhang > 0.3 m): only a
//                                             semitrailer over a fifth wheel reaches over the
//                                             axle, and a fifth wheel is over or ahead of it
//   hitch sign flipped, drawbar               the next unit starts behind the coupling (its
//                                             front_overhang < 0: a ball, pintle hook or joint
//                                             behind the rear bumper) but the hitch is more than
//                                             0.3 m ahead of the rear axle (hitch > 0.3 m)
//   coupling far from its axle                |hitch| > 10 m
//   a path shorter than the vehicle           path length < the vehicle's length laid out
//                                             straight (the swept path shows part of the turn)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "offtrack/base/error.hpp"
#include "offtrack/base/units.hpp"
#include "offtrack/geom/vehicle/vehicle.hpp"
#include "offtrack/io/toml_reader.hpp"
#include "offtrack/io/warning.hpp"

namespace offtrack::io {

/// The thresholds of the rules above (metres).
namespace doubt {
inline constexpr double min_width_ft = 3.5;      ///< feet file: widest unit narrower: metres
inline constexpr double min_wheelbase_ft = 3.0;  ///< feet file: shorter looks like metres
inline constexpr double max_width_m = 6.0;       ///< metre file: wider looks like feet
inline constexpr double hitch_sign_slack = 0.3;  ///< a coupling this near its axle has no side
inline constexpr double max_hitch = 10.0;        ///< |hitch| beyond this is doubtful
}  // namespace doubt

/// The doubts about a vehicle read from `unit_tables` (one per unit, the tables it was read
/// from, for the locations) in a file of `units`.
std::vector<InputWarning> vehicle_doubts(const geom::Vehicle& vehicle, Units units,
                                         const std::vector<Table>& unit_tables);

/// Length of the vehicle laid out straight, frontmost to rearmost body point (metres).
double laid_out_length(const geom::Vehicle& vehicle);

/// The doubt "the path is shorter than the vehicle" when `path_m` < laid_out_length(vehicle);
/// `path_file` names the path (or the template) in the message, `units` its lengths.
std::optional<InputWarning> path_length_doubt(double path_m, const geom::Vehicle& vehicle,
                                              Units units, const std::string& path_file);

}  // namespace offtrack::io

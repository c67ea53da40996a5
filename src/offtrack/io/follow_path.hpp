// Resolving a path file against its vehicle: paths that follow a drawn polyline (plan file or
// inline points; geom/path/plan_path.hpp), corners, steering transitions, and `guide = "rear"`
// (geom/path/rear_guide.hpp). Call after read_path and check_against; a plain path is left
// unchanged.
#pragma once

#include "offtrack/io/path_file.hpp"
#include "offtrack/io/vehicle_file.hpp"

namespace offtrack::io {

/// Builds pf.path (the lead point's path) and, for guide = "rear", pf.unit_headings; appends
/// notes to pf.notes. `path_file` is the path file's name (plan files are relative to it).
/// Throws InputError (exit 2) naming the file, the key and the vertex or point at fault.
void resolve(PathFile& pf, const VehicleFile& vehicle, const std::string& path_file);

}  // namespace offtrack::io

// Vehicles used by the geometry tests, in SI.
#pragma once

#include "offtrack/geom/vehicle/vehicle.hpp"
#include "test_units.hpp"

namespace offtrack::test {

inline geom::Unit simple_unit(const char* name, double L, double hitch = 0.0) {
  geom::Unit u;
  u.name = name;
  u.wheelbase = L;
  u.hitch = hitch;
  u.width = 2.5;
  u.front_overhang = 1.0;
  u.length = L + 2.0;
  u.track = 2.5;
  return u;
}

/// A rigid unit named "rigid": wheelbase L, front overhang, body length and width, track (m).
inline geom::Unit rigid_unit(double L, double front, double length, double width, double track) {
  geom::Unit u;
  u.name = "rigid";
  u.wheelbase = L;
  u.front_overhang = front;
  u.length = length;
  u.width = width;
  u.track = track;
  return u;
}

inline geom::Vehicle single(double L) {
  return {"single", "test", {simple_unit("unit", L)}};
}

/// Sayers 1986 Table 1: 60-ft tractor-semitrailer, L1 = 17.5 ft, lambda1 = 2.1 ft, L2 = 40 ft.
inline geom::Vehicle sayers_table1() {
  return {"Sayers Table 1",
          "Sayers 1986 Table 1",
          {simple_unit("tractor", 17.5 * ft, 2.1 * ft), simple_unit("semitrailer", 40.0 * ft)}};
}

/// Sayers 1986 Table 2: 65-ft doubles.
inline geom::Vehicle sayers_table2() {
  return {"Sayers Table 2",
          "Sayers 1986 Table 2",
          {simple_unit("tractor", 11.0 * ft, 1.8 * ft),
           simple_unit("semitrailer", 22.8 * ft, -2.2 * ft), simple_unit("dolly", 6.1 * ft, 0.0),
           simple_unit("pup", 22.8 * ft)}};
}

}  // namespace offtrack::test

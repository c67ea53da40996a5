#!/usr/bin/env python3
"""Writes the overrun test plans (GeoJSON, metres) and paths of tests/cli/overrun_test.cpp.

turn.geojson, for turn-right.toml (lead point: 20 m east from (0, 0), a right arc of R 15 m
through 90 deg about C = (20, -15), 20 m south), obstacles placed by polar angle and radius about
C (0 deg east, the arc runs from 90 deg down to 0 deg):
  KERB     a 10 m line perpendicular to the 45 deg radius at 13 m from C: crosses the band's
           inner side (the lead path at 15 m never meets it: its ends are 13.93 m from C);
  KERB     a 1 m line across the 60 deg radius at 14.5 m: fully covered by the band;
  OUTER    a 4 m line perpendicular to the 30 deg radius at 16.95 m: beyond the outer front
           wheel, within reach of the front overhang;
  ISLAND   a 1.2 m x 3 m rectangle, radially 13.3-14.5 m at 20 deg: covered whole;
  ISLAND   a 1.2 m x 3 m rectangle, radially 11.4-12.6 m at 75 deg: covered in part.
corner.geojson (templates/plan/, the gallery sheet su-30-corner.toml): KERB the crossing kerb
above, APRON the outer line above (mountable there), ISLAND the island covered in part.
straight.geojson, for straight.toml (30 m east from (0, 0)), for SU-30 (half width 1.2192 m):
  KERB     y = 1.7192 m, x 5..20: touched exactly by the envelope grown by 0.5 m;
  KERB     y = -4 m, x 5..20: cleared by 2.7808 m.
"""
import json
import math

C = (20.0, -15.0)


def polar(deg, r):
    a = math.radians(deg)
    return (C[0] + r * math.cos(a), C[1] + r * math.sin(a))


def across(deg, r, half):
    """A line perpendicular to the radius at `deg`, `r` from C, `half` each side."""
    a = math.radians(deg)
    m = polar(deg, r)
    t = (-math.sin(a), math.cos(a))
    return [[m[0] - half * t[0], m[1] - half * t[1]], [m[0] + half * t[0], m[1] + half * t[1]]]


def box(deg, r0, r1, half):
    a = math.radians(deg)
    t = (-math.sin(a), math.cos(a))
    ring = []
    for r, s in ((r0, -half), (r1, -half), (r1, half), (r0, half)):
        p = polar(deg, r)
        ring.append([p[0] + s * t[0], p[1] + s * t[1]])
    return [ring + [ring[0]]]


def feature(layer, kind, coords):
    return {"type": "Feature", "properties": {"layer": layer},
            "geometry": {"type": kind, "coordinates": coords}}


def write(name, feats):
    with open(name, "w") as f:
        json.dump({"type": "FeatureCollection", "units": "m", "features": feats}, f, indent=1)
        f.write("\n")


write("turn.geojson", [
    feature("KERB", "LineString", across(45, 13.0, 5.0)),
    feature("KERB", "LineString", across(60, 14.5, 0.5)),
    feature("OUTER", "LineString", across(30, 16.95, 2.0)),
    feature("ISLAND", "Polygon", box(20, 13.3, 14.5, 1.5)),
    feature("ISLAND", "Polygon", box(75, 11.4, 12.6, 1.5)),
])
write("straight.geojson", [
    feature("KERB", "LineString", [[5.0, 1.7192], [20.0, 1.7192]]),
    feature("KERB", "LineString", [[5.0, -4.0], [20.0, -4.0]]),
])
write("../../../templates/plan/corner.geojson", [
    feature("KERB", "LineString", across(45, 13.0, 5.0)),
    feature("APRON", "LineString", across(30, 16.95, 2.0)),
    feature("ISLAND", "Polygon", box(75, 11.4, 12.6, 1.5)),
])

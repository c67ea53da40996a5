#!/usr/bin/env python3
"""Independent check of `offtrack analyze --json` overruns on a DXF plan with shapely and ezdxf.

Reads the swept envelope and the lead path that `offtrack envelope` wrote (GeoJSON, plan
coordinates), grows the envelope by the clearance with shapely's buffer (round joins, 64 segments a
quarter circle), reads the obstacle layers straight from the DXF with ezdxf (arcs flattened to
0.5 mm; every kerb of the test plans is one entity, so each entity is one obstacle and offtrack's
`chain` must be that entity alone). A closed entity forbids its inside; an open one the side away
from the lead point nearest to it (decided here from the nearest flattened piece), as the
single-sided buffer of 300 m. Each part of the grown envelope in a forbidden region (area > 1e-6
m^2) must be one of offtrack's conflicts on that entity, with the same area (within perimeter x
TOL) and depth: shapely's greatest distance to the entity over the part's vertices and a 2 cm grid
inside it is a lower bound within 1.5 cm, so offtrack's depth must lie in [d - TOL, d + 0.015 +
TOL]. The reported deepest point must lie in the part (within TOL).
Usage: check_conflicts.py ENVELOPE.geojson ANALYZE.json PLAN.dxf LAYER[,LAYER] CLEARANCE TOL
Prints one line per conflict and exits 1 on any disagreement.
"""
import json
import sys

import ezdxf
import numpy as np
from ezdxf import path as ezpath
from shapely import vectorized
from shapely.geometry import LineString, Point, Polygon, shape
from shapely.ops import unary_union


def distances(px, py, coords):
    best = np.full(px.shape, np.inf)
    for (ax, ay), (bx, by) in zip(coords[:-1], coords[1:]):
        dx, dy = bx - ax, by - ay
        l2 = dx * dx + dy * dy
        t = np.clip(((px - ax) * dx + (py - ay) * dy) / l2, 0, 1) if l2 > 0 else 0 * px
        best = np.minimum(best, np.hypot(px - ax - t * dx, py - ay - t * dy))
    return best


def main(env_file, analyze_file, dxf_file, layers, clearance, tol):
    env = json.load(open(env_file))
    feats = env["features"]
    envelope = unary_union([shape(f["geometry"]) for f in feats
                            if f["properties"].get("kind") == "envelope"])
    region = envelope.buffer(clearance, resolution=64)
    lead = [shape(f["geometry"]) for f in feats if f["properties"]["kind"] == "lead_point"][0]
    reported = {}
    for c in json.load(open(analyze_file))["conflicts"]:
        reported.setdefault(c["handle"], []).append(c)
    doc = ezdxf.readfile(dxf_file)
    ok, seen = True, 0
    for e in doc.modelspace():
        if e.dxf.layer not in layers:
            continue
        pts = [(v.x, v.y) for v in ezpath.make_path(e).flattening(0.0005)]
        closed = e.dxftype() == "CIRCLE" or (e.dxftype() == "LWPOLYLINE" and e.closed)
        if closed:
            forbidden = Polygon(pts)
            coords = np.array(pts + [pts[0]])
        else:
            line = LineString(pts)
            near = min((Point(q) for q in lead.coords), key=lambda q: line.distance(q))
            k = min(range(len(pts) - 1),
                    key=lambda i: LineString([pts[i], pts[i + 1]]).distance(near))
            (ax, ay), (bx, by) = pts[k], pts[k + 1]
            left = (bx - ax) * (near.y - ay) - (by - ay) * (near.x - ax) > 0
            forbidden = line.buffer(-300 if left else 300, single_sided=True)
            coords = np.array(pts)
        inter = region.intersection(forbidden)
        parts = [p for p in getattr(inter, "geoms", [inter])
                 if isinstance(p, Polygon) and p.area > 1e-6]
        mine = reported.get(e.dxf.handle, [])
        seen += len(mine)
        if len(parts) != len(mine):
            print(f"{e.dxf.handle}: shapely {len(parts)} parts, offtrack {len(mine)}: MISMATCH")
            ok = False
            continue
        for part, c in zip(sorted(parts, key=lambda p: -p.area), sorted(mine, key=lambda c: -c["area"])):
            v = np.array(part.exterior.coords)
            d = float(distances(v[:, 0], v[:, 1], coords).max())
            x0, y0, x1, y1 = part.bounds
            xs, ys = np.meshgrid(np.arange(x0, x1, 0.02), np.arange(y0, y1, 0.02))
            inside = vectorized.contains(part, xs, ys)
            if inside.any():
                d = max(d, float(distances(xs[inside], ys[inside], coords).max()))
            q = Point(c["x"], c["y"])
            good = (d - tol <= c["depth"] <= d + 0.015 + tol and c["max_intrusion"] == c["depth"]
                    and abs(part.area - c["area"]) <= part.length * tol + 1e-4
                    and part.buffer(tol).contains(q) and c["chain"] == [e.dxf.handle])
            print(f"{e.dxf.handle}: depth shapely {d:.4f} m offtrack {c['depth']:.4f} m; area "
                  f"shapely {part.area:.3f} offtrack {c['area']:.3f} m2; by {c['by']}: "
                  f"{'ok' if good else 'MISMATCH'}")
            ok = ok and good
    if seen != sum(len(v) for v in reported.values()):
        print("offtrack reports conflicts on entities outside the layers: MISMATCH")
        ok = False
    if not reported and ok:
        print("no conflicts (both)")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(","), float(sys.argv[5]),
         float(sys.argv[6]))

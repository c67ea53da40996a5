#!/usr/bin/env python3
"""Independent check of offtrack's overruns and clearances with shapely (GEOS) and numpy.

Reads the swept envelope and the wheel tracks that `offtrack envelope` wrote (GeoJSON, plan
coordinates, metres) and the plan (GeoJSON: LineString kerbs, Polygon islands), and computes:
  - the region: the envelope grown by the clearance (shapely buffer, 64 segments a quarter circle);
  - each kerb's forbidden side: the side of the kerb away from the lead point nearest to it
    (decided here from the segment nearest that point); its forbidden region the single-sided
    buffer of the kerb by 200 m on that side (flat ends); an island's is the polygon;
  - each part of region & forbidden region (area > 1e-6 m^2): its depth (kerb: greatest
    distance of the part's vertices from the kerb line, exact for straight kerbs; island:
    greatest distance from the island boundary over a 4 mm grid of points inside the part, a
    lower bound within 2.9 mm), its area, and whether the tyre paths enter it. The tyre paths
    are built here from the wheel tracks (outer tyre faces): each buffered single-sided by the
    tyre width towards the vehicle's centre line, grown by the clearance;
  - the least clearance from the envelope (no clearance) to every obstacle within 10 m
    (shapely distance), minus the depth of the envelope's own overrun when it enters.
It compares with offtrack's conflicts and clearances (analyze --json), matched by layer and
handle: depth within TOL (island: TOL + 3 mm), area within perimeter * TOL, the same `by`, the
clearance within TOL, and the same number of conflicts.
Usage: check_overrun.py ENVELOPE.geojson ANALYZE.json PLAN.geojson CLEARANCE TYRE_WIDTH TOL
Prints one line per conflict and clearance; exits 1 on any disagreement.
"""
import json
import sys

import numpy as np
from shapely import vectorized
from shapely.geometry import LineString, Point, Polygon, shape
from shapely.ops import unary_union


def point_to_lines(px, py, coords):
    """Distances from points (arrays) to the polyline with vertices `coords` (numpy)."""
    best = np.full(px.shape, np.inf)
    for (ax, ay), (bx, by) in zip(coords[:-1], coords[1:]):
        dx, dy = bx - ax, by - ay
        t = np.clip(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0, 1)
        best = np.minimum(best, np.hypot(px - ax - t * dx, py - ay - t * dy))
    return best


def side_of(line, p):
    """+1 when p is left of the polyline's drawn direction at its nearest segment, else -1."""
    c = list(line.coords)
    best, k = None, 0
    for i in range(len(c) - 1):
        d = LineString([c[i], c[i + 1]]).distance(p)
        if best is None or d < best:
            best, k = d, i
    (ax, ay), (bx, by) = c[k], c[k + 1]
    return 1 if (bx - ax) * (p.y - ay) - (by - ay) * (p.x - ax) > 0 else -1


def main(env_file, analyze_file, plan_file, clearance, tyre_width, tol):
    env = json.load(open(env_file))
    feats = env["features"]
    envelope = unary_union([shape(f["geometry"]) for f in feats
                            if f["properties"]["kind"] == "envelope"])
    region = envelope.buffer(clearance, resolution=64) if clearance > 0 else envelope
    lead = [shape(f["geometry"]) for f in feats if f["properties"]["kind"] == "lead_point"][0]
    tyres = []
    for f in feats:
        if f["properties"]["kind"] != "wheel":
            continue
        track = shape(f["geometry"])
        inward = -1 if " left " in f["properties"]["name"] + " " else 1
        tyres.append(track.buffer(inward * tyre_width, single_sided=True))
    tyres = unary_union(tyres)
    tyres_grown = tyres.buffer(clearance, resolution=64) if clearance > 0 else tyres
    report = json.load(open(analyze_file))
    got = {}
    for c in report["conflicts"]:
        got.setdefault((c["layer"], c["handle"]), []).append(c)
    got_clear = {(c["layer"], c["handle"]): c for c in report["clearances"]}
    plan = json.load(open(plan_file))
    ok = True
    n_want = 0
    for i, f in enumerate(plan["features"]):
        layer, handle = f["properties"]["layer"], f"feature {i}"
        g = shape(f["geometry"])
        if isinstance(g, Polygon):
            forbidden, boundary = g, np.array(g.exterior.coords)
        else:
            lead_near = min((Point(q) for q in lead.coords), key=lambda q: g.distance(q))
            side = -side_of(g, lead_near)
            forbidden, boundary = g.buffer(side * 200.0, single_sided=True), np.array(g.coords)

        def parts_of(base):
            inter = base.intersection(forbidden)
            return [p for p in getattr(inter, "geoms", [inter])
                    if isinstance(p, Polygon) and p.area > 1e-6]

        def depth_of(part):
            if isinstance(g, Polygon):
                x0, y0, x1, y1 = part.bounds
                xs, ys = np.meshgrid(np.arange(x0, x1, 0.004), np.arange(y0, y1, 0.004))
                inside = vectorized.contains(part, xs, ys)
                if not inside.any():
                    return 0.0
                return float(point_to_lines(xs[inside], ys[inside], boundary).max())
            v = np.array(part.exterior.coords)
            return float(point_to_lines(v[:, 0], v[:, 1], boundary).max())

        parts = parts_of(region)
        mine = sorted(got.get((layer, handle), []), key=lambda c: -c["depth"])
        parts.sort(key=lambda p: -depth_of(p))
        n_want += len(parts)
        if len(parts) != len(mine):
            print(f"{layer} {handle}: shapely {len(parts)} parts, offtrack {len(mine)}: MISMATCH")
            ok = False
        extra = 0.003 if isinstance(g, Polygon) else 0.0
        for part, c in zip(parts, mine):
            d, a = depth_of(part), part.area
            by = "wheels" if part.intersection(tyres_grown).area > 1e-6 else "body"
            good = (abs(d - c["depth"]) <= tol + extra and c["depth"] >= d - tol and
                    abs(a - c["area"]) <= part.length * tol + 1e-4 and by == c["by"] and
                    c["max_intrusion"] == c["depth"])
            print(f"{layer} {handle}: depth shapely {d:.5f} offtrack {c['depth']:.5f} "
                  f"(diff {c['depth'] - d:+.1e}); area shapely {a:.5f} offtrack {c['area']:.5f} "
                  f"(diff {c['area'] - a:+.1e}); by shapely {by} offtrack {c['by']}: "
                  f"{'ok' if good else 'MISMATCH'}")
            ok = ok and good
        # Least clearance of the envelope itself (no clearance buffer).
        own = parts_of(envelope)
        want = -max(depth_of(p) for p in own) if own else envelope.distance(
            g if not isinstance(g, Polygon) else g.exterior)
        c = got_clear.get((layer, handle))
        if want > 10.0:
            good = c is None
        else:
            good = c is not None and abs(c["min_clearance"] - want) <= tol + (
                extra if own else 0.0)
        print(f"{layer} {handle}: least clearance shapely {want:.5f} offtrack "
              f"{c and round(c['min_clearance'], 5)} "
              f"(diff {c['min_clearance'] - want if c else float('nan'):+.1e}): "
              f"{'ok' if good else 'MISMATCH'}")
        ok = ok and good
    if n_want != len(report["conflicts"]):
        print(f"conflicts: shapely {n_want}, offtrack {len(report['conflicts'])}: MISMATCH")
        ok = False
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]),
         float(sys.argv[6]))

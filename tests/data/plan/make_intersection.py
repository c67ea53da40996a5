#!/usr/bin/env python3
"""Draws the test intersections of tests/data/plan with ezdxf (deterministic output).

A four-leg intersection of two two-lane roads (lanes 3.6 m, kerbs 4.0 m off each centreline) in
state-plane-like coordinates (x0, y0) = (612000, 4810000) m, so the plan reader's local origin is
exercised. Layers:
  CENTRELINE  the design path of a right turn from the eastbound lane (y = -1.8) into the
              southbound lane (x = -1.8) on a 15 m radius: approach LINE, ARC, exit LINE, drawn
              out of order and partly backwards (the reader must chain them);
  KERB        the four kerb returns of radius R, the south-west one as an LWPOLYLINE with a
              bulge, the others as LINE + ARC;
  ISLAND      a splitter island in the south leg: a closed LWPOLYLINE with two half-circle ends;
  BAY         a loading bay west of the intersection, and BAY_PATH the drawn path of the
              semitrailer's rear axle backing into it (with spirals, for the on-axle tractor);
  ANNO        a text (ignored by the reader).
Usage: make_intersection.py OUT.dxf RADIUS [LEG]
  LEG: how far the centreline runs out from the intersection's centre (m, default 90); the
  shipped example templates/plan/intersection.dxf is drawn with RADIUS 12 and LEG 40.
"""
import math
import sys

import ezdxf

X0, Y0 = 612000.0, 4810000.0
K = 4.0  # kerb offset from each road centreline
RC = 15.0  # centreline turning radius
LANE = 1.8


def P(x, y):
    return (X0 + x, Y0 + y)


def main(out, radius, leg=90.0):
    # Fixed creation dates and GUIDs: the same drawing gives the same bytes (the example plan is
    # checked in under templates/plan/).
    ezdxf.options.write_fixed_meta_data_for_testing = True
    doc = ezdxf.new("R2010", setup=False)
    doc.header["$INSUNITS"] = 6  # metres
    doc.header["$HANDSEED"] = "100"
    msp = doc.modelspace()
    for name in ("CENTRELINE", "KERB", "ISLAND", "BAY", "BAY_PATH", "ANNO"):
        doc.layers.add(name)
    # Centreline: approach, then the exit drawn northwards, then the arc (counter-clockwise).
    c = (-LANE - RC, -LANE - RC)
    msp.add_line(P(-leg, -LANE), P(c[0], -LANE), dxfattribs={"layer": "CENTRELINE"})
    msp.add_line(P(-LANE, -leg), P(-LANE, c[1]), dxfattribs={"layer": "CENTRELINE"})
    msp.add_arc(P(*c), RC, 0, 90, dxfattribs={"layer": "CENTRELINE"})
    # Kerb returns: (sx, sy) the quadrant.
    R = radius
    b = math.tan(math.radians(90) / 4)
    for sx, sy in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
        cx, cy = sx * (K + R), sy * (K + R)
        a = (sx * (K + R), sy * K)  # on the east-west kerb
        d = (sx * K, sy * (K + R))  # on the north-south kerb
        far_a = (sx * 100, sy * K)
        far_d = (sx * K, sy * 100)
        if (sx, sy) == (-1, -1):
            # far west -> tangent point -> (clockwise quarter) -> far south
            msp.add_lwpolyline([P(*far_a) + (0, 0, 0), P(*a) + (0, 0, -b), P(*d) + (0, 0, 0),
                                P(*far_d) + (0, 0, 0)], format="xyseb",
                               dxfattribs={"layer": "KERB"})
        else:
            msp.add_line(P(*far_a), P(*a), dxfattribs={"layer": "KERB"})
            msp.add_line(P(*d), P(*far_d), dxfattribs={"layer": "KERB"})
            start = math.degrees(math.atan2(a[1] - cy, a[0] - cx))
            end = math.degrees(math.atan2(d[1] - cy, d[0] - cx))
            if (sx * sy) > 0:
                start, end = end, start
            msp.add_arc(P(cx, cy), R, start, end, dxfattribs={"layer": "KERB"})
    # Splitter island in the south leg (closed, half-circle noses).
    msp.add_lwpolyline([P(0.6, -30) + (0, 0, 0), P(0.6, -55) + (0, 0, 1), P(2.6, -55) + (0, 0, 0),
                        P(2.6, -30) + (0, 0, 1)], format="xyseb", close=True,
                       dxfattribs={"layer": "ISLAND"})
    # Loading bay (3.6 m wide, 20 m deep) opening onto the road A south kerb line, far west.
    bx = -150.0
    msp.add_lwpolyline([P(bx - 1.8, -K), P(bx - 1.8, -K - 20), P(bx + 1.8, -K - 20),
                        P(bx + 1.8, -K)], dxfattribs={"layer": "BAY"})
    # The rear axle's path into the bay, drawn as the driver aims it: along the eastbound lane
    # westwards (reversing), a quarter circle of 16 m turning into the bay, and straight in.
    r = 16.0
    pts = [P(bx + 40, -LANE), P(bx + r, -LANE)]
    msp.add_lwpolyline([pts[0] + (0, 0, 0), pts[1] + (0, 0, b), P(bx, -LANE - r) + (0, 0, 0),
                        P(bx, -K - 18) + (0, 0, 0)], format="xyseb",
                       dxfattribs={"layer": "BAY_PATH"})
    msp.add_text("TEST INTERSECTION", dxfattribs={"layer": "ANNO", "insert": P(-20, 20)})
    doc.saveas(out)


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), *(float(a) for a in sys.argv[3:4]))

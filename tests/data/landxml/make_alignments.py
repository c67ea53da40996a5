#!/usr/bin/env python3
"""Writes the LandXML 1.2 test alignments (tests/io/landxml_test.cpp, tests/bad/files/road.xml).

The coordinates are the oracle: each element's Start, End, Center and PI are computed here
independently of Offtrack, in 40-digit arithmetic (mpmath): lines and arcs in closed form, clothoids
by numerical quadrature of (cos h(s), sin h(s)) with h(s) = h0 + k0 s + (k1 - k0) s^2 / (2 L).
Points are written "northing easting" (LandXML's order). Run: python3 make_alignments.py DIR
(needs python3-mpmath; the files it writes are checked in).
"""
import sys
import mpmath as mp

mp.mp.dps = 40


def fmt(x):
    return mp.nstr(x, 17, strip_zeros=False, min_fixed=-30, max_fixed=30)


def pt(name, e, n):
    return f"<{name}>{mp.nstr(n, 20, min_fixed=-30, max_fixed=30)} {mp.nstr(e, 20, min_fixed=-30, max_fixed=30)}</{name}>"


def tangent_point(e, n, h, t):
    return e + t * mp.cos(h), n + t * mp.sin(h)


def build(start_e, start_n, heading_deg, elements, to_unit):
    """elements: ("line", L) | ("curve", R, L, side) | ("spiral", L, R0, R1, side); metres.
    side +1 = ccw (left), -1 = cw. Returns XML element strings (in file units) and the end state."""
    e, n, h = mp.mpf(start_e), mp.mpf(start_n), mp.radians(heading_deg)
    out, sta = [], mp.mpf(0)
    u = lambda x: x / to_unit
    for el in elements:
        kind = el[0]
        if kind == "line":
            L = mp.mpf(el[1])
            e1, n1 = tangent_point(e, n, h, L)
            out.append(f'<Line staStart="{fmt(u(sta))}" length="{fmt(u(L))}">'
                       f'{pt("Start", u(e), u(n))}{pt("End", u(e1), u(n1))}</Line>')
            e, n = e1, n1
        elif kind == "curve":
            R, L, side = mp.mpf(el[1]), mp.mpf(el[2]), el[3]
            d = L / R
            ce, cn = e - side * R * mp.sin(h), n + side * R * mp.cos(h)
            h1 = h + side * d
            e1, n1 = ce + side * R * mp.sin(h1), cn - side * R * mp.cos(h1)
            T = R * mp.tan(d / 2)
            pe, pn = tangent_point(e, n, h, T)
            out.append(f'<Curve rot="{"ccw" if side > 0 else "cw"}" crvType="arc" '
                       f'staStart="{fmt(u(sta))}" radius="{fmt(u(R))}" length="{fmt(u(L))}">'
                       f'{pt("Start", u(e), u(n))}{pt("Center", u(ce), u(cn))}'
                       f'{pt("End", u(e1), u(n1))}{pt("PI", u(pe), u(pn))}</Curve>')
            e, n, h = e1, n1, h1
        else:
            L, R0, R1, side = mp.mpf(el[1]), el[2], el[3], el[4]
            k0 = 0 if R0 == "INF" else side / mp.mpf(R0)
            k1 = 0 if R1 == "INF" else side / mp.mpf(R1)
            head = lambda s: h + k0 * s + (k1 - k0) * s * s / (2 * L)
            e1 = e + mp.quad(lambda s: mp.cos(head(s)), [0, L / 2, L])
            n1 = n + mp.quad(lambda s: mp.sin(head(s)), [0, L / 2, L])
            h1 = head(L)
            # PI: where the start tangent meets the end tangent.
            det = mp.cos(h) * mp.sin(h1) - mp.sin(h) * mp.cos(h1)
            t = ((e1 - e) * mp.sin(h1) - (n1 - n) * mp.cos(h1)) / det
            pe, pn = tangent_point(e, n, h, t)
            r = lambda x: "INF" if x == "INF" else fmt(u(mp.mpf(x)))
            out.append(f'<Spiral rot="{"ccw" if side > 0 else "cw"}" spiType="clothoid" '
                       f'staStart="{fmt(u(sta))}" length="{fmt(u(L))}" radiusStart="{r(R0)}" '
                       f'radiusEnd="{r(R1)}">{pt("Start", u(e), u(n))}{pt("PI", u(pe), u(pn))}'
                       f'{pt("End", u(e1), u(n1))}</Spiral>')
            e, n, h = e1, n1, h1
        sta += el[1] if kind == "line" else (el[2] if kind == "curve" else el[1])
    return out, sta


def alignment(name, sta_start, parts, length, to_unit):
    body = "\n      ".join(parts)
    return (f'  <Alignment name="{name}" staStart="{fmt(sta_start / to_unit)}" '
            f'length="{fmt(length / to_unit)}">\n    <CoordGeom>\n      {body}\n    </CoordGeom>\n'
            f'  </Alignment>')


def landxml(units, alignments):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<!-- Test alignments written by tests/data/landxml/make_alignments.py (mpmath). -->\n'
            '<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2">\n'
            f'  <Units>{units}</Units>\n  <Alignments>\n' + "\n".join(alignments) +
            '\n  </Alignments>\n</LandXML>\n')


def main(out):
    # Metric: a line, a clothoid into a 250 m right-hand curve and out again, a line; at
    # state-plane-sized coordinates, heading 60 degrees CCW from east (bearing N 30 E).
    m_parts, m_len = build("612345.678", "4810123.456", 60,
                           [("line", 120), ("spiral", 60, "INF", 250, -1),
                            ("curve", 250, 150, -1), ("spiral", 60, 250, "INF", -1),
                            ("line", 100)], 1)
    # A second alignment: a left-hand (ccw) curve between lines, starting at station 1000.
    s_parts, s_len = build("612400", "4810000", -15,
                           [("line", 40), ("curve", 35, 50, +1), ("line", 30)], 1)
    with open(f"{out}/metric.xml", "w") as f:
        f.write(landxml('<Metric linearUnit="meter" areaUnit="squareMeter" volumeUnit="cubicMeter" '
                        'angularUnit="decimal degrees"/>',
                        [alignment("Main St", 0, m_parts, m_len, 1),
                         alignment("Side Rd", 1000, s_parts, s_len, 1)]))
    # Imperial (US survey feet): a spiral-curve-spiral (ccw) between lines.
    usft = mp.mpf(1200) / 3937
    i_parts, i_len = build(2000000 * usft, 600000 * usft, 100,
                           [("line", 50), ("spiral", 40, "INF", 180, +1), ("curve", 180, 80, +1),
                            ("spiral", 40, 180, "INF", +1), ("line", 50)], usft)
    with open(f"{out}/imperial.xml", "w") as f:
        f.write(landxml('<Imperial linearUnit="USSurveyFoot" areaUnit="squareFoot" '
                        'volumeUnit="cubicYard" angularUnit="decimal degrees"/>',
                        [alignment("Route 9", 100 * usft, i_parts, i_len, usft)]))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")

#!/usr/bin/env python3
"""
Independent high-precision reference generator (test oracle) for Offtrack.

Run from the repository root:

    python3 tests/data/reference/generate.py            # regenerate every CSV + cases.txt
    python3 tests/data/reference/generate.py --check    # also rerun at a finer setting and
                                                        # print accuracy diagnostics
    python3 tests/data/reference/generate.py --only NAME  # one case (CSV stem), for debugging

Needs only Python >= 3.11 (tomllib) and mpmath.  Output is deterministic: the same bytes
on every run (no time stamps, no randomness, fixed sample grid and fixed step sizes).

Formulation (deliberately NOT the heading form used by the C++ library)
----------------------------------------------------------------------
Path.  The lead point P (centre of unit 1's steered axle) is driven along a path made of
tangent-continuous segments, parametrised by the distance s travelled by P (monotone, also
while reversing).  Per segment: direction sign sigma (+1 forward, -1 reverse), facing
curvature kappa(u) = k0 + (k1 - k0) u / len (u = local arc length; constant for arcs, zero
for straights; "left" => kappa > 0 and "right" => kappa < 0 in either direction), facing
heading h(u) = h_start + sigma (k0 u + (k1 - k0) u^2 / (2 len))   (closed form), and
    dP/ds = sigma (cos h, sin h).
Straights and arcs: P(u) is evaluated in closed form.  Spirals: P is integrated as part of
the ODE state (its derivative is known in closed form); P is integrated in every segment,
so on straights/arcs the integrated P is compared with the closed form as an integrator
check.

Vehicle.  State = rear-axle positions R_j (Cartesian) of the units j = 1..N.  Front point
F_1 = P; for j >= 1 the hitch is H_j = R_j + lambda_j (F_j - R_j) / L_j and F_{j+1} = H_j.
No-slip rear axles give the vector tractrix equation
    dR_j/ds = ((F_j - R_j) . dF_j/ds) (F_j - R_j) / L_j^2,
    dF_{j+1}/ds = dH_j/ds = dR_j/ds + lambda_j (dF_j/ds - dR_j/ds) / L_j,
with dF_1/ds = dP/ds.  Nothing is renormalised: |F_j - R_j| = L_j is an invariant of the
exact flow and its numerical drift is reported by --check.  theta_j = atan2(F_j - R_j),
unwrapped so that it is continuous from its start value.

Initial state: all units aligned with the start heading h0 (or start.unit_headings_deg),
laid out behind P:  R_1 = P - L_1 e(theta_1),  F_{j+1} = R_j + lambda_j e(theta_j),
R_{j+1} = F_{j+1} - L_{j+1} e(theta_{j+1}).

Integrator.  Gragg-Bulirsch-Stoer: Gragg's modified midpoint rule with the step sequence
n = 2, 4, 6, ..., 2K on each macro step, followed by Aitken-Neville polynomial
extrapolation in (H/n)^2 to order 2K.  Fixed (non-adaptive) macro steps of at most HMAX
metres, aligned with every sample point, restarted at every segment boundary (the RHS is
only piecewise smooth in s).  All arithmetic in mpmath at mp.dps decimal digits.
  main  setting: dps = 40, HMAX = 0.25 m, K = 10 (order 20)   -> written to the CSVs
  check setting: dps = 60, HMAX = 0.125 m, K = 14 (order 28)  -> compared with --check
Decimal numbers in the TOML inputs are read exactly (tomllib parse_float -> mpf string
conversion), so e.g. 2.1 ft is 0.64008 m, not the binary double nearest to 2.1 times 0.3048.
That is a 1e-16-relative effect, far below any sensible double-precision test tolerance.

CSV: columns  s, lead_x, lead_y, lead_heading, axleJ_x, axleJ_y, headingJ (J = 1..N),
articulationJ (J = 1..N-1; headingJ - heading(J+1) wrapped to (-180, 180]).  Metres and
degrees.  Rows at s = 0, 0.5, 1.0, ... , every segment boundary and the path end.  Each mp
value is rounded to nearest double and printed with repr() (shortest round trip);
magnitudes below 1e-25 (pure rounding noise of quantities that are exactly zero, e.g.
cos 90 deg) are printed as 0.0.
"""

import argparse
import math
import os
import sys
import time
import tomllib

import mpmath
from mpmath import mp, mpf
from mpmath.libmp import to_float

HERE = os.path.dirname(os.path.abspath(__file__))
CASE_DIR = os.path.join(HERE, "cases")

# (csv file name, vehicle toml, path toml), paths relative to tests/data/reference/
CASES = [
    ("tractor_semi_right_turn.csv", "cases/sayers_tractor_semi.vehicle.toml", "cases/sayers_right_turn.path.toml"),
    ("doubles_spiral_turn.csv", "cases/sayers_doubles.vehicle.toml", "cases/doubles_spiral_turn.path.toml"),
    ("three_unit_s_curve.csv", "cases/metric_three_unit.vehicle.toml", "cases/s_curve.path.toml"),
    ("car_reverse_arc.csv", "cases/car.vehicle.toml", "cases/car_reverse.path.toml"),
    ("car_reverse_spiral.csv", "cases/car.vehicle.toml", "cases/car_reverse_spiral.path.toml"),
    ("car_gentle_reverse.csv", "cases/car.vehicle.toml", "cases/car_gentle_reverse.path.toml"),
    ("car_trailer_reverse.csv", "cases/car_trailer.vehicle.toml", "cases/trailer_reverse.path.toml"),
    ("tractrix.csv", "cases/tractrix.vehicle.toml", "cases/tractrix.path.toml"),
    ("bench_table1_180.csv", "cases/sayers_tractor_semi.vehicle.toml", "cases/sayers_180.path.toml"),
]

SETTINGS = {
    "main": {"dps": 40, "hmax": "0.25", "levels": 10},
    "check": {"dps": 60, "hmax": "0.125", "levels": 14},
}

SAMPLE_SPACING = "0.5"  # metres
FOOT = "0.3048"          # metres, exact by definition
PRINT_ZERO_BELOW = mpf("1e-25")


# ----------------------------------------------------------------------------- input

def unit_scale(units):
    if units == "m":
        return mpf(1)
    if units == "ft":
        return mpf(FOOT)
    raise ValueError("unknown units %r" % (units,))


def load_toml(relpath):
    with open(os.path.join(HERE, relpath), "rb") as f:
        return tomllib.load(f, parse_float=mpf)  # exact decimal -> mpf at current precision


def load_vehicle(relpath):
    d = load_toml(relpath)
    scale = unit_scale(d.get("units", "m"))
    wheelbases, hitches = [], []
    for u in d["unit"]:
        for key in ("name", "wheelbase", "width", "front_overhang", "length", "track"):
            if key not in u:
                raise ValueError("%s: unit missing required key %r" % (relpath, key))
        L = mpf(u["wheelbase"]) * scale
        if not L > 0:
            raise ValueError("%s: wheelbase must be positive" % relpath)
        wheelbases.append(L)
        hitches.append(mpf(u.get("hitch", 0)) * scale)
    return wheelbases, hitches


class Segment:
    """One path segment; u is the local arc length, 0 <= u <= length."""

    def __init__(self, kind, length, sigma, k0, k1):
        self.kind, self.length, self.sigma, self.k0, self.k1 = kind, length, sigma, k0, k1
        self.closed_form = kind in ("straight", "arc")
        # filled in by chaining:
        self.s0 = self.h0 = self.x0 = self.y0 = None

    def heading(self, u):
        dk = self.k1 - self.k0
        return self.h0 + self.sigma * (self.k0 * u + dk * u * u / (2 * self.length))

    def position(self, u):
        """Closed-form lead-point position (straights and arcs only)."""
        assert self.closed_form
        if self.k0 == 0:
            return (self.x0 + self.sigma * u * mp.cos(self.h0),
                    self.y0 + self.sigma * u * mp.sin(self.h0))
        h = self.heading(u)
        return (self.x0 + (mp.sin(h) - mp.sin(self.h0)) / self.k0,
                self.y0 + (mp.cos(self.h0) - mp.cos(h)) / self.k0)


def turn_sign(spec, relpath):
    t = spec.get("turn")
    if t == "left":
        return 1
    if t == "right":
        return -1
    raise ValueError("%s: turn must be 'left' or 'right', got %r" % (relpath, t))


def load_path(relpath):
    d = load_toml(relpath)
    scale = unit_scale(d.get("units", "m"))
    start = d.get("start", {})
    x0 = mpf(start.get("x", 0)) * scale
    y0 = mpf(start.get("y", 0)) * scale
    h0 = mp.radians(mpf(start.get("heading_deg", 0)))
    unit_headings = None
    if "unit_headings_deg" in start:
        unit_headings = [mp.radians(mpf(v)) for v in start["unit_headings_deg"]]
    segs = []
    for seg in d["segment"]:
        kinds = [k for k in ("straight", "arc", "spiral") if k in seg]
        if len(kinds) != 1:
            raise ValueError("%s: each segment needs exactly one of straight/arc/spiral" % relpath)
        kind = kinds[0]
        sigma = -1 if seg.get("reverse", False) else 1
        if kind == "straight":
            length = mpf(seg["straight"]) * scale
            k0 = k1 = mpf(0)
        elif kind == "arc":
            a = seg["arc"]
            radius = mpf(a["radius"]) * scale
            length = radius * mp.radians(mpf(a["angle_deg"]))
            k0 = k1 = turn_sign(a, relpath) / radius
        else:
            sp = seg["spiral"]
            sgn = turn_sign(sp, relpath)
            length = mpf(sp["length"]) * scale
            rf, rt = mpf(sp["radius_from"]), mpf(sp["radius_to"])
            k0 = mpf(0) if mp.isinf(rf) else sgn / (rf * scale)
            k1 = mpf(0) if mp.isinf(rt) else sgn / (rt * scale)
        if not length > 0:
            raise ValueError("%s: segment length must be positive" % relpath)
        segs.append(Segment(kind, length, sigma, k0, k1))
    return (x0, y0, h0, unit_headings), segs


# ----------------------------------------------------------------------------- ODE

def make_rhs(seg, wheelbases, hitches):
    """Right-hand side d/ds of the state [Px, Py, R1x, R1y, ..., RNx, RNy] on one segment."""
    n = len(wheelbases)
    L2 = [L * L for L in wheelbases]
    lam_over_L = [hitches[j] / wheelbases[j] for j in range(n)]
    sigma = seg.sigma

    def f(u, y):
        h = seg.heading(u)
        dFx, dFy = sigma * mp.cos(h), sigma * mp.sin(h)
        if seg.closed_form:
            Fx, Fy = seg.position(u)
        else:
            Fx, Fy = y[0], y[1]
        out = [dFx, dFy]
        for j in range(n):
            Rx, Ry = y[2 + 2 * j], y[3 + 2 * j]
            dx, dy = Fx - Rx, Fy - Ry
            a = (dx * dFx + dy * dFy) / L2[j]
            dRx, dRy = a * dx, a * dy
            out.append(dRx)
            out.append(dRy)
            if j + 1 < n:  # front point and its velocity for the next unit
                c = lam_over_L[j]
                Fx, Fy = Rx + c * dx, Ry + c * dy
                dFx, dFy = dRx + c * (dFx - dRx), dRy + c * (dFy - dRy)
        return out

    return f


def gbs_step(f, u0, y0, H, levels):
    """One Gragg-Bulirsch-Stoer step of size H, order 2*levels (fixed, no adaptivity)."""
    f0 = f(u0, y0)
    table = []  # table[i][k]
    for i in range(levels):
        n = 2 * (i + 1)
        h = H / n
        z_prev = y0
        z = [a + h * b for a, b in zip(y0, f0)]
        for m in range(1, n):
            fz = f(u0 + m * h, z)
            z_prev, z = z, [a + 2 * h * b for a, b in zip(z_prev, fz)]
        fz = f(u0 + H, z)
        row = [[(a + b + h * c) / 2 for a, b, c in zip(z, z_prev, fz)]]
        for k in range(1, i + 1):
            nk = 2 * (i - k + 1)
            denom = mpf(n * n) / (nk * nk) - 1
            row.append([a + (a - b) / denom for a, b in zip(row[k - 1], table[i - 1][k - 1])])
        table.append(row)
    return table[-1][-1]


# ----------------------------------------------------------------------------- driver

def wrap_deg(a):
    """Wrap degrees to (-180, 180]."""
    a = a - 360 * mp.floor(a / 360)      # [0, 360)
    if a > 180:
        a -= 360
    return a


def simulate(vehicle_rel, path_rel, setting, perturb=0):
    mp.dps = setting["dps"]
    hmax = mpf(setting["hmax"])
    levels = setting["levels"]
    wheelbases, hitches = load_vehicle(vehicle_rel)
    (x0, y0, h0, unit_headings), segs = load_path(path_rel)
    n = len(wheelbases)
    if unit_headings is None:
        unit_headings = [h0] * n
    if len(unit_headings) != n:
        raise ValueError("%s: unit_headings_deg needs %d entries" % (path_rel, n))
    unit_headings = [th + perturb for th in unit_headings]  # perturb: sensitivity check only

    # chain the segments: start s and start heading (closed form).  Start positions are
    # filled in during the integration (closed form after a straight/arc, integrated
    # end point after a spiral).
    s = mpf(0)
    h = h0
    for sg in segs:
        sg.s0, sg.h0 = s, h
        s += sg.length
        h = sg.heading(sg.length)
    total = s
    segs[0].x0, segs[0].y0 = x0, y0

    # sample grid: every SAMPLE_SPACING, every boundary, the end
    tol = mpf(10) ** (-(mp.dps // 2))
    bounds = [sg.s0 for sg in segs] + [total]
    grid = []
    k = 0
    step = mpf(SAMPLE_SPACING)
    while k * step < total:
        grid.append(k * step)
        k += 1
    pts = sorted(grid + bounds)
    samples = []
    for p in pts:
        if not samples or p - samples[-1] > tol:
            samples.append(p)

    # initial state
    state = [x0, y0]
    Fx, Fy = x0, y0
    for j in range(n):
        c, sn = mp.cos(unit_headings[j]), mp.sin(unit_headings[j])
        Rx, Ry = Fx - wheelbases[j] * c, Fy - wheelbases[j] * sn
        state += [Rx, Ry]
        Fx, Fy = Rx + hitches[j] * c, Ry + hitches[j] * sn

    prev_theta = list(unit_headings)
    rows = []
    diag = {"drift": [mpf(0)] * n, "p_closed_vs_integrated": mpf(0), "spiral_ends": []}

    def record(sg, u, st):
        if sg.closed_form:
            px, py = sg.position(u)
            err = max(abs(px - st[0]), abs(py - st[1]))
            diag["p_closed_vs_integrated"] = max(diag["p_closed_vs_integrated"], err)
        else:
            px, py = st[0], st[1]
        row = [sg.s0 + u, px, py, mp.degrees(sg.heading(u))]
        thetas = []
        Fx, Fy = px, py
        for j in range(n):
            Rx, Ry = st[2 + 2 * j], st[3 + 2 * j]
            dx, dy = Fx - Rx, Fy - Ry
            diag["drift"][j] = max(diag["drift"][j], abs(mp.sqrt(dx * dx + dy * dy) - wheelbases[j]))
            th = mp.atan2(dy, dx)
            th += 2 * mp.pi * mp.nint((prev_theta[j] - th) / (2 * mp.pi))
            prev_theta[j] = th
            thetas.append(th)
            row += [Rx, Ry, mp.degrees(th)]
            c = hitches[j] / wheelbases[j]
            Fx, Fy = Rx + c * dx, Ry + c * dy
        for j in range(n - 1):
            row.append(wrap_deg(mp.degrees(thetas[j] - thetas[j + 1])))
        rows.append(row)

    for idx, sg in enumerate(segs):
        if idx > 0:
            prev = segs[idx - 1]
            # start position of this segment: closed form of the previous one, or its
            # integrated end point if it was a spiral
            if prev.closed_form:
                sg.x0, sg.y0 = prev.position(prev.length)
            else:
                sg.x0, sg.y0 = state[0], state[1]
            state[0], state[1] = sg.x0, sg.y0
        f = make_rhs(sg, wheelbases, hitches)
        if idx == 0:
            record(sg, mpf(0), state)
        targets = [p - sg.s0 for p in samples if sg.s0 + tol < p <= sg.s0 + sg.length + tol]
        targets[-1] = sg.length  # land exactly on the boundary
        u = mpf(0)
        for ut in targets:
            nsub = int(mp.ceil((ut - u) / hmax - tol))
            H = (ut - u) / nsub
            for i in range(nsub):
                state = gbs_step(f, u + i * H, state, H, levels)
            u = ut
            record(sg, u, state)
        if not sg.closed_form:
            diag["spiral_ends"].append((sg, state[0], state[1]))
    return header(n), rows, diag, segs


def header(n):
    cols = ["s", "lead_x", "lead_y", "lead_heading"]
    for j in range(1, n + 1):
        cols += ["axle%d_x" % j, "axle%d_y" % j, "heading%d" % j]
    cols += ["articulation%d" % j for j in range(1, n)]
    return cols


def fmt(v):
    if abs(v) < PRINT_ZERO_BELOW:
        return "0.0"
    return repr(to_float(v._mpf_, rnd="n"))


def write_csv(name, cols, rows):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write(",".join(cols) + "\n")
        for r in rows:
            f.write(",".join(fmt(v) for v in r) + "\n")


def write_cases_txt():
    with open(os.path.join(HERE, "cases.txt"), "w", newline="\n") as f:
        for c in CASES:
            f.write(" ".join(c) + "\n")


# ----------------------------------------------------------------------------- checks

def spiral_end_by_quadrature(sg):
    """Independent spiral end point: mpmath.quad of sigma (cos h, sin h) over the segment."""
    ex = mp.quad(lambda u: mp.cos(sg.heading(u)), [0, sg.length / 2, sg.length])
    ey = mp.quad(lambda u: mp.sin(sg.heading(u)), [0, sg.length / 2, sg.length])
    return sg.x0 + sg.sigma * ex, sg.y0 + sg.sigma * ey


def tractrix_error(rows, L):
    """Classical tractrix (lead due north from the origin, unit starting due east)."""
    worst = mpf(0)
    for r in rows:
        s = r[0]
        Rx = -L / mp.cosh(s / L)
        Ry = s - L * mp.tanh(s / L)
        th = mp.degrees(mp.atan(mp.sinh(s / L)))
        worst = max(worst, abs(r[4] - Rx), abs(r[5] - Ry), abs(r[6] - th))
    return worst


def heading_form_rk4(vehicle_rel, path_rel, samples_s, du=1e-3):
    """Cross-check of the physics/sign conventions only: the *heading* form
    dtheta_j/ds = (n_j . v_Fj) / L_j, integrated with classical RK4 in double precision
    (state: P, theta_j; h in closed form).  Returns rows [Rx, Ry, theta_deg per unit] at
    the sample points (preceded by lead x, y); agreement is expected at the ~1e-10 level, not better."""
    mp.dps = SETTINGS["main"]["dps"]
    wb, hi = load_vehicle(vehicle_rel)
    (x0, y0, h0, uh), segs = load_path(path_rel)
    wb = [float(v) for v in wb]
    hi = [float(v) for v in hi]
    n = len(wb)
    th = [float(v) for v in (uh if uh is not None else [h0] * n)]
    sd = []  # float copies: s0, length, sigma, k0, k1, h0
    s, h = 0.0, float(h0)
    for sg in segs:
        L, k0, k1 = float(sg.length), float(sg.k0), float(sg.k1)
        sd.append((s, L, sg.sigma, k0, k1, h))
        s += L
        h += sg.sigma * (k0 * L + (k1 - k0) * L / 2)

    def rhs(seg, u, y):
        _, L, sig, k0, k1, hs = seg
        hh = hs + sig * (k0 * u + (k1 - k0) * u * u / (2 * L))
        vx, vy = sig * math.cos(hh), sig * math.sin(hh)
        out = [vx, vy]
        for j in range(n):
            c, sn = math.cos(y[2 + j]), math.sin(y[2 + j])
            w = (-sn * vx + c * vy) / wb[j]
            out.append(w)
            a = c * vx + sn * vy
            vx, vy = a * c - hi[j] * w * sn, a * sn + hi[j] * w * c
        return out

    y = [float(x0), float(y0)] + th
    rows = []

    def rec(y):
        r = [y[0], y[1]]
        Fx, Fy = y[0], y[1]
        for j in range(n):
            c, sn = math.cos(y[2 + j]), math.sin(y[2 + j])
            Rx, Ry = Fx - wb[j] * c, Fy - wb[j] * sn
            r += [Rx, Ry, math.degrees(y[2 + j])]
            Fx, Fy = Rx + hi[j] * c, Ry + hi[j] * sn
        rows.append(r)

    rec(y)
    targets = [float(v) for v in samples_s[1:]]
    ti = 0
    for seg in sd:
        s0, L = seg[0], seg[1]
        u = 0.0
        while ti < len(targets) and targets[ti] <= s0 + L + 1e-9:
            ut = min(targets[ti] - s0, L)
            m = max(1, int(math.ceil((ut - u) / du)))
            hstep = (ut - u) / m
            for i in range(m):
                uu = u + i * hstep
                k1 = rhs(seg, uu, y)
                k2 = rhs(seg, uu + hstep / 2, [a + hstep / 2 * b for a, b in zip(y, k1)])
                k3 = rhs(seg, uu + hstep / 2, [a + hstep / 2 * b for a, b in zip(y, k2)])
                k4 = rhs(seg, uu + hstep, [a + hstep * b for a, b in zip(y, k3)])
                y = [a + hstep / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
            u = ut
            rec(y)
            ti += 1
    return rows


def run_checks(name, vehicle_rel, path_rel, cols, rows_main, diag_main):
    mp.dps = SETTINGS["main"]["dps"]
    out = {}
    # 1. main vs check setting
    _, rows_chk, diag_chk, _ = simulate(vehicle_rel, path_rel, SETTINGS["check"])
    mp.dps = SETTINGS["check"]["dps"]
    assert len(rows_chk) == len(rows_main)
    worst_len, worst_ang = mpf(0), mpf(0)
    for ra, rb in zip(rows_main, rows_chk):
        for c, a, b in zip(cols, ra, rb):
            d = abs(a - b)
            if "heading" in c or "articulation" in c:
                worst_ang = max(worst_ang, d)
            else:
                worst_len = max(worst_len, d)
    out["main_vs_check_len_m"] = worst_len
    out["main_vs_check_angle_deg"] = worst_ang
    out["drift_main"] = max(diag_main["drift"])
    out["drift_check"] = max(diag_chk["drift"])
    out["p_closed_vs_integrated_main"] = diag_main["p_closed_vs_integrated"]
    # 2. spiral end points vs quadrature (at the check precision)
    sp = mpf(0)
    for sg, ex, ey in diag_chk["spiral_ends"]:
        qx, qy = spiral_end_by_quadrature(sg)
        sp = max(sp, abs(qx - ex), abs(qy - ey))
    out["spiral_end_vs_quad"] = sp if diag_chk["spiral_ends"] else None
    # 3. analytic tractrix
    if name == "tractrix.csv":
        out["tractrix_exact_main"] = tractrix_error(rows_main, mpf("2.85"))
    # 4. conditioning: perturb every initial unit heading by DELTA rad, report the largest
    #    resulting change of an axle position (m) or heading (rad), divided by DELTA
    mp.dps = SETTINGS["main"]["dps"]
    delta = mpf("1e-20")
    _, rows_p, _, _ = simulate(vehicle_rel, path_rel, SETTINGS["main"], perturb=delta)
    amp = mpf(0)
    for ra, rb in zip(rows_main, rows_p):
        for c, a, b in zip(cols, ra, rb):
            if c.startswith("axle"):
                amp = max(amp, abs(a - b) / delta)
            elif c.startswith("heading"):
                amp = max(amp, abs(mp.radians(a - b)) / delta)
    out["amplification_init_heading"] = amp
    # 5. physics cross-check with the heading formulation (double precision RK4)
    alt = heading_form_rk4(vehicle_rel, path_rel, [r[0] for r in rows_main])
    assert len(alt) == len(rows_main)
    worst = 0.0
    for ra, rb in zip(rows_main, alt):
        for j, v in enumerate(rb):  # lead_x, lead_y, then axle_x, axle_y, heading per unit
            worst = max(worst, abs(float(ra[1 + j + (j >= 2)]) - v))
    out["heading_form_rk4_double"] = mpf(worst)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--check", action="store_true", help="rerun at the check setting and report accuracy")
    ap.add_argument("--only", help="only this case (CSV name, with or without .csv)")
    args = ap.parse_args()
    write_cases_txt()
    t_all = time.time()
    for name, veh, path in CASES:
        if args.only and args.only not in (name, name[:-4]):
            continue
        t0 = time.time()
        cols, rows, diag, _ = simulate(veh, path, SETTINGS["main"])
        write_csv(name, cols, rows)
        msg = "%-28s %4d rows  %6.1f s" % (name, len(rows), time.time() - t0)
        if args.check:
            res = run_checks(name, veh, path, cols, rows, diag)
            msg += "\n    " + "\n    ".join(
                "%-28s %s" % (k, "n/a" if v is None else mpmath.nstr(v, 3)) for k, v in res.items())
        print(msg, flush=True)
    print("total %.1f s" % (time.time() - t_all))


if __name__ == "__main__":
    main()

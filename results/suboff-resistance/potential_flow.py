#!/usr/bin/env python3
"""Inviscid surface pressure of the SUBOFF bare hull by an axisymmetric source-ring method.

An independent check of the forebody C_p (surface_distribution.py): the computed RANS
suction on the forebody is 0.03 to 0.07 stronger than the AFF-1 taps. On the forebody the
boundary layer is thin, so potential flow should give nearly the RANS C_p. If it does, the
RANS solution is what the Groves hull does in a uniform stream, and the difference lies in
the taps (their reference pressure) or the hull; if it does not, the RANS solution is off.

Method: a desingularised source method (Cao, Schultz & Beck 1991). N source rings sit
inside the body, each a distance `depth` x (local panel length) below a surface
collocation point along the inward normal. The N strengths make the normal velocity zero
at the N collocation points. A ring's velocity is the integral of point sources over its
circumference, taken by the trapezoidal rule in the azimuth, which converges exponentially
for a periodic integrand away from the ring. The surface speed is then evaluated at the
collocation points, and C_p = 1 - (|V| / U)^2.

Checks, run first: the sphere (C_p = 1 - 9/4 sin^2 theta) and the 6:1 spheroid (Lamb:
surface speed from the axial added-mass coefficient alpha0), both to the printed accuracy.

    python3 results/suboff-resistance/potential_flow.py [N]      # N rings, default 240

writes potential-flow.json beside this script: the taps' inviscid C_p beside the measured
and the RANS values of surface-distribution.json (if present). Standard library only.
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from surface_distribution import CP_TAPS, at  # noqa: E402  (the taps and their interpolation)
FT = 0.3048
L_OA = 14.291666 * FT
RMAX = 5.0 / 6.0 * FT


def suboff_radius(x):
    """Groves et al. 1989 Table 1 (reference.md 1.1), x from the nose in m."""
    xf = x / FT
    if xf <= 0:
        return 0.0
    if xf < 3.333333:
        a = 0.3 * xf - 1
        poly = 1.126395101 * xf * a ** 4 + 0.442874707 * xf * xf * a ** 3 + 1 - a ** 4 * (1.2 * xf + 1)
        return RMAX * max(poly, 0.0) ** (1 / 2.1)
    if xf <= 10.645833:
        return RMAX
    if xf <= 13.979167:
        rh, k0, k1 = 0.1175, 10.0, 44.6244
        e = (13.979167 - xf) / 3.333333
        v = (rh * rh + rh * k0 * e ** 2 + (20 - 20 * rh * rh - 4 * rh * k0 - k1 / 3) * e ** 3
             + (-45 + 45 * rh * rh + 6 * rh * k0 + k1) * e ** 4 + (36 - 36 * rh * rh - 4 * rh * k0 - k1) * e ** 5
             + (-10 + 10 * rh * rh + rh * k0 + k1 / 3) * e ** 6)
        return RMAX * math.sqrt(max(v, 0.0))
    if xf < 14.291667:
        return 0.1175 * RMAX * math.sqrt(max(1 - (3.2 * xf - 44.733333) ** 2, 0.0))
    return 0.0


def meridian(n, length, radius, stretch=None):
    """n+1 points along the meridian, clustered at both ends (cosine in x)."""
    pts = []
    for i in range(n + 1):
        t = i / n
        x = length * 0.5 * (1 - math.cos(math.pi * t)) if stretch is None else stretch(t)
        pts.append((x, radius(x)))
    return pts


def panels(pts):
    """Collocation points (panel midpoints on the body), unit outward normals, lengths."""
    out = []
    for (x0, r0), (x1, r1) in zip(pts, pts[1:]):
        dx, dr = x1 - x0, r1 - r0
        ln = math.hypot(dx, dr)
        # midpoint on the straight panel: close enough for the collocation (the panels are short);
        # normal (n_x, n_r) = (-dr, dx)/ln points outward for x increasing along the top meridian
        out.append(((x0 + x1) / 2, (r0 + r1) / 2, -dr / ln, dx / ln, ln))
    return out


def ring_velocity(x, r, xs, rs, m=None):
    """(u_x, u_r) at (x, r, azimuth 0) of a ring source of unit volume flux at (xs, rs).

    The trapezoidal rule in the azimuth with enough points to resolve the integrand's peak,
    whose width is the distance from the ring over its radius (at least 8 points across it).
    """
    if m is None:
        dist = math.hypot(x - xs, r - rs)
        m = min(2048, max(32, int(math.ceil(8 * 2 * math.pi * rs / max(dist, 1e-12)))))
    ux = ur = 0.0
    for k in range(m):
        th = 2 * math.pi * (k + 0.5) / m
        c, s = math.cos(th), math.sin(th)
        dx, dy, dz = x - xs, r - rs * c, -rs * s
        d2 = dx * dx + dy * dy + dz * dz
        w = 1.0 / (d2 * math.sqrt(d2))
        ux += dx * w
        ur += dy * w
    f = 1.0 / (4 * math.pi * m)
    return ux * f, ur * f


def solve(a, b):
    """Gaussian elimination with partial pivoting."""
    n = len(b)
    a = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(a[i][c]))
        a[c], a[p] = a[p], a[c]
        piv = a[c][c]
        for i in range(c + 1, n):
            f = a[i][c] / piv
            if f:
                ri, rc = a[i], a[c]
                for j in range(c, n + 1):
                    ri[j] -= f * rc[j]
    x = [0.0] * n
    for i in range(n - 1, -1, -1):
        x[i] = (a[i][n] - sum(a[i][j] * x[j] for j in range(i + 1, n))) / a[i][i]
    return x


def surface_cp(pts, depth=1.0, m=None):
    """C_p at the panel midpoints of a closed body of revolution in a unit stream along +x."""
    pan = panels(pts)
    src = []
    for (x, r, nx, nr, ln) in pan:
        d = depth * ln
        xs, rs = x - d * nx, r - d * nr
        src.append((xs, max(rs, 1e-9 * ln)))
    # velocity of every ring at every collocation point, for the normal condition and then
    # for the surface speed
    V = [[ring_velocity(x, r, xs, rs, m) for (xs, rs) in src] for (x, r, nx, nr, ln) in pan]
    A = [[ux * nx + ur * nr for (ux, ur) in row] for row, (x, r, nx, nr, ln) in zip(V, pan)]
    q = solve(A, [-nx for (x, r, nx, nr, ln) in pan])
    cps = []
    for row, (x, r, nx, nr, ln) in zip(V, pan):
        ux = 1.0 + sum(qj * vx for (vx, vr), qj in zip(row, q))
        ur = sum(qj * vr for (vx, vr), qj in zip(row, q))
        cps.append((x, r, 1 - (ux * ux + ur * ur)))
    return cps, sum(q)


def check(name, pts, exact, tol):
    cps, total = surface_cp(pts)
    worst = max(abs(cp - exact(x, r)) for x, r, cp in cps)
    print(f"check {name}: {len(cps)} panels, worst |C_p - exact| {worst:.4f}, net source {total:+.1e}")
    if worst > tol:
        sys.exit(f"check {name}: expected C_p within {tol} of the exact solution, found {worst:.4f}")
    return worst


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 240
    # sphere of radius 1 (x from 0 to 2): C_p = 1 - 9/4 sin^2(theta)
    sph = meridian(120, 2.0, lambda x: math.sqrt(max(0.0, 1 - (x - 1) ** 2)))
    w_s = check("sphere", sph, lambda x, r: 1 - 2.25 * (r * r), 0.01)
    # 6:1 prolate spheroid: surface speed U (1 + k) ... Lamb: u_t = U (1 + a0/(2-a0)) cos(angle) form;
    # exact: V_s = U (2/(2-alpha0)) * (dx/ds) on the meridian (the surface speed of a prolate spheroid)
    a, b = 3.0, 0.5
    e = math.sqrt(1 - b * b / (a * a))
    alpha0 = 2 * (1 - e * e) / e ** 3 * (0.5 * math.log((1 + e) / (1 - e)) - e)
    sp = meridian(160, 2 * a, lambda x: b * math.sqrt(max(0.0, 1 - ((x - a) / a) ** 2)))

    def spheroid_cp(x, r):
        # tangent direction of the meridian at (x, r): (dx, dr) proportional to (a^2 r, -b^2 (x - a))
        tx, tr = a * a * r, -b * b * (x - a)
        cos_t = tx / math.hypot(tx, tr)
        return 1 - (2 / (2 - alpha0) * cos_t) ** 2
    w_p = check("6:1 spheroid", sp, spheroid_cp, 0.01)
    # SUBOFF: clustered at the nose (the steep suction) and the tail
    pts = meridian(n, L_OA, suboff_radius)
    cps, total = surface_cp(pts)
    rans = {}
    sd = os.path.join(HERE, "surface-distribution.json")
    if os.path.exists(sd):
        runs = json.load(open(sd))["runs"]
        if "aff1-fine-Re1.2e7" in runs:
            rans = {e["tap"]: e["computed"] for e in runs["aff1-fine-Re1.2e7"]["cp"]}

    rows = []
    print(f"SUBOFF: {len(cps)} panels, net source {total:+.1e}, C_p minimum on the forebody "
          f"{min(cp for x, r, cp in cps if x < 0.3 * L_OA):.4f}")
    print(f"{'tap':5s} {'x/L':>7s} {'measured':>9s} {'potential':>9s} {'RANS fine':>9s}")
    stations = [(x / L_OA, r, cp) for x, r, cp in cps]
    for tap, xl, measured in CP_TAPS:
        row = {"tap": tap, "x_L": xl, "measured": measured, "potential": round(at(stations, xl, 2), 4),
               "rans_fine": rans.get(tap)}
        rows.append(row)
        print(f"{tap:5s} {xl:7.4f} {row['measured']:9.4f} {row['potential']:9.4f} "
              f"{(row['rans_fine'] if row['rans_fine'] is not None else float('nan')):9.4f}")
    out = {"what": __doc__.split("\n\n")[0], "panels": len(cps), "checks_worst_abs_cp_error": {"sphere": w_s,
           "spheroid_6_1": w_p}, "taps": rows,
           "forebody_cp": [[round(x / L_OA, 5), round(cp, 5)] for x, r, cp in cps if x < 0.3 * L_OA]}
    with open(os.path.join(HERE, "potential-flow.json"), "w") as f:
        json.dump(out, f, indent=1)
    print("written to", os.path.join(HERE, "potential-flow.json"))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The axial flow where the SUBOFF stern planes take their inflow, on the snapped hull of
the OpenFOAM AFF-8 runs and on the native solver's body-fitted hull.

The actuator surfaces sample each strip's inflow one and a quarter chords ahead of the
hinge, at the strip's own distance from the wall (cfd/README.md "Inflow sampling"). This
script takes the axial velocity at that station (x = 3.617 m from the nose: 1.25 mean
chords ahead of the hinge at 3.8607 m) against the distance from the wall:

* OpenFOAM: the `sets` function object (`postProcess -dict system/sternInflow`, which this
  script writes) along radial lines at the station, one each towards the starboard and
  port sternplanes (undeflected in the rudder runs) and towards the lower rudder, on each
  case's latest time.
* native: the VTK field file of a `freerun cfd run` (native/tow-bare-vtk.json): the value
  of the cell whose meridian quadrilateral holds each point of a radial line at the
  station, averaged over the azimuths (the bare hull's flow is axisymmetric).

The strips' wall distances are their centres' normal distances from the tail cone at the
hinge (where `wall_following` puts the sample). The actuator samples each strip one of its
own chords ahead of its leading edge (x = 3.583 to 3.658 m); here one station stands for
all four. OpenFOAM's profiles are of the last iteration, not means over a window.

    python3 results/openfoam-appended/stern_inflow.py --native out/suboff-bare-tow-vtk/fields.vtk \
        --foam planes_L6=/tmp/of-rudder-p6/cases/rudder_dr10 ... > table.md

writes stern-inflow.json: u/U at the four strips' wall distances, and the strips'
chord-weighted mean (u/U)^2, the factor by which the boundary layer scales a strip-theory
plane's load.
"""
import argparse
import bisect
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "suboff-resistance"))
from actuator_vs_resolved import ROOT, SPAN, TIP, U  # noqa: E402  (the planform and the speed)
from potential_flow import suboff_radius as hull_radius  # noqa: E402  (Groves et al. 1989, x from the nose in m)

HINGE = 3.8607
STATIONS = {"sampling": HINGE - 1.25 * 0.1951, "hinge": HINGE}  # x from the nose, m
STRIP_SPAN = [SPAN * (i + 0.5) / 4 for i in range(4)]  # each strip centre's distance from the root, along the span
STRIP_CHORD = [ROOT + (TIP - ROOT) * (i + 0.5) / 4 for i in range(4)]


def interpolate(profile, d):
    ds = [p[0] for p in profile]
    i = bisect.bisect_left(ds, d)
    if i == 0 or i == len(ds):
        return None
    (d0, u0), (d1, u1) = profile[i - 1], profile[i]
    return u0 + (u1 - u0) * (d - d0) / (d1 - d0)


def foam_profiles(case, station):
    """u/U against the wall distance along three radial lines at the station, sampled by
    OpenFOAM's `sets` function object (cellPoint interpolation) on the case's latest time."""
    env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
    X = STATIONS[station]
    R = hull_radius(X)
    a, b = R - 0.02, R + 0.30
    # mesh axes: x aft from the nose, y starboard, z up (body z down). At the sampling
    # station the lines run towards the planes; at the hinge they run between them (45 deg)
    c = math.sqrt(0.5)
    lines = ({"starboard": (1, 0), "port": (-1, 0), "lower": (0, -1)} if station == "sampling"
             else {"lower_starboard": (c, -c), "lower_port": (-c, -c)})
    sets = "".join("            %s { type uniform; axis distance; nPoints 200; start (%.6f %.6f %.6f); "
                   "end (%.6f %.6f %.6f); }\n" % (n, X, a * ey, a * ez, X, b * ey, b * ez)
                   for n, (ey, ez) in lines.items())
    with open(os.path.join(case, "system", "sternInflow"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object sternInflow; }\n"
                "functions\n{\n    sternInflow\n    {\n        type sets;\n        libs (\"libsampling.so\");\n"
                "        interpolationScheme cellPoint;\n        setFormat raw;\n        fields (U);\n"
                "        sets\n        (\n%s        );\n    }\n}\n" % sets)
    subprocess.run(["postProcess", "-latestTime", "-fields", "(U)", "-dict", "system/sternInflow"], cwd=case, env=env,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = os.path.join(case, "postProcessing", "sternInflow")
    latest = max(os.listdir(base), key=float)
    if float(latest) <= 0:
        raise SystemExit("stern_inflow.py: %s: expected a solved case (a time after 0), found only the initial "
                         "field; run its run.sh first" % case)
    out = {}
    for name in lines:
        rows = [[float(v) for v in line.split()] for line in open(os.path.join(base, latest, name + "_U.xy")) if line.strip()]
        # distance along the line -> normal distance from the wall; mesh x velocity is the water's aftward speed
        out[name] = sorted((wall_distance(X, a + s), ux / U) for s, ux, _, _ in rows if a + s > R)
    return out


def wall_distance(x, r):
    """Normal distance from (x, r) in the meridian plane to the hull's afterbody curve."""
    best = float("inf")
    for k in range(-400, 401):
        xp = x + 0.25 * k / 400
        best = min(best, math.hypot(x - xp, r - hull_radius(xp)))
    return best


# each strip centre's normal distance from the tail cone at the hinge: the distance at which
# `wall_following` samples it, and at which the plane's own strip stands
STRIP_D = [wall_distance(HINGE, hull_radius(HINGE) + d) for d in STRIP_SPAN]


def native_profile(vtk, X):
    """u/U at (X, r) along the radial line: the value of the hexahedral cell whose meridian
    quadrilateral holds the point, averaged over the azimuths (the flow is axisymmetric)."""
    lines = open(vtk).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    npts = int(lines[i].split()[1])
    pts = [tuple(map(float, lines[i + 1 + k].split())) for k in range(npts)]
    j = next(k for k, l in enumerate(lines) if l.startswith("CELLS"))
    ncells = int(lines[j].split()[1])
    m = next(k for k, l in enumerate(lines) if l.startswith("VECTORS U"))
    radii = [hull_radius(X) + 0.0025 * k for k in range(1, 81)]
    hits = {r: [] for r in radii}
    for k in range(ncells):
        v = list(map(int, lines[j + 1 + k].split()))
        if v[0] != 8:  # the polyhedra on the axis
            continue
        mer = [(pts[n][0], math.hypot(pts[n][1], pts[n][2])) for n in v[1:]]
        xs = [p[0] for p in mer]
        if not min(xs) <= X <= max(xs):
            continue
        # the meridian quad: the four distinct (x, r) corners, in order around the quad
        # corners that coincide in the meridian plane to the file's precision are one corner
        tol = 1e-6 * (max(xs) - min(xs) + max(p[1] for p in mer) - min(p[1] for p in mer))
        quad = []
        for p in mer:
            if all(abs(p[0] - q[0]) + abs(p[1] - q[1]) > tol for q in quad):
                quad.append(p)
        if len(quad) != 4:
            continue
        cx, cr = sum(p[0] for p in quad) / 4, sum(p[1] for p in quad) / 4
        quad.sort(key=lambda p: math.atan2(p[1] - cr, p[0] - cx))
        for r in radii:
            inside, sgn = True, 0
            for a in range(4):
                (x0, r0), (x1, r1) = quad[a], quad[(a + 1) % 4]
                c = (x1 - x0) * (r - r0) - (r1 - r0) * (X - x0)
                if c != 0:
                    if sgn == 0:
                        sgn = 1 if c > 0 else -1
                    elif (c > 0) != (sgn > 0):
                        inside = False
                        break
            if inside:
                hits[r].append(float(lines[m + 1 + k].split()[0]) / U)
    return sorted((wall_distance(X, r), sum(h) / len(h)) for r, h in hits.items() if h)


def summary(profile):
    """u/U at the strips' wall distances and the chord-weighted mean (u/U)^2 (a strip's load
    goes with its chord times its dynamic pressure)."""
    u = [interpolate(profile, d) for d in STRIP_D]
    ok = all(v is not None for v in u)
    m = sum(c * v * v for c, v in zip(STRIP_CHORD, u)) / sum(STRIP_CHORD) if ok else None
    return {"u_over_U_at_strips": u, "chord_weighted_mean_u2_over_U2": m}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--native", required=True, help="fields.vtk of the native bare-hull tow")
    ap.add_argument("--foam", action="append", default=[], help="LABEL=CASE_DIR")
    ap.add_argument("-o", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "stern-inflow.json"))
    a = ap.parse_args()
    out = {"description": __doc__.split("\n\n")[0], "stations_x_from_nose_m": STATIONS,
           "hull_radius_m": {k: hull_radius(x) for k, x in STATIONS.items()}, "strip_wall_distance_m": STRIP_D,
           "strip_chord_m": STRIP_CHORD,
           "native_bare_tow": {k: summary(native_profile(a.native, x)) for k, x in STATIONS.items()},
           "openfoam": {}}
    for spec in a.foam:
        label, case = spec.split("=", 1)
        out["openfoam"][label] = {st: {k: summary(p) for k, p in foam_profiles(case, st).items()} for st in STATIONS}
    json.dump(out, open(a.o, "w"), indent=1)
    open(a.o, "a").write("\n")
    print("Axial velocity u/U at the stern-plane strips' wall distances %s m, 1.25 mean chords ahead of the "
          "hinge (the actuator surfaces' sampling station, taken at one x for all strips) and at the hinge; last "
          "column the strips' chord-weighted mean (u/U)^2. OpenFOAM: the cases' last iteration.\n"
          % ", ".join("%.4f" % d for d in STRIP_D))
    print("| station (x from nose, hull radius) | hull, line | strip 1 | strip 2 | strip 3 | strip 4 | mean (u/U)^2 |")
    print("|---|---|---|---|---|---|---|")

    def row(st, name, s):
        u = ["%.3f" % v if v is not None else "" for v in s["u_over_U_at_strips"]]
        m = "%.3f" % s["chord_weighted_mean_u2_over_U2"] if s["chord_weighted_mean_u2_over_U2"] is not None else ""
        print("| %s (%.3f m, %.4f m) | %s | %s | %s |" % (st, STATIONS[st], hull_radius(STATIONS[st]), name,
                                                         " | ".join(u), m))
    for st in STATIONS:
        row(st, "native body-fitted bare hull (tow)", out["native_bare_tow"][st])
        for label, sts in out["openfoam"].items():
            for side, s in sts[st].items():
                row(st, "OpenFOAM %s, towards %s" % (label, side.replace("_", " ")), s)


if __name__ == "__main__":
    main()

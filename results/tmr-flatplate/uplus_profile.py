#!/usr/bin/env python3
"""u+ against y+ at x = 0.97008 from a plate run's fields.vtk and wall.csv, against Spalding's law of
the wall (kappa 0.41, B 5.0; the resource's u+y+theory.dat "spal2") and the resource's profile for the
model (flatplate_u+y+_rsme.dat for SSG/LRR-omega, flatplate_u+y+_sstv.dat for SST; CFL3D, first zone).
u_tau from the wall shear of the plate face nearest x = 0.97008; the column of cells above it.

Usage: uplus_profile.py RUN_DIR/CASE_NAME [rsme|sstv]   prints the profile and a JSON line with the
largest deviations for 30 < y+ < 300 (the log layer at Re_x 4.85e6)."""
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SHARED = os.environ.get("FREERUN_TMR_DATA", os.path.join(os.path.dirname(ROOT), "shared", "data", "tmr-flatplate"))
NU = 2e-7
X0 = 0.97008


def spalding_uplus(yp, kappa=0.41, B=5.0):
    lo, hi = 0.0, 100.0
    for _ in range(200):
        u = 0.5 * (lo + hi)
        ku = kappa * u
        y = u + math.exp(-kappa * B) * (math.exp(ku) - 1 - ku - ku * ku / 2 - ku ** 3 / 6)
        lo, hi = (u, hi) if y < yp else (lo, u)
    return 0.5 * (lo + hi)


def tmr_profile(tag):
    pts, zones = [], 0
    for line in open(os.path.join(SHARED, "flatplate_u+y+_%s.dat" % tag)):
        s = line.strip().lower()
        if s.startswith("zone"):
            zones += 1
            continue
        try:
            a, b = map(float, s.split()[:2])
        except ValueError:
            continue
        if zones == 1:
            pts.append((a, b))
    return pts


def interp(pts, ly):
    for (a0, b0), (a1, b1) in zip(pts, pts[1:]):
        if a0 <= ly <= a1:
            return b0 + (ly - a0) / (a1 - a0) * (b1 - b0)
    return float("nan")


def read_vtk(path):
    with open(path) as f:
        tok = f.read().split("\n")
    i = 0
    pts, cells, U = [], [], []
    while i < len(tok):
        line = tok[i].split()
        if line[:1] == ["POINTS"]:
            n = int(line[1])
            pts = [tuple(map(float, tok[i + 1 + k].split())) for k in range(n)]
            i += n
        elif line[:1] == ["CELLS"]:
            n = int(line[1])
            cells = [list(map(int, tok[i + 1 + k].split()))[1:] for k in range(n)]
            i += n
        elif line[:2] == ["VECTORS", "U"]:
            U = [tuple(map(float, tok[i + 1 + k].split())) for k in range(len(cells))]
            i += len(cells)
        i += 1
    centres = []
    for c in cells:
        xs = [pts[v] for v in c]
        centres.append(tuple(sum(p[d] for p in xs) / len(xs) for d in range(3)))
    return centres, U


def main():
    case = sys.argv[1]
    tag = sys.argv[2] if len(sys.argv) > 2 else "rsme"
    rows = list(csv.DictReader(open(os.path.join(case, "wall.csv"))))
    best = min(rows, key=lambda r: abs(float(r["x_m"]) - X0))
    xw, tau = float(best["x_m"]), float(best["tau_w_m2ps2"])
    ut = math.sqrt(tau)
    centres, U = read_vtk(os.path.join(case, "fields.vtk"))
    col = sorted((c[1], u[0]) for c, u in zip(centres, U) if abs(c[0] - xw) < 1e-9 + 1e-6 * abs(xw) or abs(c[0] - xw) < 1e-7)
    if not col:  # the cell centres' x differ from the face centre's by round-off of the vertex mean
        dx = min(abs(c[0] - xw) for c in centres)
        col = sorted((c[1], u[0]) for c, u in zip(centres, U) if abs(c[0] - xw) <= dx * (1 + 1e-6) + 1e-12)
    ref = tmr_profile(tag)
    worst_s = worst_t = 0.0
    n = 0
    print("x = %.5f, u_tau = %.6f, c_f = %.7f" % (xw, ut, 2 * tau))
    print("%10s %8s %9s %8s %9s %8s" % ("y+", "u+", "Spalding", "dev %", "TMR", "dev %"))
    for y, u in col:
        yp, up = y * ut / NU, u / ut
        s, t = spalding_uplus(yp), interp(ref, math.log10(yp))
        print("%10.3f %8.3f %9.3f %+8.2f %9.3f %+8.2f" % (yp, up, s, 100 * (up / s - 1), t, 100 * (up / t - 1)))
        if 30 < yp < 300:
            n += 1
            worst_s = max(worst_s, abs(up / s - 1))
            worst_t = max(worst_t, abs(up / t - 1))
    print(json.dumps({"case": os.path.basename(case), "x": xw, "log_layer_cells": n,
                      "max_dev_spalding_pct": round(100 * worst_s, 3), "max_dev_tmr_pct": round(100 * worst_t, 3),
                      "tmr_profile": "flatplate_u+y+_%s.dat" % tag}))


if __name__ == "__main__":
    main()

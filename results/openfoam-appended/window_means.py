#!/usr/bin/env python3
"""Mean and band (min, max) of the forces of an OpenFOAM AFF-8 case over the iterations
after FROM, per part and total, in body axes (x forward, y starboard, z down: X = -x_mesh,
Y = y_mesh, Z = -z_mesh, moments alike; about the reference point 2.013 m aft of the nose).
For runs whose steady solution does not settle (the record's settle check refuses them).

    python3 results/openfoam-appended/window_means.py CASE_DIR FROM > table.md
"""
import os
import re
import sys

case, start = sys.argv[1], float(sys.argv[2])
parts = ["hull", "sail", "upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"]
sign = [-1, 1, -1]


def table(fo, what):
    rows = []
    for line in open(os.path.join(case, "postProcessing", fo, "0", what + ".dat")):
        if line.startswith("#"):
            continue
        v = [float(x) for x in re.sub(r"[()]", " ", line).split()]
        if v[0] > start:
            rows.append(v)
    return rows


def stats(rows, col):
    xs = [r[col] for r in rows]
    return sum(xs) / len(xs), min(xs), max(xs)


def neg(m):
    return -m[0], -m[2], -m[1]


def fmt(m):
    return "%.2f [%.2f, %.2f]" % m


print("Forces of %s over iterations %g to %g (mean [min, max] of the window), body axes.\n"
      % (case, start, table("forces", "force")[-1][0]))
print("| part | drag = -X (N) | pressure drag (N) | viscous drag (N) | Y (N) | Z (N) | K (N m) | M (N m) | N (N m) |")
print("|---|---|---|---|---|---|---|---|---|")
for fo, name in [("forces_" + p, p) for p in parts] + [("forces", "**total**")]:
    f, m = table(fo, "force"), table(fo, "moment")
    # drag = mesh +x force (the water passes aft); body X = -drag
    d = stats(f, 1), stats(f, 4), stats(f, 7)
    Y, Z = stats(f, 2), neg(stats(f, 3))
    K, M, N = neg(stats(m, 1)), stats(m, 2), neg(stats(m, 3))
    print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (name, fmt(d[0]), fmt(d[1]), fmt(d[2]), fmt(Y), fmt(Z),
                                                         fmt(K), fmt(M), fmt(N)))

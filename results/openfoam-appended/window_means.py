#!/usr/bin/env python3
"""Mean and band (min, max) of the forces of an OpenFOAM AFF-8 case over the iterations
after FROM, per part and total, in body axes (x forward, y starboard, z down: X = -x_mesh,
Y = y_mesh, Z = -z_mesh, moments alike; about the reference point 2.013 m aft of the nose).
For runs whose steady solution does not settle (the record's settle check refuses them).

    python3 results/openfoam-appended/window_means.py CASE_DIR FROM > table.md

`window(case, start)` gives the same numbers to other scripts (actuator_vs_resolved.py).
"""
import os
import re
import sys

PARTS = ["hull", "sail", "upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"]


def table(case, fo, what, start):
    rows = []
    for line in open(os.path.join(case, "postProcessing", fo, "0", what + ".dat")):
        if line.startswith("#"):
            continue
        v = [float(x) for x in re.sub(r"[()]", " ", line).split()]
        if v[0] > start:
            rows.append(v)
    return rows


def stats(rows, col, sign=1):
    xs = [sign * r[col] for r in rows]
    return sum(xs) / len(xs), min(xs), max(xs)


def parts_present(case):
    return [p for p in PARTS if os.path.isdir(os.path.join(case, "postProcessing", "forces_" + p))]


def window(case, start):
    """{part or "total": {"drag", "pressure_drag", "viscous_drag", "X", "Y", "Z", "K", "M", "N"}:
    (mean, min, max)} over the iterations after `start`, body axes; "last_iteration" too."""
    out = {}
    for fo, name in [("forces_" + p, p) for p in parts_present(case)] + [("forces", "total")]:
        f, m = table(case, fo, "force", start), table(case, fo, "moment", start)
        # drag = mesh +x force (the water passes aft); body X = -drag
        q = {"drag": stats(f, 1), "pressure_drag": stats(f, 4), "viscous_drag": stats(f, 7)}
        q["X"] = stats(f, 1, -1)
        q["Y"], q["Z"] = stats(f, 2), stats(f, 3, -1)
        q["K"], q["M"], q["N"] = stats(m, 1, -1), stats(m, 2), stats(m, 3, -1)
        out[name] = q
    out["last_iteration"] = table(case, "forces", "force", start)[-1][0]
    return out


def fmt(m):
    return "%.2f [%.2f, %.2f]" % m


if __name__ == "__main__":
    case, start = sys.argv[1], float(sys.argv[2])
    w = window(case, start)
    print("Forces of %s over iterations %g to %g (mean [min, max] of the window), body axes.\n"
          % (case, start, w["last_iteration"]))
    print("| part | drag = -X (N) | pressure drag (N) | viscous drag (N) | Y (N) | Z (N) | K (N m) | M (N m) | N (N m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in parts_present(case) + ["total"]:
        q = w[name]
        print("| %s | %s |" % ("**total**" if name == "total" else name,
                               " | ".join(fmt(q[k]) for k in ["drag", "pressure_drag", "viscous_drag", "Y", "Z", "K", "M", "N"])))

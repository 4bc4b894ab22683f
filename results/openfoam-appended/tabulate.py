#!/usr/bin/env python3
"""Tables of the AFF-8 OpenFOAM records: total and per-part forces (body axes, x forward,
y starboard, z down; moments about the reference point 2.013 m aft of the nose).

    python3 results/openfoam-appended/tabulate.py CAMPAIGN_DIR > results/openfoam-appended/forces.md
"""
import json
import os
import sys

d = sys.argv[1]
camp = json.load(open(os.path.join(d, "campaign.json")))
tank = 102.3  # N, Liu & Huang 1998 Table 14 configuration 8 at 5.93 kn (reference.md 2.1)
walltimes = {}
wt = os.path.join(d, "wall-times.txt")
if os.path.exists(wt):
    for line in open(wt):
        f = dict(x.split("=") for x in line.split()[1:])
        walltimes[line.split()[0]] = f
print("# AFF-8 (hull + sail + 4 stern planes) with the OpenFOAM backend\n")
print("Records of `%s` (programme `%s`), written by tabulate.py.\n" % (d, camp["programme_file"]))
for name in camp["records"]:
    r = json.load(open(os.path.join(d, name + ".json")))
    p = r["producer"]
    rows = open(os.path.join(d, name + ".csv")).read().split("\n")
    head = rows[0].split(",")
    last = dict(zip(head, [float(x) for x in rows[-2].split(",")] if rows[-1] == "" else rows[-1].split(",")))
    print("## %s\n" % name)
    print("test %s; mesh %s, %d cells (snappyHexMesh); %s iterations; simpleFoam clock time %.0f s; "
          % (json.dumps(r["test"]), p["mesh"]["label"], p["mesh"]["cells"], p.get("iterations"), p["clock_time_s"]), end="")
    if name in walltimes:
        print("wall time of run.sh (mesh + solve) %s s; " % walltimes[name]["wall_s"], end="")
    print("deflections (deg) %s.\n" % json.dumps(p.get("plane_deflection_deg", {})))
    print("| part | X (N) | drag (N) | of which pressure | of which viscous | Y (N) | Z (N) | K (N m) | M (N m) | N (N m) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    tot = {k: 0.0 for k in ["X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm", "X_pressure_N", "X_viscous_N"]}
    for part, f in p["part_forces_body_axes"].items():
        for k in tot:
            tot[k] += f[k]
        print("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.4f | %.3f | %.3f |" % (
            part, f["X_N"], -f["X_N"], -f["X_pressure_N"], -f["X_viscous_N"], f["Y_N"], f["Z_N"], f["K_Nm"], f["M_Nm"], f["N_Nm"]))
    print("| **sum of parts** | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.4f | %.3f | %.3f |" % (
        tot["X_N"], -tot["X_N"], -tot["X_pressure_N"], -tot["X_viscous_N"], tot["Y_N"], tot["Z_N"], tot["K_Nm"], tot["M_Nm"], tot["N_Nm"]))
    print("| record (total) | %.3f | %.3f | | | %.3f | %.3f | %.4f | %.3f | %.3f |\n" % (
        last["X_N"], -last["X_N"], last["Y_N"], last["Z_N"], last["K_Nm"], last["M_Nm"], last["N_Nm"]))
    if r["test"]["type"] == "straight_tow":
        print("Drag %.2f N against the towing tank's %.1f N: %+.1f %%.\n" % (-last["X_N"], tank, 100 * (-last["X_N"] / tank - 1)))
for name, why in camp.get("failed", {}).items():
    print("## %s: NO RECORD\n\n%s\n" % (name, why))

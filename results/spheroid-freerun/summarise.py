#!/usr/bin/env python3
"""Summarise the spheroid 1-DOF CFD free run (issue 6, the thesis's Appendix I check).

Reads the free run's trajectory.csv/json and forces.csv, and the native steady resistance
series (results/cfd-validation/summary.json, same mesh and numerics), and writes
summary.json and a coarse time history (history.csv, every 1 s) here.

    python3 results/spheroid-freerun/summarise.py out/spheroid-freerun-medium
"""
import csv, json, math, os, sys

here = os.path.dirname(os.path.abspath(__file__))
run = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(run, "trajectory.csv"))))
side = json.load(open(os.path.join(run, "trajectory.json")))
t = [float(r["t_s"]) for r in rows]
u = [float(r["u_mps"]) for r in rows]
T = side["manoeuvre"]["propulsion"]["thrust_N"]

# where the approach is going: Aitken's extrapolation over the last three equally spaced
# samples 5 s apart (an exponential approach)
def at(tt):
    i = min(range(len(t)), key=lambda k: abs(t[k] - tt))
    return u[i]
t_end = t[-1]
u0, u1, u2 = at(t_end - 10), at(t_end - 5), at(t_end)
d1, d2 = u1 - u0, u2 - u1
u_inf = u2 - d2 * d2 / (d2 - d1) if abs(d2 - d1) > 1e-15 else u2
tau = -5.0 / math.log(d2 / d1) if d1 != 0 and 0 < d2 / d1 < 1 else None

# the solver's own steady resistance, R = a U^n through the two bracketing speeds
val = json.load(open(os.path.join(here, "..", "cfd-validation", "summary.json")))
pts = sorted((s["speed_mps"], s["resistance_N"]) for s in val["spheroid"] if s.get("resistance_N"))
lo = max((p for p in pts if p[1] <= T), key=lambda p: p[0])
hi = min((p for p in pts if p[1] >= T), key=lambda p: p[0])
n = math.log(hi[1] / lo[1]) / math.log(hi[0] / lo[0])
U_R = lo[0] * (T / lo[1]) ** (1.0 / n)

forces = list(csv.DictReader(open(os.path.join(run, "forces.csv"))))
last = forces[-1]
summary = {
    "freerun": "spheroid_freerun_summary",
    "freerun_version": side["freerun_version"],
    "case": "cases/spheroid/cfd-freerun-medium.json, vehicle.json, manoeuvres/thrust-3.251N.json",
    "mesh_cells": side["mesh_cells"],
    "thrust_N": T,
    "u_start_mps": u[0],
    "u_end_mps": u2,
    "t_end_s": t_end,
    "u_extrapolated_mps": u_inf,
    "time_constant_s": tau,
    "hull_X_end_N": float(last["hull_X_N"]),
    "steady_resistance_points": [{"speed_mps": lo[0], "resistance_N": lo[1]}, {"speed_mps": hi[0], "resistance_N": hi[1]}],
    "steady_resistance_exponent": n,
    "speed_where_steady_resistance_equals_thrust_mps": U_R,
    "difference_pct": 100.0 * (u_inf / U_R - 1.0),
    "thesis_speed_mps": 1.2,
    "difference_from_thesis_pct": 100.0 * (u_inf / 1.2 - 1.0),
    "coupling_steps": side["coupling_steps"],
    "pimple_steps": side["pimple_steps"],
    "wall_time_s": side.get("wall_time_s"),
}
json.dump(summary, open(os.path.join(here, "summary.json"), "w"), indent=2)
with open(os.path.join(here, "history.csv"), "w") as f:
    f.write("t_s,u_mps\n")
    for tt, uu in zip(t, u):
        if abs(tt - round(tt)) < 1e-9:
            f.write(f"{tt:g},{uu:.6f}\n")
print(json.dumps(summary, indent=2))

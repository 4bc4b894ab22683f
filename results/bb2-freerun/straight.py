#!/usr/bin/env python3
"""BB2 straight self-propelled line in the native CFD at a fixed rpm (cases/bb2/manoeuvres/straight-1_19-cfd.json).

    python3 results/bb2-freerun/straight.py out/bb2-straight-v2

Writes straight-1_19.json: speed, depth and pitch history every 5 s, the speed the run tends
to (Aitken's extrapolation over the last three samples 10 s apart), the actuator disk's
thrust, torque and J (forces.csv: the disk in the flow; the trajectory's thrust column is the
core library's open-water formula at the fast model's wake fraction, not the disk's), the
hull force, and the fast model's self-propulsion point at 1.19 m/s beside it. Also the
sidecar (straight-1_19-trajectory.json) and the trajectory every 1 s.
"""
import csv, json, os, shutil, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
run = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(run, "trajectory.csv"))))
forces = list(csv.DictReader(open(os.path.join(run, "forces.csv"))))
side = json.load(open(os.path.join(run, "trajectory.json")))


def at(t):
    return min(rows, key=lambda r: abs(float(r["t_s"]) - t))


t_end = float(rows[-1]["t_s"])
u0, u1, u2 = (float(at(t_end - d)["u_mps"]) for d in (20, 10, 0))
d1, d2 = u1 - u0, u2 - u1
u_inf = u2 - d2 * d2 / (d2 - d1) if abs(d2 - d1) > 1e-12 else u2
last = forces[-1]
fast = json.load(open(os.path.join(root, "results/bb2-rom/straight-1_19/metrics.json")))
out = {
    "description": __doc__.strip().splitlines()[0],
    "rpm": float(rows[-1]["rpm"]),
    "history_every_5s": [{"t_s": float(r["t_s"]), "u_mps": float(r["u_mps"]), "depth_m": float(r["z_m"]),
                          "theta_deg": float(r["theta_deg"]), "delta_s_deg": float(r["delta_s_deg"])}
                         for r in rows if abs(float(r["t_s"]) / 5 - round(float(r["t_s"]) / 5)) < 1e-6],
    "speed_end_mps": u2,
    "speed_extrapolated_mps": u_inf,
    "disk_thrust_N_end": float(last["disk_thrust_N"]),
    "disk_torque_Nm_end": float(last["disk_torque_Nm"]),
    "disk_J_end": float(last["disk_J"]),
    "hull_X_N_end": float(last["hull_X_N"]),
    "planes_and_sail_X_N_end": sum(float(last[k]) for k in last if k.endswith("_X_N") and not k.startswith("hull")),
    "fast_model_self_propulsion_1_19": {"rpm": fast["rpm"], "thrust_N": fast["thrust_N"], "speed_mps": fast["speed_mps"]},
    "mesh_cells": side.get("mesh_cells"),
    "time_step_s": side["settings"]["case"]["pimple"]["time_step_s"],
    "wall_time_s": side.get("wall_time_s"),
    "freerun_version": side.get("freerun_version"),
}
json.dump(out, open(os.path.join(here, "straight-1_19.json"), "w"), indent=1)
shutil.copy(os.path.join(run, "trajectory.json"), os.path.join(here, "straight-1_19-cfd-trajectory.json"))
with open(os.path.join(here, "straight-1_19-cfd-trajectory-1s.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(rows[0].keys())
    for r in rows:
        if abs(float(r["t_s"]) - round(float(r["t_s"]))) < 1e-6:
            w.writerow(r.values())
print(json.dumps({k: v for k, v in out.items() if k != "history_every_5s"}, indent=1))

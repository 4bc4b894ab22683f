#!/usr/bin/env python3
"""BB2 self-propelled straight lines in the native CFD (rpm_for_speed: the steady start's self-propulsion search).

    python3 results/bb2-freerun/self_propelled.py out/straight-0_73 out/straight-0_97 out/straight-1_19
    python3 results/bb2-freerun/self_propelled.py --label casing-wf [--tow 1_19=N] RUN ...

--label L writes straight-self-propelled-L.json and straight-<speed>-self-propelled-L-trajectory-1s.csv
instead (other settings than the first runs'); --tow TAG=N replaces the towed appended resistance
at a speed (for another mesh or settings).

Each RUN is `freerun cfd simulate cases/bb2/cfd-freerun-coarse.json cases/bb2/vehicle.json
cases/bb2/manoeuvres/straight-<speed>.json -o RUN`. Writes straight-self-propelled.json: per speed the
CFD's self-propulsion point (trajectory.json "self_propulsion": rpm, disk thrust, torque, J, the net
axial force left), the thrust deduction against the appended tow at that speed where it is known
(15.30 N at 1.19 m/s, results/bb2-freerun/README.md), the speed, depth and pitch every 5 s, the pitch
amplitude per 10 s window, and the fast model's self-propulsion point (results/bb2-rom/straight-*)
beside it. Also each run's trajectory every 1 s (straight-<speed>-self-propelled-trajectory-1s.csv).
"""
import csv, json, os, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
TOW_APPENDED_N = {"1_19": 15.30}  # hull + planes and sail as actuator surfaces, coarse (README.md)
args, label, tow = sys.argv[1:], "", {}
while args and args[0].startswith("--"):
    if args[0] == "--label" and len(args) > 1:
        label, args = "-" + args[1], args[2:]
    elif args[0] == "--tow" and len(args) > 1 and "=" in args[1]:
        tag, value = args[1].split("=", 1)
        tow[tag], args = float(value), args[2:]
    else:
        sys.exit(__doc__)
if label:  # another mesh or settings: the bare-mesh tow does not apply
    TOW_APPENDED_N = tow
else:
    TOW_APPENDED_N.update(tow)
out = {"description": __doc__.strip().splitlines()[0], "runs": {}}
for run in args:
    side = json.load(open(os.path.join(run, "trajectory.json")))
    name = side["manoeuvre"]["name"]
    tag = name.replace("straight-", "")
    rows = list(csv.DictReader(open(os.path.join(run, "trajectory.csv"))))
    sp = side["self_propulsion"]
    fast = json.load(open(os.path.join(root, "results/bb2-rom/%s/metrics.json" % name)))
    t_end = float(rows[-1]["t_s"])
    windows = []
    for t0 in range(0, int(t_end), 10):
        th = [float(r["theta_deg"]) for r in rows if t0 <= float(r["t_s"]) < t0 + 10]
        if th:
            windows.append({"t_s": [t0, t0 + 10], "theta_peak_to_peak_deg": round(max(th) - min(th), 4)})
    e = {
        "initial_speed_mps": side["manoeuvre"]["initial"]["speed_mps"],
        "cfd_self_propulsion": {"rpm": 60 * sp["rps"], "thrust_N": sp["thrust_N"], "torque_Nm": sp["torque_Nm"],
                                "J": sp["J"], "net_X_N": sp["net_X_N"], "rpm_updates": sp["updates"]},
        "fast_model_self_propulsion": {"rpm": fast["rpm"], "thrust_N": fast["thrust_N"]},
        "cfd_minus_fast_pct": {"rpm": round(100 * (60 * sp["rps"] - fast["rpm"]) / fast["rpm"], 1),
                               "thrust_N": round(100 * (sp["thrust_N"] - fast["thrust_N"]) / fast["thrust_N"], 1)},
        "history_every_5s": [{"t_s": float(r["t_s"]), "u_mps": float(r["u_mps"]), "depth_m": float(r["z_m"]),
                              "theta_deg": float(r["theta_deg"]), "delta_s_deg": float(r["delta_s_deg"]),
                              "thrust_N": float(r["thrust_N"])}
                             for r in rows if abs(float(r["t_s"]) / 5 - round(float(r["t_s"]) / 5)) < 1e-6],
        "pitch_peak_to_peak_per_10s": windows,
        "speed_end_mps": float(rows[-1]["u_mps"]),
        "mesh_cells": side.get("mesh_cells"),
        "wall_time_s": side.get("wall_time_s"),
        "freerun_version": side.get("freerun_version"),
    }
    if tag in TOW_APPENDED_N:
        e["thrust_deduction_against_appended_tow"] = round(1 - TOW_APPENDED_N[tag] / sp["thrust_N"], 3)
    out["runs"][name] = e
    with open(os.path.join(here, "%s-self-propelled%s-trajectory-1s.csv" % (name, label)), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows[0].keys())
        for r in rows:
            if abs(float(r["t_s"]) - round(float(r["t_s"]))) < 1e-6:
                w.writerow(r.values())
json.dump(out, open(os.path.join(here, "straight-self-propelled%s.json" % label), "w"), indent=1)
for n, e in out["runs"].items():
    print(n, json.dumps({k: e[k] for k in ("cfd_self_propulsion", "fast_model_self_propulsion", "cfd_minus_fast_pct",
                                           "speed_end_mps")}), e["pitch_peak_to_peak_per_10s"])

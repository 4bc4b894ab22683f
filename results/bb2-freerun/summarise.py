#!/usr/bin/env python3
"""Summarise BB2 CFD free runs (issue 6) beside the fast model and MARIN's free-running turns.

    python3 results/bb2-freerun/summarise.py [--update] LABEL=OUT_DIR [LABEL=OUT_DIR ...]

Each OUT_DIR is a finished `freerun cfd simulate` run (metrics.json, trajectory.json,
trajectory.csv, forces.csv). The manoeuvre name is read from the run (turn-port-20-cfd is
reported under turn-port-20, the MARIN key). The fast model runs here with build/freerun on
both the original manoeuvre file and the CFD's fixed-rpm variant. Writes summary.json and a
coarse copy (every 1 s) of each CFD trajectory as MANOEUVRE-LABEL-trajectory-1s.csv, its sidecar
(MANOEUVRE-LABEL-trajectory.json: resolved vehicle, manoeuvre, settings, version, wall time) and metrics. Nothing is fitted or scaled.
--update adds the runs to the existing summary.json (keeping its other runs and sections) instead of starting afresh.
The fast model flies the provisional coefficient set (cases/bb2/coefficients-provisional.json), named explicitly since
the vehicle file names the CFD-identified set.
"""
import csv, json, os, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
KEYS = ["advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L"]
EXTRA = ["radius_at_180_L", "approach_speed_mps", "steady_speed_mps", "steady_speed_ratio", "steady_yaw_rate_degps",
         "steady_drift_deg", "steady_roll_deg", "time_to_90_s", "time_to_180_s", "max_depth_change_m",
         "max_pitch_change_deg", "max_roll_deg", "turning_circle_fit_rms_L"]
marin = json.load(open(os.path.join(root, "cases/bb2/marin-turning.json")))["manoeuvres"]


def pct(a, b):
    return None if a is None or b in (None, 0) else round(100.0 * (a - b) / b, 2)


def pick(m):
    return {k: m.get(k) for k in KEYS + EXTRA}


def fast_model(manoeuvre_file):
    d = tempfile.mkdtemp(prefix="bb2-fast-")
    subprocess.run([os.path.join(root, "build/freerun"), "simulate", os.path.join(root, "cases/bb2/vehicle.json"),
                    os.path.join(root, manoeuvre_file), "--coefficients",
                    os.path.join(root, "cases/bb2/coefficients-provisional.json"), "-o", d], check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(d, "metrics.json")))


summary = {"description": "BB2 free-running turns in freerun's native CFD (coarse full-revolution mesh, bare hull, "
                          "actuator-disk propeller, X-stern actuator surfaces, optional sail actuator surface) beside the "
                          "fast model with the provisional coefficients and MARIN's free-running experiment (seed Table 5-7). "
                          "Differences in percent: (value - reference) / reference.",
           "manoeuvres": {}}
args = sys.argv[1:]
if args and args[0] == "--update":
    args = args[1:]
    summary = json.load(open(os.path.join(here, "summary.json")))
for arg in args:
    label, run = arg.split("=", 1)
    met = json.load(open(os.path.join(run, "metrics.json")))
    side = json.load(open(os.path.join(run, "trajectory.json")))
    name = met["manoeuvre"]
    key = name[:-4] if name.endswith("-cfd") else name
    entry = summary["manoeuvres"].setdefault(key, {"marin": marin.get(key), "fast_model": {}, "cfd": {}})
    if not entry["fast_model"]:
        for f in ("cases/bb2/manoeuvres/%s.json" % key, "cases/bb2/manoeuvres/%s-cfd.json" % key):
            if os.path.exists(os.path.join(root, f)):
                fm = fast_model(f)
                e = pick(fm)
                e["difference_from_marin_percent"] = {k: pct(fm.get(k), (marin.get(key) or {}).get(k)) for k in KEYS}
                entry["fast_model"][os.path.basename(f)] = e
    forces = list(csv.DictReader(open(os.path.join(run, "forces.csv"))))
    subits = [int(r["subiterations"]) for r in forces]
    c = pick(met)
    c["difference_from_marin_percent"] = {k: pct(met.get(k), (marin.get(key) or {}).get(k)) for k in KEYS}
    fm_cfd = entry["fast_model"].get("%s-cfd.json" % key) or entry["fast_model"].get("%s.json" % key)
    c["difference_from_fast_model_percent"] = {k: pct(met.get(k), fm_cfd.get(k)) for k in KEYS}
    settings = side["settings"]
    c["run"] = {
        "output_dir": run,
        "mesh_cells": side.get("mesh_cells"),
        "time_step_s": settings["case"]["pimple"]["time_step_s"] if "pimple" in settings["case"] else None,
        "coupling": settings.get("coupling"),
        "coupling_before_restart": side.get("coupling_before_restart"),
        "sail": settings.get("sail", "not carried (no sail block)"),
        "coupling_steps": side.get("coupling_steps"),
        "pimple_steps": side.get("pimple_steps"),
        "mean_subiterations": round(sum(subits) / len(subits), 3),
        "max_subiterations": max(subits),
        "wall_time_s_last_segment": side.get("wall_time_s"),
        "threads": 1,
        "freerun_version": side.get("freerun_version"),
        "thrust_N_last": float(forces[-1]["disk_thrust_N"]),
        "J_last": float(forces[-1]["disk_J"]),
    }
    planes = [k[:-len("_alpha_deg")] for k in forces[0] if k.endswith("_alpha_deg")]
    c["run"]["max_abs_plane_alpha_deg"] = {p: round(max(abs(float(r[p + "_alpha_deg"])) for r in forces), 2) for p in planes}
    c["run"]["plane_stall_angle_deg"] = settings.get("planes", {}).get("alpha_stall_deg")
    entry["cfd"][label] = c
    import shutil
    shutil.copy(os.path.join(run, "trajectory.json"), os.path.join(here, "%s-%s-trajectory.json" % (key, label)))
    shutil.copy(os.path.join(run, "metrics.json"), os.path.join(here, "%s-%s-metrics.json" % (key, label)))
    rows = list(csv.reader(open(os.path.join(run, "trajectory.csv"))))
    with open(os.path.join(here, "%s-%s-trajectory-1s.csv" % (key, label)), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(rows[0])
        for r in rows[1:]:
            t = float(r[0])
            if abs(t - round(t)) < 1e-6:
                w.writerow(r)
json.dump(summary, open(os.path.join(here, "summary.json"), "w"), indent=1)
for key, e in summary["manoeuvres"].items():
    print(key)
    print("  %-28s" % "", "".join("%22s" % k for k in KEYS))
    if e["marin"]:
        print("  %-28s" % "MARIN", "".join("%22.3f" % e["marin"][k] for k in KEYS))
    for n, f in e["fast_model"].items():
        print("  %-28s" % ("fast " + n), "".join("%14.3f (%+5.1f%%)" % (f[k], f["difference_from_marin_percent"][k] or 0) if f[k] is not None else "%22s" % "-" for k in KEYS))
    for n, c in e["cfd"].items():
        print("  %-28s" % ("cfd " + n), "".join("%14.3f (%+5.1f%%)" % (c[k], c["difference_from_marin_percent"][k] or 0) if c[k] is not None else "%22s" % "-" for k in KEYS))

#!/usr/bin/env python3
"""freerun's solver against simpleFoam on the same appended-SUBOFF mesh (issue 23 item 4).

    python3 compare.py NATIVE_CAMPAIGN OPENFOAM_CAMPAIGN > comparison.json

NATIVE_CAMPAIGN: the -o folder of `freerun cfd captive programme.json --engine native ...`
(its runs/<run>/history.csv, one row per SIMPLE iteration, body axes about the reference
point). OPENFOAM_CAMPAIGN: the -o folder of `... --engine openfoam ...` after its cases ran
(cases/<run>/postProcessing/forces*/0/force.dat, moment.dat, mesh axes x aft, y starboard,
z up, about the same point; body axes are diag(-1, 1, -1) of them). Per run and code: the
mean of X, Y, Z, K, M, N over the last WINDOW iterations and their band (max - min), the
pressure and viscous parts of the drag, the per-part drag (simpleFoam), and freerun minus
simpleFoam in per cent of simpleFoam's value (of the drag for X)."""
import csv
import glob
import json
import os
import re
import sys

WINDOW = 200
CH = ("X", "Y", "Z", "K", "M", "N")

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "openfoam-appended"))
import window_means  # noqa: E402  (the OpenFOAM case's forces in body axes)


def last_window(rows):
    rows = rows[-WINDOW:]
    out = {}
    for i, c in enumerate(CH):
        col = [r[i] for r in rows]
        out[c] = {"mean": round(sum(col) / len(col), 4), "band": round(max(col) - min(col), 4)}
    return out


def native(run_dir):
    rows = []
    with open(os.path.join(run_dir, "history.csv")) as f:
        for r in csv.DictReader(f):
            rows.append([float(r[c + ("_N" if c in "XYZ" else "_Nm")]) for c in CH])
    return {"iterations": len(rows), "window": last_window(rows)}


def openfoam(case_dir):
    """The case's forces over its last WINDOW iterations (window_means.window: body axes, per part)."""
    last = window_means.window(case_dir, 0)["last_iteration"]
    w = window_means.window(case_dir, last - WINDOW)
    t = w.pop("total")
    w.pop("last_iteration")
    res = {"iterations": int(last),
           "window": {c: {"mean": round(t[c][0], 4), "band": round(t[c][2] - t[c][1], 4)} for c in CH},
           "drag_pressure_N": round(t["pressure_drag"][0], 3), "drag_viscous_N": round(t["viscous_drag"][0], 3),
           "parts": {p: {"drag_N": round(q["drag"][0], 3), "Y_N": round(q["Y"][0], 3)} for p, q in sorted(w.items())}}
    log = open(os.path.join(case_dir, "log.simpleFoam")).read()
    cpu = re.findall(r"ExecutionTime = ([0-9.]+) s", log)
    if cpu:
        res["cpu_s"] = float(cpu[-1])
    return res


def main():
    nat_dir, of_dir = sys.argv[1], sys.argv[2]
    out = {"freerun": "appended_crosscheck", "produced_by": "results/appended-meshes/crosscheck/compare.py",
           "window_iterations": WINDOW,
           "axes": "body axes (x forward, y starboard, z down) about the point 2.013 m aft of the nose; drag = -X",
           "runs": {}}
    camp = json.load(open(os.path.join(nat_dir, "campaign.json")))
    out["freerun_native"] = {"version": camp["version"], "settings": camp["settings"], "mesh": camp["mesh"],
                             "runs": [{k: r.get(k) for k in ("name", "status", "message", "iterations", "wall_time_s")}
                                      for r in camp["runs"]]}
    out["openfoam_cases"] = {}
    for run_dir in sorted(glob.glob(os.path.join(nat_dir, "runs", "*"))):
        name = os.path.basename(run_dir)
        case = os.path.join(of_dir, "cases", name)
        if not os.path.exists(os.path.join(run_dir, "history.csv")) or not os.path.isdir(case):
            continue
        a, b = native(run_dir), openfoam(case)
        cj = json.load(open(os.path.join(case, "case.json")))
        out["openfoam_cases"][name] = {"version": cj["freerun_version"], "openfoam": cj["openfoam"],
                                       "numerics": cj["numerics"], "mesh": cj["mesh"], "case_id": cj["case_id"]}
        for r in (a, b):
            r["drag_N"] = round(-r["window"]["X"]["mean"], 4)
        diff = {"drag": round(100 * (a["drag_N"] - b["drag_N"]) / b["drag_N"], 2)}
        for c in CH:
            x, y = a["window"][c]["mean"], b["window"][c]["mean"]
            diff[c] = round(100 * (x - y) / abs(y), 2) if abs(y) > 1e-9 else None
        out["runs"][name] = {"freerun": a, "simpleFoam": b, "freerun_minus_simpleFoam_pct": diff}
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""PMM verification (issue 5 item 5): time-step and grid dependence of the BB2 PMM forces.

Usage (from the repository root, after the runs of README.md "PMM verification"):
    python3 results/bb2-captive-standard/pmm_verification.py COARSE48 COARSE96 COARSE192 MEDIUM96 FINE96

Each argument is a campaign directory of `freerun cfd captive` holding the records
sway_a0.1m_f0.2Hz.{csv,json} and yaw_a5deg_f0.2Hz.{csv,json}. For every run the first
harmonics of Y and N over the last cycle are projected on the motion's velocity (v or r:
the damping part, Y'v, N'v, Y'r, N'r) and acceleration (vdot or rdot: the inertia part,
Y'vdot, N'vdot, Y'rdot, N'rdot, with the rigid-body terms still in): F_vel = (2/T) int F v/|v|max dt,
F_acc likewise. The time-step series (T/192, T/96, T/48 on the coarse mesh) and the grid
series (fine, medium, coarse at T/96) each go through `freerun cfd gci` (Celik et al. 2008;
the grid one with --cells --dim 3). Also reported: the change of the first-harmonic amplitude
between the last two cycles (the runner's `last_two_cycles_max_relative_change`).
Writes pmm-verification.json beside this script. Nothing is fitted or scaled.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
FREERUN = os.path.join(ROOT, "build", "freerun")
RUNS = {"sway": ("sway_a0.1m_f0.2Hz", "v_mps", "vdot_mps2"), "yaw": ("yaw_a5deg_f0.2Hz", "r_degps", "rdot_degps2")}
CHANNELS = ["Y_N", "N_Nm"]


def harmonics(campaign, run, vel, acc):
    rows = list(csv.DictReader(open(os.path.join(campaign, run + ".csv"))))
    side = json.load(open(os.path.join(campaign, run + ".json")))
    t = [float(r["t_s"]) for r in rows]
    period = 1.0 / 0.2
    t1 = t[-1]
    t0 = t1 - period
    sel = [i for i, x in enumerate(t) if x >= t0 - 1e-9]
    out = {}
    for name, col in (("vel", vel), ("acc", acc)):
        m = [float(rows[i][col]) for i in sel]
        peak = max(abs(x) for x in m)
        for ch in CHANNELS:
            f = [float(rows[i][ch]) for i in sel]
            # trapezoidal (2/T) int F m/peak dt over the last period
            s = 0.0
            for k in range(1, len(sel)):
                dt = t[sel[k]] - t[sel[k - 1]]
                s += 0.5 * dt * (f[k] * m[k] + f[k - 1] * m[k - 1]) / peak
            out[f"{ch}_{name}"] = 2.0 * s / period
    cyc = side["producer"]["cycles"]
    out["last_two_cycles_max_relative_change"] = cyc["last_two_cycles_max_relative_change"]
    out["cells"] = side["producer"]["mesh"].get("cells") if isinstance(side["producer"]["mesh"], dict) else None
    out["solution"] = side["producer"]["solution"]
    out["version"] = side["producer"]["version"]
    return out


def gci(h, f, cells=False):
    cmd = [FREERUN, "cfd", "gci", "--h", *map(str, h), "--f", *map(str, f)]
    if cells:
        cmd += ["--cells", "--dim", "3"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    res = {"output": r.stdout.strip() or r.stderr.strip()}
    for line in r.stdout.splitlines():
        m = re.match(r"\s*([A-Za-z_0-9 ]+?)\s*=\s*([-+0-9.eE]+)", line)
        if m:
            res[m.group(1).strip().replace(" ", "_")] = float(m.group(2))
    return res


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    dirs = dict(zip(["coarse48", "coarse96", "coarse192", "medium96", "fine96"], sys.argv[1:]))
    runs = {}
    for label, d in dirs.items():
        runs[label] = {k: harmonics(d, *v) for k, v in RUNS.items()}
    cells = {}
    for label in ("coarse96", "medium96", "fine96"):
        side = json.load(open(os.path.join(dirs[label], RUNS["sway"][0] + ".json")))
        mesh = side["producer"]["mesh"]
        cells[label] = mesh.get("cells") if isinstance(mesh, dict) else None
    studies = {}
    for test in RUNS:
        for key in runs["coarse96"][test]:
            if not (key.endswith("_vel") or key.endswith("_acc")):
                continue
            ft = [runs[l][test][key] for l in ("coarse192", "coarse96", "coarse48")]
            fg = [runs[l][test][key] for l in ("fine96", "medium96", "coarse96")]
            studies[f"{test}.{key}"] = {
                "time_step": {"dt_fraction_of_period": [1 / 192, 1 / 96, 1 / 48], "values": ft,
                              "gci": gci([1 / 192, 1 / 96, 1 / 48], ft)},
                "grid": {"cells": [cells["fine96"], cells["medium96"], cells["coarse96"]], "values": fg,
                         "gci": gci([cells["fine96"], cells["medium96"], cells["coarse96"]], fg, cells=True)
                         if all(cells.values()) else None},
            }
    out = {"freerun": "bb2_pmm_verification", "produced_by": "results/bb2-captive-standard/pmm_verification.py",
           "runs": runs, "cells": cells, "studies": studies}
    with open(os.path.join(HERE, "pmm-verification.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    for k, s in studies.items():
        t, g = s["time_step"], s["grid"]
        print(f"{k:16s} dt: " + " ".join(f"{v:9.3f}" for v in t["values"]) +
              f"  p {t['gci'].get('apparent_order_p', float('nan')):6.2f} GCI_fine {t['gci'].get('GCI_fine', float('nan')):7.3f} %"
              f" | grid: " + " ".join(f"{v:9.3f}" for v in g["values"]) +
              (f"  p {g['gci'].get('apparent_order_p', float('nan')):6.2f} GCI_fine {g['gci'].get('GCI_fine', float('nan')):7.3f} %" if g["gci"] else ""))


if __name__ == "__main__":
    main()

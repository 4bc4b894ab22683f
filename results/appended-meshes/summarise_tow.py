#!/usr/bin/env python3
"""Summarise a steady tow of the appended SUBOFF on its polyMesh (`freerun cfd run
appended-tow-coarse-converged.json`, the run folder and the time -v log of the run): drag per
patch (pressure and friction, body axes, the final iteration, with the min-max of the total
over the force window that stopped the run), iterations, CPU and wall time, peak memory per
cell, a coarse history of the total X every 10 iterations, the freerun version and the
resolved case from forces.json. Standard library only.

Usage: python3 results/appended-meshes/summarise_tow.py RUN_DIR TIME_V_LOG RUN_LOG OUT.json
"""
import csv, json, re, sys

run, timelog, runlog, out = sys.argv[1:5]
meta = json.load(open(f"{run}/forces.json"))
rows = list(csv.DictReader(open(f"{run}/forces.csv")))
case = meta["case"]
patches = case["forces"]["patches"]
window = int(case["simple"]["force_window"])
last = rows[-1]
tv = open(timelog).read()
log = open(runlog).read()


def grab(pattern, text, cast=float):
    m = re.search(pattern, text)
    return cast(m.group(1)) if m else None


cells = meta["mesh"]["cells"]
rss_kib = grab(r"Maximum resident set size \(kbytes\): (\d+)", tv, int)
total = [sum(float(r[f"{p}_total_X_N"]) for p in patches) for r in rows]
tail = total[-window:]
status = re.search(r"^(force change below tolerance|residuals below tolerance|iteration limit reached[^,]*|diverged[^\n]*) after", log, re.M)
summary = {
    "freerun": "appended_tow_summary",
    "produced_by": "results/appended-meshes/summarise_tow.py from the run folder of `freerun cfd run` and its `/usr/bin/time -v` log",
    "version": meta["version"],
    "mesh": {"cells": cells, "faces": meta["mesh"]["faces"],
             "made_by": "freerun mesh cases/suboff/appended-mesh.json --level coarse (suboff-coarse/mesh_summary.json)"},
    "status": status.group(1) if status else "unknown",
    "iterations": int(last["iteration"]),
    "convergence": f"relative change of the total X over the last {window} iterations below {case['simple']['force_tolerance']}",
    "cpu_s": grab(r"User time \(seconds\): ([0-9.]+)", tv),
    "wall_s": grab(r"after \d+ iterations, ([0-9.]+) s", log),
    "threads": 1,
    "peak_rss_MB": rss_kib / 1024 if rss_kib else None,
    "memory_per_cell_kB": rss_kib * 1.024 / cells if rss_kib else None,
    "drag_N": {p: {"pressure": -float(last[f"{p}_pressure_X_N"]), "friction": -float(last[f"{p}_viscous_X_N"]),
                   "total": -float(last[f"{p}_total_X_N"])} for p in patches},
    "total_drag_N": -total[-1],
    "total_drag_band_N": [-max(tail), -min(tail)],
    "history_total_drag_N": [[int(r["iteration"]), round(-t, 3)] for r, t in zip(rows, total) if int(r["iteration"]) % 10 == 0],
    "case": case,
}
json.dump(summary, open(out, "w"), indent=1)
open(out, "a").write("\n")
print(f"{summary['status']} after {summary['iterations']} iterations; total drag {summary['total_drag_N']:.3f} N "
      f"(band {summary['total_drag_band_N'][0]:.3f} to {summary['total_drag_band_N'][1]:.3f}); "
      f"CPU {summary['cpu_s']} s, {summary['memory_per_cell_kB']:.2f} kB per cell")

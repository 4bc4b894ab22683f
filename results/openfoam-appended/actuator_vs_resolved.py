#!/usr/bin/env python3
"""The stern planes as the native solver models them (lifting-line actuator surfaces) against
the same planes meshed and resolved by OpenFOAM (snappyHexMesh AFF-8), at delta_r = +10 deg
and at 4 deg drift, 3.05 m/s (issue 6: the planes' model form).

    python3 results/openfoam-appended/actuator_vs_resolved.py \
        --foam rudder_L4=/tmp/of-rudder-p4/cases/rudder_dr10 --foam rudder_L5=... --foam rudder_L6=... \
        --foam rudder_hull4_L5=/tmp/of-rudder-h4p5/cases/rudder_dr10 --foam rudder20_L5=/tmp/of-rudder20-p5/cases/rudder_dr20 \
        --foam rudder5_L5=/tmp/of-rudder5-p5/cases/rudder_dr5 \
        --foam drift4=/tmp/of-drift4-aff8/cases/drift_b4 \
        --foam drift4_L6_sail5=/tmp/of-drift4-p6s5/cases/drift_b4 --foam drift4_bare=/tmp/of-drift4-bare/cases/drift_b4 \
        --native results/openfoam-appended/native/records --from 500 > table.md

writes results/openfoam-appended/actuator-vs-resolved.json (means and bands over the
iterations after --from of each OpenFOAM case; the native records' converged values) and
prints the tables of the README. A lifting-line estimate of one isolated exposed rudder on a
reflection plane in the undisturbed stream is given beside them (Helmbold's slope at twice the
exposed aspect ratio, the section model's own formula, cfd/models/actuator_surface.hpp).
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from window_means import window  # noqa: E402

RHO, U = 998.0, 3.05
# the exposed planform of the stern appendages, reference.md 1.3 (Certonomous' measurement)
SPAN, ROOT, TIP = 0.1713, 0.2323, 0.1524
AREA = 0.5 * (ROOT + TIP) * SPAN
NATIVE_NAMES = {"upper_rudder": "upper_rudder", "lower_rudder": "lower_rudder",
                "stbd_plane": "stbd_sternplane", "port_plane": "port_sternplane", "sail": "sail"}


def helmbold_lift(alpha_deg):
    A = 2 * SPAN ** 2 / AREA
    cla = 2 * math.pi * A / (2 + math.sqrt(A * A + 4))
    return 0.5 * RHO * U ** 2 * AREA * cla * math.radians(alpha_deg), A, cla


def native_record(path):
    r = json.load(open(path))
    rows = list(csv.DictReader(open(os.path.join(os.path.dirname(path), r["csv"]))))
    last = rows[-1]
    total = {k: float(last[k + ("_N" if k in "XYZ" else "_Nm")]) for k in "XYZKMN"}
    parts = {}
    for p in r["producer"].get("planes", []):
        f, m = p["force_N"], p["moment_Nm"]
        parts[NATIVE_NAMES[p["name"]]] = {"X": f[0], "Y": f[1], "Z": f[2], "K": m[0], "M": m[1], "N": m[2],
                                          "mean_alpha_deg": p["mean_alpha_deg"]}
    hull = {k: total[k] - sum(q[k] for q in parts.values()) for k in "XYZKMN"}
    parts["hull"] = hull
    parts["total"] = total
    return {"record": os.path.relpath(path, os.path.dirname(os.path.abspath(__file__))),
            "freerun_version": r["freerun_version"], "test": r["test"], "parts": parts}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--foam", action="append", default=[], help="LABEL=CASE_DIR of an OpenFOAM case")
    ap.add_argument("--native", required=True, help="directory of the native records")
    ap.add_argument("--from", dest="start", type=float, default=500.0)
    ap.add_argument("-o", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "actuator-vs-resolved.json"))
    a = ap.parse_args()

    foam = {}
    for spec in a.foam:
        label, case = spec.split("=", 1)
        w = window(case, a.start)
        cells = None
        cm = os.path.join(case, "log.checkMesh")
        if os.path.exists(cm):
            for line in open(cm):
                if line.strip().startswith("cells:"):
                    cells = int(line.split()[1])
                    break
        foam[label] = {"case": os.path.basename(case.rstrip("/")), "cells": cells,
                       "window": [a.start, w.pop("last_iteration")],
                       "parts": {p: {k: list(v) for k, v in q.items()} for p, q in w.items()}}
    native = {}
    for label, path in [("tow", "aff8/tow"), ("rudder_dr10", "aff8/rudder_dr10"), ("rudder_dr20", "aff8/rudder_dr20"),
                        ("rudder_dr5", "aff8/rudder_dr5"),
                        ("drift_b4", "aff8/drift_b4"),
                        ("bare_tow", "bare/tow"), ("bare_drift_b4", "bare/drift_b4")]:
        if os.path.exists(os.path.join(a.native, path + ".json")):
            native[label] = native_record(os.path.join(a.native, path + ".json"))
    lift10, A_eff, cla = helmbold_lift(10.0)
    out = {"description": __doc__.split("\n\n")[0],
           "speed_mps": U, "density_kgpm3": RHO,
           "lifting_line_isolated_rudder": {"A_eff": A_eff, "CL_alpha_per_rad": cla, "lift_N_at_10deg": lift10,
                                            "area_m2": AREA},
           "openfoam": foam, "native": native}

    json.dump(out, open(a.o, "w"), indent=1)
    open(a.o, "a").write("\n")

    print("Rudder +10 deg (and +5, +20 deg) at 3.05 m/s: side force Y (N) and yaw moment N (N m) about 2.013 m aft of"
          " the nose; OpenFOAM as mean [min, max] over iterations %g to the end.\n" % a.start)
    print("| | cells | upper rudder Y | lower rudder Y | hull Y | total Y | total N |")
    print("|---|---|---|---|---|---|---|")

    def band(q):
        return "%.1f [%.1f, %.1f]" % tuple(q)
    labels = {"rudder_L4": "resolved, planes at level 4 (hull 3)", "rudder_L5": "resolved, planes at level 5 (hull 3)",
              "rudder_L6": "resolved, planes at level 6 (hull 3)", "rudder_hull4_L5": "resolved, planes at level 5, hull 4",
              "rudder5_L5": "+5 deg: resolved, planes at level 5 (hull 3)",
              "rudder20_L5": "+20 deg: resolved, planes at level 5 (hull 3)"}
    for k in [k for k in labels if k in foam]:
        p = foam[k]["parts"]
        print("| %s | %s | %s | %s | %s | %s | %s |" % (
            labels[k], "{:,}".format(foam[k]["cells"] or 0), band(p["upper_rudder"]["Y"]), band(p["lower_rudder"]["Y"]),
            band(p["hull"]["Y"]), band(p["total"]["Y"]), band(p["total"]["N"])))
    for rec, what in [("rudder_dr10", "actuator surfaces (native, 64,000 cells)"),
                      ("rudder_dr5", "+5 deg: actuator surfaces (native)"),
                      ("rudder_dr20", "+20 deg: actuator surfaces (native)")]:
        if rec in native:
            p = native[rec]["parts"]
            print("| %s | | %.1f | %.1f | %.1f | %.1f | %.1f |" % (
                what, p["upper_rudder"]["Y"], p["lower_rudder"]["Y"], p["hull"]["Y"], p["total"]["Y"], p["total"]["N"]))
    print("| one isolated rudder, lifting line (linear, +5 / +10 / +20 deg) | | %.1f / %.1f / %.1f | | | | |\n" % (
        -helmbold_lift(5.0)[0], -lift10, -helmbold_lift(20.0)[0]))
    drifts = {"drift4": "resolved, planes and sail at level 4", "drift4_L6_sail5": "resolved, planes at 6, sail at 5"}
    if "drift_b4" in native and any(k in foam for k in drifts):
        print("Drift 4 deg at 3.05 m/s, appended and bare: Y (N), N (N m).\n")
        print("| | rudders Y (upper, lower) | sail Y | hull Y | total Y | total N | bare hull Y | bare hull N |")
        print("|---|---|---|---|---|---|---|---|")
        b = foam.get("drift4_bare", {}).get("parts", {})
        for k in [k for k in drifts if k in foam]:
            p = foam[k]["parts"]
            print("| %s | %s, %s | %s | %s | %s | %s | %s | %s |" % (
                drifts[k], band(p["upper_rudder"]["Y"]), band(p["lower_rudder"]["Y"]), band(p["sail"]["Y"]),
                band(p["hull"]["Y"]), band(p["total"]["Y"]), band(p["total"]["N"]),
                band(b["total"]["Y"]) if b else "", band(b["total"]["N"]) if b else ""))
        p = native["drift_b4"]["parts"]
        bb = native.get("bare_drift_b4", {}).get("parts")
        print("| actuator surfaces (native) | %.1f, %.1f | %.1f | %.1f | %.1f | %.1f | %s | %s |" % (
            p["upper_rudder"]["Y"], p["lower_rudder"]["Y"], p["sail"]["Y"], p["hull"]["Y"], p["total"]["Y"],
            p["total"]["N"], "%.1f" % bb["total"]["Y"] if bb else "", "%.1f" % bb["total"]["N"] if bb else ""))


if __name__ == "__main__":
    main()

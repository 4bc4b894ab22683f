#!/usr/bin/env python3
"""Surface pressure and skin friction along the SUBOFF bare hull beside the AFF-1 taps.

Where along the hull does the computed resistance fall short of the tank's? The tank gives
one number per speed; the AFF-1 wind-tunnel test (Liu & Huang 1998 Table 13, reference.md
section 2.3) prints ten tap values: the surface C_p at five stations of the HU meridian and
the Preston-tube C_f at five of the HP meridian. The body is axisymmetric and straight ahead,
so every meridian is the same. The runs' wall.csv (freerun cfd run, one row per hull face:
x, c_f, c_p) is interpolated linearly in x to the taps.

The wind tunnel's Reynolds number is not in reference.md; the runs are at Re_L 1.2e7, the
number in the name of the reference file that reference.md cites for the wetted area
(cases/aff1-*-Re1.2e7.json). Over the tap stations C_p hardly depends on Re; C_f does, and
the ITTC-57 line changes by the ratio printed as `cf_ratio_per_10pct_Re` for a 10 % higher
Re, as a yardstick of that sensitivity (no correction is applied).

    python3 results/suboff-resistance/surface_distribution.py RUN_DIR [RUN_DIR...]

writes surface-distribution.json beside this script (one entry per run directory, named by
the directory) and prints the table. Standard library only.
"""
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
L = 4.356  # m, L_OA: the taps' x/L are on L = L_OA (reference.md 2.3)
# reference.md section 2.3, Liu & Huang 1998 Table 13 (OCR): (tap, x/L, value)
CP_TAPS = [("hu1", 0.000000, 0.990007), ("hu2", 0.034985, -0.113978), ("hu3", 0.069971, -0.070548),
           ("hu4", 0.104956, -0.054790), ("hu5", 0.180758, -0.097342)]
CF_TAPS = [("hp5", 0.18076, 3.395684e-3), ("hp8", 0.50146, 2.673570e-3), ("hp11", 0.74052, 2.928076e-3),
           ("hp12", 0.78134, 3.401767e-3), ("hp17", 0.90379, 5.701664e-4)]
# stated uncertainties (reference.md 2.3): Cp +0.01/-0.0085 (nose +0.013/-0.012), Cf +-0.0002
CF_UNCERTAINTY = 2e-4


def stations(run):
    """Hull faces of one meridian as (x/L, c_p, c_f), sorted by x."""
    rows = []
    with open(os.path.join(run, "wall.csv")) as f:
        for r in csv.DictReader(f):
            if r["patch"] != "hull":
                continue
            if "cp" not in r:
                sys.exit(f"{run}/wall.csv: expected a column 'cp' (freerun cfd run from this version on), found "
                         f"the columns {', '.join(r.keys())}")
            rows.append((float(r["x_m"]) / L, float(r["cp"]), float(r["cf"])))
    if not rows:
        sys.exit(f"{run}/wall.csv: expected rows of patch 'hull', found none")
    rows.sort()
    return rows


def at(rows, x, k):
    """Column k of the stations, linear in x/L (the end values outside)."""
    if x <= rows[0][0]:
        return rows[0][k]
    for a, b in zip(rows, rows[1:]):
        if a[0] <= x <= b[0]:
            t = (x - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
            return a[k] + t * (b[k] - a[k])
    return rows[-1][k]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = {"what": __doc__.split("\n\n")[0],
           "reference": "Liu & Huang 1998 Table 13 (AFF-1 wind tunnel, OCR), ../shared/data/reference.md section 2.3",
           "cp_uncertainty": "+0.01/-0.0085 (nose +0.013/-0.012)", "cf_uncertainty": CF_UNCERTAINTY, "runs": {}}
    for run in sys.argv[1:]:
        rows = stations(run)
        meta = json.load(open(os.path.join(run, "forces.json")))
        U = meta["reference"]["speed_mps"]
        Re = U * L / 1.004e-6
        cf57 = lambda re: 0.075 / (math.log10(re) - 2) ** 2
        entry = {"version": meta["version"], "speed_mps": U, "Re_L": Re, "faces": len(rows),
                 "cf_ratio_per_10pct_Re": round(cf57(1.1 * Re) / cf57(Re), 4), "cp": [], "cf": []}
        for tap, x, v in CP_TAPS:
            c = at(rows, x, 1)
            entry["cp"].append({"tap": tap, "x_L": x, "measured": v, "computed": round(c, 5),
                                "difference": round(c - v, 5)})
        for tap, x, v in CF_TAPS:
            c = at(rows, x, 2)
            entry["cf"].append({"tap": tap, "x_L": x, "measured": v, "computed": round(c, 7),
                                "difference_pct": round(100 * (c / v - 1), 1),
                                "within_uncertainty": abs(c - v) <= CF_UNCERTAINTY})
        out["runs"][os.path.basename(os.path.normpath(run))] = entry
        print(f"{run}: U {U} m/s, Re_L {Re:.3g}, {len(rows)} faces")
        print(f"  {'tap':5s} {'x/L':>8s} {'Cp meas':>9s} {'Cp CFD':>9s} {'diff':>8s}")
        for e in entry["cp"]:
            print(f"  {e['tap']:5s} {e['x_L']:8.4f} {e['measured']:9.4f} {e['computed']:9.4f} {e['difference']:+8.4f}")
        print(f"  {'tap':5s} {'x/L':>8s} {'Cf meas':>9s} {'Cf CFD':>9s} {'diff':>8s}")
        for e in entry["cf"]:
            print(f"  {e['tap']:5s} {e['x_L']:8.4f} {e['measured']:9.2e} {e['computed']:9.2e} {e['difference_pct']:+7.1f}%")
    dest = os.path.join(HERE, "surface-distribution.json")
    with open(dest, "w") as f:
        json.dump(out, f, indent=1)
    print("written to", dest)


if __name__ == "__main__":
    main()

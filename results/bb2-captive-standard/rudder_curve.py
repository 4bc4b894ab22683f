#!/usr/bin/env python3
"""The stern planes' rudder curve in freerun's CFD beside the fitted and provisional sets.

programme-rudder-curve.json: the straight rudder sweep 2.5 to 30 deg and the rotating arm at
r' = 0.9 with rudder 0, +-10, +-20 deg, at 1.19 m/s. The CFD campaign (coarse casing level,
the standard level's settings) is run first:

    freerun cfd captive results/bb2-captive-standard/programme-rudder-curve.json --engine native \\
        --vehicle cases/bb2/vehicle.json --mesh cases/bb2/cfd-mesh-casing.json --level coarse \\
        --settings cases/bb2/cfd-captive-casing.json -o /tmp/rudder-curve        # 12 runs, about 1 min
    python3 results/bb2-captive-standard/rudder_curve.py build/freerun /tmp/rudder-curve

This flies the same programme with the fast model (`freerun captive --model rom`) and the
vehicle's CFD-identified set and the provisional set, and writes rudder-curve.json: per
record the CFD's Y and N about the CG, the stern planes' share and their mean sampled angle
of attack, and the two sets' Y and N. Nothing is fitted here.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
PROGRAMME = os.path.join(HERE, "programme-rudder-curve.json")
SETS = {"cfd_set": "cases/bb2/coefficients-cfd-coarse.json", "provisional_set": "cases/bb2/coefficients-provisional.json"}


def record_names(campaign):
    """The records of a campaign directory in its campaign.json order (CFD: "runs", fast model: "records")."""
    with open(os.path.join(campaign, "campaign.json")) as f:
        c = json.load(f)
    return [r["name"] if isinstance(r, dict) else r for r in c.get("runs", c.get("records", []))]


def final_row(campaign, name):
    with open(os.path.join(campaign, name + ".json")) as f:
        side = json.load(f)
    with open(os.path.join(campaign, side["csv"])) as f:
        rows = list(csv.DictReader(f))
    return side, rows[-1]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    freerun, cfd = sys.argv[1], sys.argv[2]
    names = record_names(cfd)
    out = {"what": __doc__.split("\n\n")[0], "programme": os.path.relpath(PROGRAMME, ROOT), "records": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for key, cset in SETS.items():
            subprocess.run([freerun, "captive", PROGRAMME, "--model", "rom", "--coefficients", os.path.join(ROOT, cset),
                            "-o", os.path.join(tmp, key)], check=True, stdout=subprocess.DEVNULL)
        for n in names:
            side, row = final_row(cfd, n)
            planes = [p for p in side["producer"]["planes"] if p["name"] in ("up_port", "up_stbd", "down_stbd", "down_port")]
            rec = {"delta_r_deg": float(row["delta_r_deg"]), "r_degps": float(row["r_degps"]),
                   "r_prime": float(row["r_degps"]) * 3.14159265358979 / 180 * side["reference_length_m"] / side["speed_mps"],
                   "cfd": {"Y_N": float(row["Y_N"]), "N_Nm": float(row["N_Nm"]),
                           "stern_planes_Y_N": sum(p["force_N"][1] for p in planes),
                           "stern_planes_N_Nm": sum(p["moment_Nm"][2] for p in planes),
                           "stern_planes_mean_alpha_deg": [round(p["mean_alpha_deg"], 3) for p in planes]}}
            for key in SETS:
                _, r = final_row(os.path.join(tmp, key), n)
                rec[key] = {"Y_N": float(r["Y_N"]), "N_Nm": float(r["N_Nm"])}
            out["records"][n] = rec
        out["cfd_freerun_version"] = side["freerun_version"]
    out["freerun_version"] = subprocess.run([freerun, "--version"], capture_output=True, text=True).stdout.strip()
    # rudder slope dN/d(delta_r), N m per deg: straight (secants from 0) and in the r' = 0.9 arm (+-10, +-20)
    R = out["records"]
    slopes = {}
    for key in ["cfd"] + list(SETS):
        s = {f"straight_secant_{d}": R[f"rudder_dr{d}"][key]["N_Nm"] / float(d) for d in ("2.5", "10", "20", "30")
             if f"rudder_dr{d}" in R}
        for d in ("10", "20"):
            a, b = f"arm-turn-rudder_r0.9_dr{d}", f"arm-turn-rudder_r0.9_dr-{d}"
            if a in R and b in R:
                s[f"arm_r0.9_pm{d}"] = (R[a][key]["N_Nm"] - R[b][key]["N_Nm"]) / (2 * float(d))
        slopes[key] = {k: round(v, 3) for k, v in s.items()}
    out["rudder_slope_Nm_per_deg"] = slopes
    dest = os.path.join(HERE, "rudder-curve.json")
    with open(dest, "w") as f:
        json.dump(out, f, indent=1)
    print(f"{'record':28s} {'N CFD':>9s} {'N cfd set':>10s} {'N prov':>9s} {'Y CFD':>8s} {'Y cfd set':>10s} {'Y prov':>8s}")
    for n, r in R.items():
        print(f"{n:28s} {r['cfd']['N_Nm']:9.1f} {r['cfd_set']['N_Nm']:10.1f} {r['provisional_set']['N_Nm']:9.1f} "
              f"{r['cfd']['Y_N']:8.1f} {r['cfd_set']['Y_N']:10.1f} {r['provisional_set']['Y_N']:8.1f}")
    for key, s in slopes.items():
        print(f"dN/ddelta_r (N m/deg), {key:16s} " + "  ".join(f"{k} {v:.2f}" for k, v in s.items()))
    print("written to", dest)


if __name__ == "__main__":
    sys.exit(main())

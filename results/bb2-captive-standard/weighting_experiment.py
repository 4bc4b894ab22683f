#!/usr/bin/env python3
"""Does the fit's weighting, or its linear rudder, make the fast model's BB2 turns tight?

The vehicle's CFD-identified set (cases/bb2/coefficients-cfd-coarse.json) comes from the
standard level's 124 CFD records, fitted with the default feasible-GLS weighting (each
record and axis weighted by its own residual after a first pass weighted by its force
level). The rudder curve (rudder-curve.json) shows that this set's rudder is 28 % weak in
the straight sweep and 55 % strong in the r' = 0.9 arm. This refits the same records six
ways and flies the fast model with each set:

  default          freerun identify as the pipeline runs it (must give the vehicle's set)
  relative         --reweight-passes 0: every record and axis weighted by its force level
  no-r-dr          the default, with Y'|r|dr and N'|r|dr dropped
  stall            the default, with the opt-in stall terms Y'dr^3 and N'dr^3 added
  stall-relative   the stall terms and --reweight-passes 0
  stall-no-r-dr    the stall terms, without Y'|r|dr and N'|r|dr

    freerun cfd captive cases/bb2/programme-standard-turns.json --engine native \\
        --vehicle cases/bb2/vehicle.json --mesh cases/bb2/cfd-mesh-casing.json --level coarse \\
        --settings cases/bb2/cfd-captive-casing.json --parallel-runs 2 -o /tmp/std-campaign   # about 15 min on 2 cores
    python3 results/bb2-captive-standard/weighting_experiment.py build/freerun /tmp/std-campaign [/tmp/rudder-curve]

The turns: the fast model's 20 and 30 deg port turns at the CFD's fixed 273.9 rpm
(turn-port-*-cfd.json), beside the coarse CFD free runs (results/bb2-freerun/summary.json,
coarse-casing-wf) and MARIN. With the rudder-curve campaign (rudder_curve.py) as third
argument, each set also flies that programme. Writes weighting-experiment.json; the sets
themselves stay in a scratch directory. Nothing here replaces the vehicle's set.
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from swap_attribution import KEYS, fly  # noqa: E402
from rudder_curve import final_row, record_names  # noqa: E402
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CASES = os.path.join(ROOT, "cases", "bb2")
VARIANTS = {"default": [], "relative": ["--reweight-passes", "0"],
            "no-r-dr": ["--drop-term", "Yabsrdr", "--drop-term", "Nabsrdr"]}
STALL = ["--add-term", "Ydrdrdr", "--add-term", "Ndrdrdr"]
VARIANTS.update({"stall": STALL, "stall-relative": STALL + VARIANTS["relative"],
                 "stall-no-r-dr": STALL + VARIANTS["no-r-dr"]})
TURNS = ["turn-port-20-cfd", "turn-port-30-cfd"]


def final_N(campaign):
    """The last sample's N (N m) of every record in a campaign directory, by name."""
    return {n: float(final_row(campaign, n)[1]["N_Nm"]) for n in sorted(record_names(campaign))}


def rudder_records(freerun, coeffs, out):
    prog = os.path.join(HERE, "programme-rudder-curve.json")
    subprocess.run([freerun, "captive", prog, "--model", "rom", "--coefficients", coeffs, "-o", out], check=True,
                   stdout=subprocess.DEVNULL)
    return final_N(out)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    freerun, records = sys.argv[1], sys.argv[2]
    rudder_cfd = sys.argv[3] if len(sys.argv) == 4 else None
    with open(os.path.join(ROOT, "results", "bb2-freerun", "summary.json")) as f:
        summary = json.load(f)
    cfd = {}
    for m in TURNS:
        key = m.replace("-cfd", "")
        run = summary["manoeuvres"][key]["cfd"]["coarse-casing-wf"]
        cfd[m] = {k: run[k] for k in KEYS}
    with open(os.path.join(CASES, "marin-turning.json")) as f:
        marin = json.load(f)["manoeuvres"]
    out = {"what": __doc__.split("\n\n")[0], "records": os.path.basename(os.path.normpath(records)),
           "freerun_version": subprocess.run([freerun, "--version"], capture_output=True, text=True).stdout.strip(),
           "cfd_free_run_coarse_casing_wf": cfd, "marin": {m: marin[m.replace("-cfd", "")] for m in TURNS}, "fits": {}}
    if rudder_cfd:
        out["rudder_curve_cfd_N_Nm"] = final_N(rudder_cfd)
    with tempfile.TemporaryDirectory() as tmp:
        for name, extra in VARIANTS.items():
            cf = os.path.join(tmp, name + ".json")
            subprocess.run([freerun, "identify", records, "--vehicle", os.path.join(CASES, "vehicle.json"), "--base",
                            os.path.join(CASES, "coefficients-provisional.json"), "-o", cf,
                            "--report", os.path.join(tmp, name + ".md"), *extra], check=True, stdout=subprocess.DEVNULL)
            with open(cf) as f:
                terms = json.load(f)["terms"]
            fit = {"options": extra, "terms": {k: terms[k]["value"] for k in
                                               ("Ydr", "Ndr", "Ydrdrdr", "Ndrdrdr", "Yabsrdr", "Nabsrdr", "Yv", "Nv", "Yr", "Nr", "Nvabsv",
                                                "Nrabsr", "Yvabsr", "Nabsvr") if k in terms},
                   "turns": fly(freerun, cf, os.path.join(tmp, name), TURNS)}
            fit["against_cfd_percent"] = {m: {k: round(100 * (fit["turns"][m][k] - cfd[m][k]) / cfd[m][k], 1) for k in KEYS}
                                          for m in TURNS}
            if rudder_cfd:
                fit["rudder_curve_N_Nm"] = rudder_records(freerun, cf, os.path.join(tmp, name + "-rudder"))
            if name == "default":
                with open(os.path.join(CASES, "coefficients-cfd-coarse.json")) as f:
                    vehicle_set = json.load(f)["terms"]
                worst = max(abs(terms[k]["value"] - vehicle_set[k]["value"]) / max(abs(vehicle_set[k]["value"]), 1e-12)
                            for k in vehicle_set if k in terms)
                fit["largest_relative_difference_from_the_vehicle_set"] = worst
            out["fits"][name] = fit
    dest = os.path.join(HERE, "weighting-experiment.json")
    with open(dest, "w") as f:
        json.dump(out, f, indent=1)
    td = "tactical_diameter_L"
    print(f"{'fit':14s} {'20 deg TD':>10s} {'vs CFD':>8s} {'30 deg TD':>10s} {'vs CFD':>8s}   N'dr      N'|r|dr   N'dr^3")
    print(f"{'CFD run':14s} {cfd[TURNS[0]][td]:10.3f} {'':8s} {cfd[TURNS[1]][td]:10.3f}")
    for name, fit in out["fits"].items():
        t = fit["turns"]
        print(f"{name:14s} {t[TURNS[0]][td]:10.3f} {fit['against_cfd_percent'][TURNS[0]][td]:+7.1f}% "
              f"{t[TURNS[1]][td]:10.3f} {fit['against_cfd_percent'][TURNS[1]][td]:+7.1f}%   "
              f"{fit['terms'].get('Ndr', 0):.5f}  {fit['terms'].get('Nabsrdr', 0):.5f}  "
              f"{fit['terms'].get('Ndrdrdr', 0):.5f}")
    if "default" in out["fits"]:
        print("default fit against the vehicle's set: largest relative difference",
              out["fits"]["default"]["largest_relative_difference_from_the_vehicle_set"])
    print("written to", dest)


if __name__ == "__main__":
    sys.exit(main())

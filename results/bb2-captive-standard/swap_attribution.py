#!/usr/bin/env python3
"""Which CFD-identified coefficients make the fast model's BB2 turns tight.

The fast model with the CFD-identified set (cases/bb2/coefficients-cfd-coarse.json) turns
41 to 49 % tighter than MARIN in tactical diameter; with the provisional set
(coefficients-provisional.json) it is close to MARIN. This swaps one group of terms at a
time between the two sets, in both directions, and runs the fast model's 20 and 30 deg
port turns with each hybrid set:

  cfd + provisional GROUP : how much of the gap that group closes;
  provisional + cfd GROUP : how much of the gap that group opens.

A term absent from a set is zero in it. Nothing here is a fit or a correction: the hybrid
sets are diagnostics and are not written anywhere but a scratch directory.

    python3 results/bb2-captive-standard/swap_attribution.py build/freerun [-o out.json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CASES = os.path.join(ROOT, "cases", "bb2")
MARIN = {"turn-port-20": {"advance_L": 2.60, "transfer_L": 1.58, "tactical_diameter_L": 3.28, "turning_radius_L": 1.55},
         "turn-port-30": {"advance_L": 2.17, "transfer_L": 1.23, "tactical_diameter_L": 2.80, "turning_radius_L": 1.42}}
GROUPS = [
    ("Yv", ["Yv"]), ("Nv", ["Nv"]), ("Yr", ["Yr"]), ("Nr", ["Nr"]),
    ("linear sway-yaw Yv Nv Yr Nr", ["Yv", "Nv", "Yr", "Nr"]),
    ("Yv|v|", ["Yvabsv"]), ("Nv|v|", ["Nvabsv"]), ("Yr|r|", ["Yrabsr"]), ("Nr|r|", ["Nrabsr"]),
    ("Y|v|r N|v|r (cfd only)", ["Yvabsr", "Nabsvr"]),
    ("cross-flow Yv|v| Nv|v| Yr|r| Nr|r| Y|v|r N|v|r", ["Yvabsv", "Nvabsv", "Yrabsr", "Nrabsr", "Yvabsr", "Nabsvr"]),
    ("rudder Ydr Ndr", ["Ydr", "Ndr"]),
    ("rudder in the turn Y|r|dr N|r|dr (cfd only)", ["Yabsrdr", "Nabsrdr"]),
    ("rudder Ydr Ndr Y|r|dr N|r|dr", ["Ydr", "Ndr", "Yabsrdr", "Nabsrdr"]),
    ("surge X*", None),  # every X term
    ("added mass Yvdot Nvdot Yrdot Nrdot", ["Yvdot", "Nvdot", "Yrdot", "Nrdot"]),
    ("roll K*, Yp, Np", "roll"),
    ("vertical Z*, M*", "vertical"),
]


def terms_of(group, terms):
    if group is None:
        return [k for k in terms if k.startswith("X")]
    if group == "roll":
        return [k for k in terms if k.startswith("K") or k in ("Yp", "Np", "Ypabsp", "Ypdot", "Npdot")]
    if group == "vertical":
        return [k for k in terms if k.startswith("Z") or k.startswith("M")]
    return group


def hybrid(base, donor, names):
    out = json.loads(json.dumps(base))
    for k in names:
        if k in donor["terms"]:
            out["terms"][k] = donor["terms"][k]
        else:
            out["terms"].pop(k, None)
    return out


KEYS = ["advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L"]


def fly(freerun, cfile, out, manoeuvres):
    """The fast model's turning metrics of BB2 with the coefficient file cfile, per manoeuvre."""
    man = [os.path.join(CASES, "manoeuvres", m + ".json") for m in manoeuvres]
    subprocess.run([freerun, "simulate", os.path.join(CASES, "vehicle.json"), *man, "--coefficients", cfile, "-o", out],
                   check=True, stdout=subprocess.DEVNULL)
    res = {}
    for m in manoeuvres:
        with open(os.path.join(out, m, "metrics.json")) as f:
            met = json.load(f)
        res[m] = {k: met[k] for k in KEYS}
    return res


def run(freerun, coeffs, tmp, label):
    cfile = os.path.join(tmp, label + ".json")
    with open(cfile, "w") as f:
        json.dump(coeffs, f)
    return fly(freerun, cfile, os.path.join(tmp, label), list(MARIN))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("freerun")
    ap.add_argument("-o", "--output", default=os.path.join(HERE, "swap-attribution.json"))
    a = ap.parse_args()
    with open(os.path.join(CASES, "coefficients-cfd-coarse.json")) as f:
        cfd = json.load(f)
    with open(os.path.join(CASES, "coefficients-provisional.json")) as f:
        prov = json.load(f)
    version = subprocess.run([a.freerun, "--version"], capture_output=True, text=True).stdout.strip()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        ref = {"cfd": run(a.freerun, cfd, tmp, "cfd"), "provisional": run(a.freerun, prov, tmp, "provisional")}
        for i, (name, group) in enumerate(GROUPS):
            names = sorted(set(terms_of(group, cfd["terms"])) | set(terms_of(group, prov["terms"])))
            rows.append({"group": name, "terms": names,
                         "cfd_with_provisional_group": run(a.freerun, hybrid(cfd, prov, names), tmp, f"c{i}"),
                         "provisional_with_cfd_group": run(a.freerun, hybrid(prov, cfd, names), tmp, f"p{i}")})
    summary = {"what": __doc__.split("\n\n")[0], "freerun_version": version, "marin": MARIN, "reference": ref,
               "swaps": rows}
    with open(a.output, "w") as f:
        json.dump(summary, f, indent=1)
    td = "tactical_diameter_L"
    print(f"{'group':50s} {'20 deg TD: cfd+prov':>20s} {'prov+cfd':>9s} {'30 deg TD: cfd+prov':>20s} {'prov+cfd':>9s}")
    print(f"{'(cfd set / provisional set / MARIN)':50s} {ref['cfd']['turn-port-20'][td]:20.2f} "
          f"{ref['provisional']['turn-port-20'][td]:9.2f} {ref['cfd']['turn-port-30'][td]:20.2f} "
          f"{ref['provisional']['turn-port-30'][td]:9.2f}   MARIN 3.28 / 2.80")
    for r in rows:
        print(f"{r['group']:50s} {r['cfd_with_provisional_group']['turn-port-20'][td]:20.2f} "
              f"{r['provisional_with_cfd_group']['turn-port-20'][td]:9.2f} "
              f"{r['cfd_with_provisional_group']['turn-port-30'][td]:20.2f} "
              f"{r['provisional_with_cfd_group']['turn-port-30'][td]:9.2f}")
    print("written to", a.output)


if __name__ == "__main__":
    sys.exit(main())

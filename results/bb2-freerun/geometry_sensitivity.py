#!/usr/bin/env python3
"""How much of the CFD turn's miss against MARIN could the assumed appendages explain?

BB2's stern planes and sail are freerun's assumptions (cases/bb2/README.md): no drawing of
them is public. This runs the coarse casing free run (cases/bb2/cfd-freerun-coarse-casing.json,
the standard level's) with one assumption changed at a time and reports the turning metrics
beside the unchanged run. The variants are sensitivities, not candidates: none of them is
adopted, and none was chosen to bring a number to MARIN's.

    python3 results/bb2-freerun/geometry_sensitivity.py FREERUN WORK [--only LABEL ...]

FREERUN is the freerun binary, WORK a scratch directory. Each variant's vehicle and settings
are written to WORK (vehicle-LABEL.json, settings-LABEL.json) and run into WORK/out-LABEL
with OMP_NUM_THREADS=1, one after another; a variant whose metrics.json exists is not run
again. Then results/bb2-freerun/geometry-sensitivity.json is written from every variant that
has finished in WORK; the variants the file already holds and WORK does not keep their rows
(and their change against their base, which is recomputed only between rows of one freerun version).

Variants (the stern planes' tips reach 0.326 m from the axis in the vehicle file; an X-stern
whose tips stay inside the square envelope of the hull's beam and keel, |y|, |z| <= 0.2615 m,
can reach 0.37 m, a span of 0.22 m, which is the span x 1.25 variant):
  base                  the standard level's settings and vehicle
  base-slab015          the planes' slab 0.15 m instead of 0.13 m (the span variants need it:
                        with 0.13 m the outer strip of a 0.22 m plane holds no cell centre)
  span125-slab015       stern-plane span x 1.25 (0.176 -> 0.22 m; area x 1.25)
  chord125              stern-plane chord x 1.25 (0.198 -> 0.2475 m; area x 1.25)
  spanchord125-slab015  both (area x 1.56)
  nosail                the sail's actuator surface left out (the casing stays meshed)
  stall30               the section model's stall angle 30 deg instead of 18 deg (low-aspect-
                        ratio planes stall late; the planes' and the sail's, one setting)
  span080               stern-plane span x 0.8 (0.1408 m; area x 0.8): weaker planes, the
                        direction in which resolved planes differ from the actuator surfaces
                        on SUBOFF (results/openfoam-appended)
  stall12               the section model's stall angle 12 deg instead of 18 deg (the resolved
                        SUBOFF rudder's lift stops growing between 10 and 20 deg; the planes'
                        and the sail's, one setting)
and the 30 deg turn of base-slab015 and span125-slab015, and the 20 deg turn of these two at the
medium level (cfd-freerun-medium-casing.json).
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CASES = os.path.join(ROOT, "cases", "bb2")
KEYS = ["advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L"]
EXTRA = ["radius_at_180_L", "approach_speed_mps", "steady_speed_ratio", "steady_yaw_rate_degps", "steady_drift_deg"]
SPAN, CHORD = 0.176, 0.198  # the vehicle file's stern planes, m


def stern(span=1.0, chord=1.0):
    def f(v):
        v["stern"]["span_m"] = SPAN * span
        v["stern"]["chord_m"] = CHORD * chord
    return f


def slab(t):
    def f(s):
        s["planes"]["thickness_m"] = t
    return f


def stall(deg):
    def f(s):
        s["planes"]["alpha_stall_deg"] = deg
    return f


def no_sail(s):
    s["sail"] = {"carried": False}


COARSE, MEDIUM = "cfd-freerun-coarse-casing.json", "cfd-freerun-medium-casing.json"
# label: (vehicle change, settings change, manoeuvre, what[, the settings file changed])
VARIANTS = {
    "base": (None, None, "turn-port-20-cfd", "the standard level's coarse casing free run"),
    "base-slab015": (None, slab(0.15), "turn-port-20-cfd", "planes' slab 0.15 m"),
    "span125-slab015": (stern(span=1.25), slab(0.15), "turn-port-20-cfd", "stern-plane span x 1.25, slab 0.15 m"),
    "chord125": (stern(chord=1.25), None, "turn-port-20-cfd", "stern-plane chord x 1.25"),
    "spanchord125-slab015": (stern(1.25, 1.25), slab(0.15), "turn-port-20-cfd",
                             "stern-plane span and chord x 1.25, slab 0.15 m"),
    "nosail": (None, no_sail, "turn-port-20-cfd", "no sail actuator surface"),
    "stall30": (None, stall(30.0), "turn-port-20-cfd", "the planes' and the sail's stall angle 30 deg instead of 18"),
    "span080": (stern(span=0.8), None, "turn-port-20-cfd", "stern-plane span x 0.8"),
    "stall12": (None, stall(12.0), "turn-port-20-cfd", "the planes' and the sail's stall angle 12 deg instead of 18"),
    "base-slab015-turn30": (None, slab(0.15), "turn-port-30-cfd", "planes' slab 0.15 m"),
    "span125-slab015-turn30": (stern(span=1.25), slab(0.15), "turn-port-30-cfd",
                               "stern-plane span x 1.25, slab 0.15 m"),
    "medium-base-slab015": (None, slab(0.15), "turn-port-20-cfd", "medium level, planes' slab 0.15 m", MEDIUM),
    "medium-span125-slab015": (stern(span=1.25), slab(0.15), "turn-port-20-cfd",
                               "medium level, stern-plane span x 1.25, slab 0.15 m", MEDIUM),
}
# the variant each is compared with
BASE_OF = {"span125-slab015": "base-slab015", "spanchord125-slab015": "base-slab015",
           "span125-slab015-turn30": "base-slab015-turn30", "medium-span125-slab015": "medium-base-slab015"}


def variant_inputs(label):
    vchange, schange, _, what = VARIANTS[label][:4]
    settings = VARIANTS[label][4] if len(VARIANTS[label]) > 4 else COARSE
    with open(os.path.join(CASES, "vehicle.json")) as f:
        v = json.load(f)
    v["coefficients"] = os.path.join(CASES, v["coefficients"])
    v["note"] = "SENSITIVITY VARIANT, not a vehicle (results/bb2-freerun/geometry_sensitivity.py): " + what
    if vchange:
        vchange(v)
    with open(os.path.join(CASES, settings)) as f:
        s = json.load(f)
    s["case"] = os.path.join(CASES, s["case"])
    s["steady_start"]["case"] = os.path.join(CASES, s["steady_start"]["case"])
    if schange:
        schange(s)
    return v, s


def write_inputs(work, label):
    v, s = variant_inputs(label)
    vf, sf = os.path.join(work, f"vehicle-{label}.json"), os.path.join(work, f"settings-{label}.json")
    for path, j in ((vf, v), (sf, s)):
        with open(path, "w") as f:
            json.dump(j, f, indent=1)
    return vf, sf


def run(freerun, work, label):
    out = os.path.join(work, "out-" + label)
    if os.path.exists(os.path.join(out, "metrics.json")):
        return
    vf, sf = write_inputs(work, label)
    man = os.path.join(CASES, "manoeuvres", VARIANTS[label][2] + ".json")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    with open(os.path.join(work, label + ".log"), "w") as log:
        subprocess.run([freerun, "cfd", "simulate", sf, vf, man, "-o", out], check=True, env=env, stdout=log,
                       stderr=subprocess.STDOUT)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("freerun")
    ap.add_argument("work")
    ap.add_argument("--only", nargs="*", default=None, help="run only these variants")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    for label in a.only if a.only is not None else VARIANTS:
        if label not in VARIANTS:
            sys.exit(f"geometry_sensitivity.py: unknown variant '{label}' (known: {', '.join(VARIANTS)})")
        run(a.freerun, a.work, label)
    dest = os.path.join(HERE, "geometry-sensitivity.json")
    rows = {}
    if os.path.exists(dest):
        with open(dest) as f:
            rows = json.load(f)["variants"]  # the rows of earlier WORK directories
    for label, (_, _, man, what, *_) in VARIANTS.items():
        mf = os.path.join(a.work, "out-" + label, "metrics.json")
        if not os.path.exists(mf):
            continue
        with open(mf) as f:
            m = json.load(f)
        with open(os.path.join(a.work, "out-" + label, "trajectory.json")) as f:
            t = json.load(f)  # the resolved settings the run used
        v, _ = variant_inputs(label)
        rows[label] = {"what": what, "manoeuvre": man,
                       "settings": VARIANTS[label][4] if len(VARIANTS[label]) > 4 else COARSE, "freerun_version": m.get("freerun_version"),
                       "stern_span_m": round(v["stern"]["span_m"], 6), "stern_chord_m": round(v["stern"]["chord_m"], 6),
                       "sail_carried": t["settings"].get("sail", {}).get("carried"),
                       "planes_thickness_m": t["settings"]["planes"]["thickness_m"],
                       "wall_s": t.get("wall_time_s"), **{k: m.get(k) for k in KEYS + EXTRA}}
    rows = {k: rows[k] for k in VARIANTS if k in rows}  # in the order of VARIANTS; a row of a removed variant goes
    for label, r in rows.items():
        b = BASE_OF.get(label, None if label.endswith("turn30") or label.startswith("medium") else "base")
        if b in rows and b != label and rows[b].get("freerun_version") == r.get("freerun_version"):
            r["compared_with"] = b
            r["change_percent"] = {k: round(100 * (r[k] - rows[b][k]) / rows[b][k], 2) for k in KEYS}
    with open(os.path.join(ROOT, "cases", "bb2", "marin-turning.json")) as f:
        marin = json.load(f)["manoeuvres"]
    out = {"what": __doc__.split("\n\n")[0] + " " + __doc__.split("\n\n")[1].replace("\n", " "),
           "produced_by": "python3 results/bb2-freerun/geometry_sensitivity.py FREERUN WORK",
           "marin": {k: marin[k] for k in ("turn-port-20", "turn-port-30") if k in marin}, "variants": rows}
    with open(dest, "w") as f:
        json.dump(out, f, indent=1)
    print(f"{'variant':24s} " + " ".join(f"{k[:-2]:>18s}" for k in KEYS))
    for label, r in rows.items():
        ch = r.get("change_percent", {})
        print(f"{label:24s} " + " ".join(f"{r[k]:8.3f} ({ch[k]:+6.1f} %)" if k in ch else f"{r[k]:8.3f}          "
                                          for k in KEYS))
    print("written to", dest)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The BB2 bare-hull straight tow at 1.19 m/s (cases/bb2/cfd-tow-medium.json, the free runs' steady
start) on the coarse, medium and fine levels of cases/bb2/cfd-mesh.json, with the wall treatments
automatic (the default) and cell_blended (the one every BB2 result before the default was made
with), to a drag change below 0.05 % over 200 SIMPLE iterations.

  python3 results/bb2-tow/bb2_tow.py cases                # writes cases/tow-<level>-<treatment>.json
  bash results/run_cases.sh build/freerun results/bb2-tow/cases/*.json   # 6 runs
  python3 results/bb2-tow/bb2_tow.py summary build/freerun   # summary.json: drag per run, GCI per treatment

Standard library only; the run reader and the GCI call are results/suboff-resistance/summarise.py's."""
import copy
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LEVELS = ("coarse", "medium", "fine")
TREATMENTS = ("automatic", "cell_blended")


def write_cases():
    base = json.load(open(os.path.join(ROOT, "cases", "bb2", "cfd-tow-medium.json")))
    os.makedirs(os.path.join(HERE, "cases"), exist_ok=True)
    for level in LEVELS:
        for t in TREATMENTS:
            name = "tow-%s-%s" % (level, t)
            c = copy.deepcopy(base)
            c["note"] = ("cases/bb2/cfd-tow-medium.json on the %s level with the %s wall treatment, to a drag change "
                         "below 0.05 %% over 200 iterations (results/bb2-tow/bb2_tow.py)" % (level, t))
            c["mesh"]["path"] = "../../../cases/bb2/cfd-mesh.json"
            c["mesh"]["level"] = level
            c["turbulence"]["wall_treatment"] = t
            c["simple"].update({"iterations": 5000, "force_tolerance": 0.0005, "force_window": 200})
            if level == "fine":
                # the fine level's residuals fall below 1e-6 at 289 iterations while its drag still
                # changes by 0.06 % per 40: there only the drag criterion ends the run
                c["simple"]["residual_tolerance"] = 0.0
                c["note"] += "; residual_tolerance 0 on this level: its residuals fall below 1e-6 before the drag settles"
            c["output"].update({"directory": "../runs/" + name, "checkpoint_interval": 1000})
            with open(os.path.join(HERE, "cases", name + ".json"), "w") as f:
                json.dump(c, f, indent=2)
                f.write("\n")
            print(os.path.join(HERE, "cases", name + ".json"))


def summary(freerun):
    sys.argv = [sys.argv[0], freerun]
    sys.path.insert(0, os.path.join(HERE, "..", "suboff-resistance"))
    import summarise  # noqa: E402  (reads sys.argv[1] for the freerun binary)
    out = {"freerun": "bb2_tow_summary", "produced_by": "results/bb2-tow/bb2_tow.py",
           "case": "cases/bb2/cfd-tow-medium.json at 1.19 m/s, nu 1.139e-6 m^2/s, bare parametric BB2 hull",
           "rows": [], "gci": {}, "automatic_minus_cell_blended_percent": {}}
    by = {}
    for level in LEVELS:
        for t in TREATMENTS:
            d = os.path.join(HERE, "runs", "tow-%s-%s" % (level, t))
            if not os.path.exists(os.path.join(d, "forces.json")):
                continue
            r = summarise.read_run(d, digits=4)
            if r is None:
                continue
            r = {"level": level, "wall_treatment": t, **r}
            out["rows"].append(r)
            by[(level, t)] = r
    for t in TREATMENTS:
        if all((lev, t) in by and by[(lev, t)]["resistance_N"] is not None for lev in LEVELS):
            lv = ("fine", "medium", "coarse")
            out["gci"][t] = {part: {"f": [by[(l, t)][part] for l in lv],
                                    **summarise.gci([by[(l, t)]["cells"] for l in lv], [by[(l, t)][part] for l in lv], dim=3)}
                             for part in ("resistance_N", "pressure_N", "viscous_N")}
    for level in LEVELS:
        a, b = by.get((level, "automatic")), by.get((level, "cell_blended"))
        if a and b and a["resistance_N"] and b["resistance_N"]:
            out["automatic_minus_cell_blended_percent"][level] = {
                part: round(100 * (a[part] / b[part] - 1), 2) for part in ("resistance_N", "pressure_N", "viscous_N")}
    out["versions"] = sorted({r["version"] for r in out["rows"]})
    json.dump(out, open(os.path.join(HERE, "summary.json"), "w"), indent=1)
    print(json.dumps({k: out[k] for k in ("automatic_minus_cell_blended_percent", "gci")}, indent=1))


if __name__ == "__main__":
    if sys.argv[1:2] == ["cases"]:
        write_cases()
    elif sys.argv[1:2] == ["summary"]:
        summary(os.path.abspath(sys.argv[2]))
    else:
        sys.exit(__doc__)

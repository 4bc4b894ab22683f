#!/usr/bin/env python3
"""summary-ssglrr.json of the SSG/LRR-omega plate runs in RUN_DIR (make_cases.py studies rsm and
rsm_yplus): c_f at x = 0.97008 on the resource's family against its SSG/LRR-RSM-w2012 values
(cf_convergence_ssglrrrsm.dat: CFL3D, TAU), the family's order and extrapolated value by `freerun cfd
gci`, the u+ profile at x = 0.97 against Spalding and the resource's profile (uplus_profile.py; runs
with fields.vtk), and the y+ study's c_f at x = 1.5 against the resource's SSG/LRR-w2012 row
(effect_yplus.dat, CFL3D). Usage: summarise_ssglrr.py RUN_DIR [FREERUN]"""
import glob
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import summarise  # noqa: E402

TMR_FAMILY = {  # SSG/LRR-RSM-w2012, c_f at x = 0.97008: CFL3D, TAU
    "545x385": [0.002689866, 0.00269044001], "273x193": [0.002684443, 0.00268344385],
    "137x97": [0.002673703, 0.00266744623], "69x49": [0.002654193, 0.00263055962], "35x25": [0.002625504, 0.00255473763],
}
# SSG/LRR-w2012 (CFL3D) c_f at x = 1.5 on the y+ study's grids: dy1, average y+, c_f
TMR_YPLUS = [(5e-7, 0.09, 0.0025309), (1e-6, 0.19, 0.0025205), (2e-6, 0.37, 0.0025028), (4e-6, 0.74, 0.0024743),
             (8e-6, 1.46, 0.0024334), (16e-6, 2.89, 0.0023916)]


def main():
    run = sys.argv[1]
    freerun = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.dirname(HERE)), "build/freerun")
    s = {"freerun": "tmr_flatplate_ssglrr_summary", "model": "SSGLRR-omega (cfd/models/ssg_lrr_model.hpp), standard wall values",
         "source": "NASA TMR 2DZP flat plate, SSG/LRR-RSM-w2012 (turbmodels.larc.nasa.gov/flatplate_ssglrrrsm.html), "
         "data in ../shared/data/tmr-flatplate (mirror TMBWG/turbmodels at c3966dd)", "family": {}, "yplus": {}}
    for js in sorted(glob.glob(os.path.join(run, "rsm-*.json"))):
        name = os.path.basename(js)[:-5]
        kind = "yplus" if name.startswith("rsm-yplus") else "family"
        r = summarise.result(run, name, 0.97008 if kind == "family" else 1.5)
        if r is None:
            continue
        case = r.pop("case")
        s.setdefault("version", r["version"])
        s.setdefault("configuration", case)
        if kind == "family":
            g = name.split("-")[1]
            r["tmr"] = dict(zip(["CFL3D", "TAU"], TMR_FAMILY[g]))
            r["percent_from_tmr"] = {k: round(100 * (r["cf"] / v - 1), 3) for k, v in r["tmr"].items()}
            r["percent_from_tmr_finest"] = {k: round(100 * (r["cf"] / v - 1), 3)
                                            for k, v in zip(["CFL3D", "TAU"], TMR_FAMILY["545x385"])}
            law = summarise.law_of_the_wall(run, name, "rsme")
            if law:
                r["law_of_the_wall"] = law
        else:
            dy1 = float(name[:-len("-standard")].split("-", 3)[3])  # rsm-yplus-TAG-DY1-standard
            for d, yp, cf in TMR_YPLUS:
                if abs(d - dy1) < 1e-12:
                    r["tmr_cfl3d"] = {"yplus": yp, "cf": cf}
        s[kind][name] = r
    fam = [s["family"].get("rsm-%s-standard" % g) for g in ["137x97", "69x49", "35x25"]]
    if all(fam):
        f = [x["cf"] for x in fam]
        h = [summarise.TMR_CELLS[g] ** -0.5 for g in ["137x97", "69x49", "35x25"]]
        s["family"]["gci"] = {"cf": f, "h": h, "freerun_cfd_gci": summarise.gci(freerun, f, h)}
    tags = sorted({n.split("-")[2] for n in s["yplus"]})  # dx0.08
    for tag in tags:
        base = s["yplus"].get("rsm-yplus-%s-%.1e-standard" % (tag, 5e-7))
        for name, r in s["yplus"].items():
            if base and tag in name and "tmr_cfl3d" in r:
                r["cf_change_from_own_0.09_percent"] = 100 * (r["cf"] / base["cf"] - 1)
                r["tmr_cf_change_from_0.09_percent"] = 100 * (r["tmr_cfl3d"]["cf"] / TMR_YPLUS[0][2] - 1)
    s["note"] = ("y+ grids: the resource's wall-normal recipe (97 points) with x thinned to dx = 0.08 (make_cases.py --dx "
                 "0.08). The version is the build's: the parent commit with the model's sources as they are committed in the "
                 "commit that adds this file, uncommitted then (-dirty).")
    json.dump(s, open(os.path.join(HERE, "summary-ssglrr.json"), "w"), indent=1)
    print(json.dumps({k: v for k, v in s.items() if k != "configuration"}, indent=1)[:8000])


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""summary.json of the TMR flat-plate runs in RUN_DIR (results/tmr-flatplate/run.sh): c_f at x = 0.97008
(family) and x = 1.5 (y+ study), C_D, the average first-cell y+ on the plate, against the resource's
tables (../shared/data/tmr-flatplate: cf_convergence_sstv.dat, cf_incomp_results_sstv.dat,
effect_yplus.dat); the family's observed order and extrapolated value by freerun's GCI (Celik et
al. 2008, `freerun cfd gci`); for the family runs that wrote fields.vtk, u+ against y+ at x = 0.97 against
Spalding and the resource's SST profile (uplus_profile.py). Usage: summarise.py RUN_DIR [FREERUN];
summarise.py --law-of-the-wall RUN_DIR adds only the profiles of RUN_DIR's family runs to the committed
summary."""
import contextlib
import csv
import glob
import io
import json
import os
import subprocess
import sys

import uplus_profile

HERE = os.path.dirname(os.path.abspath(__file__))
TMR_FAMILY = {  # c_f at x = 0.97008 on each grid: CFL3D, FUN3D, FUN3D incompressible, SC/Tetra, GHOST
    "545x385": [0.00269085, 0.00269055, 0.00271736, 0.00272119, 0.00271085],
    "273x193": [0.00268299, 0.00268166, 0.00270981, 0.00271731, 0.00270016],
    "137x97": [0.00266477, 0.00265845, 0.00269119, 0.00270149, 0.00267572],
    "69x49": [0.00262625, 0.00260951, 0.00265305, 0.00267663, 0.00261878],
    "35x25": [0.00255183, 0.00251562, 0.00257930, 0.00264699, 0.00250388],
}
TMR_CELLS = {"137x97": 13056, "69x49": 3264, "35x25": 816}
# CFL3D SST: dy1, average y+, C_d, c_f(x = 1.5)
TMR_YPLUS = [(5e-7, 0.09, 0.56945766879e-02, 0.251987064e-02), (1e-6, 0.19, 0.56710334407e-02, 0.251065381e-02),
             (2e-6, 0.37, 0.56296958009e-02, 0.249443715e-02), (4e-6, 0.74, 0.55614781278e-02, 0.246694894e-02),
             (8e-6, 1.46, 0.54651700964e-02, 0.242723525e-02), (16e-6, 2.89, 0.53719342393e-02, 0.238699187e-02),
             (32e-6, 5.80, 0.54139266013e-02, 0.238177762e-02)]


def wall(run):
    rows = []
    with open(os.path.join(run, "wall.csv")) as f:
        for r in csv.DictReader(f):
            rows.append((float(r["x_m"]), float(r["cf"]), float(r["yP_m"]), float(r["yplus"])))
    rows.sort()
    return rows


def cf_at(rows, x0):
    for a, b in zip(rows, rows[1:]):
        if b[0] >= x0:
            t = (x0 - a[0]) / (b[0] - a[0])
            return a[1] + t * (b[1] - a[1])
    return None


def result(run_dir, name, x0):
    d = os.path.join(run_dir, name)
    if not os.path.exists(os.path.join(d, "wall.csv")):
        return None
    rows = wall(d)
    side = json.load(open(os.path.join(d, "forces.json")))
    with open(os.path.join(d, "forces.csv")) as f:
        last = list(csv.DictReader(f))[-1]
    log = open(os.path.join(run_dir, name + ".log")).read().splitlines()
    # first-cell y+ of the resource: the first grid spacing (twice the cell centre's distance) in wall units
    ypl = [2 * r[3] for r in rows if 0 < r[0] <= 2]
    return {"cf": cf_at(rows, x0), "x": x0, "CD": float(last["plate_total_X_N"]) / (0.5 * 0.01),
            "iterations": int(last["iteration"]), "first_cell_yplus_mean": sum(ypl) / len(ypl),
            "cell_centre_yplus_mean": sum(ypl) / len(ypl) / 2, "status": ([l for l in log if "converged" in l or "limit" in l or "tolerance" in l] or ["?"])[-1],
            "version": side.get("version"), "case": side.get("case")}


def gci(freerun, f, h):
    out = subprocess.run([freerun, "cfd", "gci", "--h", *map(str, h), "--f", *map(str, f)], capture_output=True, text=True)
    return out.stdout.strip() + out.stderr.strip()


def law_of_the_wall(run_dir, name, tag="sstv"):
    """uplus_profile.py's summary line (largest deviations for 30 < y+ < 300) of a run with fields.vtk,
    against the resource's profile `tag` (sstv: SST, rsme: SSG/LRR-omega); None without fields.vtk."""
    if not os.path.exists(os.path.join(run_dir, name, "fields.vtk")):
        return None
    out = io.StringIO()
    argv, sys.argv = sys.argv, ["uplus_profile.py", os.path.join(run_dir, name), tag]
    with contextlib.redirect_stdout(out):
        uplus_profile.main()
    sys.argv = argv
    return json.loads(out.getvalue().splitlines()[-1])


def main():
    if sys.argv[1] == "--law-of-the-wall":
        path = os.path.join(HERE, "summary.json")
        s = json.load(open(path))
        for js in sorted(glob.glob(os.path.join(sys.argv[2], "family-*.json"))):
            name = os.path.basename(js)[:-5]
            law = law_of_the_wall(sys.argv[2], name)
            if law and name in s["family"]:
                s["family"][name]["law_of_the_wall"] = law
                print(name, law)
        json.dump(s, open(path, "w"), indent=1)
        return
    run = sys.argv[1]
    freerun = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.dirname(HERE)), "build/app/freerun")
    s = {"freerun": "tmr_flatplate_summary", "source": "NASA TMR 2DZP flat plate (turbmodels.larc.nasa.gov/flatplate.html), "
         "data in ../shared/data/tmr-flatplate (mirror TMBWG/turbmodels at c3966dd)", "family": {}, "yplus": {}, "wallfn": {}}
    for js in sorted(glob.glob(os.path.join(run, "*.json"))):
        name = os.path.basename(js)[:-5]
        kind = name.split("-")[0]
        x0 = 0.97008 if kind == "family" else 1.5
        r = result(run, name, x0)
        if r is None:
            log = os.path.join(run, name + ".log")
            if os.path.exists(log):  # started, stopped before it converged: its last progress line
                lines = [l for l in open(log).read().splitlines() if l.startswith("iter")]
                s.setdefault("stopped_unconverged", {})[name] = lines[-1] if lines else "no iteration"
            continue
        case = r.pop("case")
        s.setdefault("version", r["version"])
        s.setdefault("configuration", case)
        law = law_of_the_wall(run, name) if kind == "family" else None
        if law:
            r["law_of_the_wall"] = law
        s[kind][name] = r
    # grid by grid against the resource, and the family's order
    for t in ["standard", "automatic", "cell_blended"]:
        fam = [s["family"].get("family-%s-%s" % (g, t)) for g in ["137x97", "69x49", "35x25"]]
        if all(fam):
            f = [x["cf"] for x in fam]
            h = [TMR_CELLS[g] ** -0.5 for g in ["137x97", "69x49", "35x25"]]
            s["family"]["gci_" + t] = {"cf": f, "h": h, "freerun_cfd_gci": gci(freerun, f, h)}
    for name, r in s["family"].items():
        if name.startswith("family-"):
            g = name.split("-")[1]
            r["tmr"] = dict(zip(["CFL3D", "FUN3D", "FUN3D_incompressible", "SC/Tetra", "GHOST"], TMR_FAMILY[g]))
    tags = sorted({n.split("-")[1] + "-" for n in s["yplus"] if n.split("-")[1].startswith("dx")} | {""})
    for tag, t in [(tag, t) for tag in tags for t in ["standard", "automatic", "cell_blended"]]:
        base = s["yplus"].get("yplus-%s%.1e-%s" % (tag, 5e-7, t))
        for dy1, yp, cd, cf in TMR_YPLUS:
            r = s["yplus"].get("yplus-%s%.1e-%s" % (tag, dy1, t))
            if r is None:
                continue
            r["tmr_cfl3d"] = {"yplus": yp, "CD": cd, "cf": cf, "cf_change_from_0.09_percent": 100 * (cf / TMR_YPLUS[0][3] - 1)}
            if base:
                r["cf_change_from_own_0.09_percent"] = 100 * (r["cf"] / base["cf"] - 1)
                r["cf_change_minus_cfl3d_percent"] = r["cf_change_from_own_0.09_percent"] - r["tmr_cfl3d"]["cf_change_from_0.09_percent"]
    for name, r in s["wallfn"].items():
        tag = name.split("-")[1] + "-" if name.split("-")[1].startswith("dx") else ""
        for t in ["standard", "automatic"]:
            ref = s["yplus"].get("yplus-%s%.1e-%s" % (tag, 5e-7, t))
            if ref:
                r["cf_change_from_%s_0.09_percent" % t] = 100 * (r["cf"] / ref["cf"] - 1)
    s["note"] = ("y+ and wall-function grids: the resource's wall-normal recipe (97 points) with x thinned to dx = 0.08 "
                 "(make_cases.py --dx 0.08), run on a loaded shared machine; y+ is the resource's (first spacing in wall "
                 "units). automatic below y+ 11.53 is sublayer_corrected (the same equations), so it is not run separately. "
                 "'stopped_unconverged' (when present): runs stopped by hand before the drag settled. Each run carries the "
                 "version that made it (-dirty: the working tree of the commit that adds this file).")
    json.dump(s, open(os.path.join(HERE, "summary.json"), "w"), indent=1)
    print(json.dumps({k: v for k, v in s.items() if k != "configuration"}, indent=1)[:6000])


if __name__ == "__main__":
    main()

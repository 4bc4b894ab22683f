#!/usr/bin/env python3
"""Model form: k-omega SST against Spalart-Allmaras in OpenFOAM's simpleFoam on freerun's
wall-resolved SUBOFF mesh.

For each speed, `freerun cfd captive --engine openfoam --write-only` writes the straight tow
of bench/openfoam (the mesh `cases/suboff/cfd-mesh-wall-top-speed.json`, medium, the same
case as the 17.78 kn archive of results/openfoam-crosscheck/benchmark-simplefoam-17.99kn.md). The case runs
as written (kOmegaSST) and as a copy with Spalart-Allmaras: constant/turbulenceProperties
RASModel SpalartAllmaras; nuTilda = 3 nu at the inlet and in the field (the usual free
stream of the model, nu_t/nu about 0.2), 0 on the hull; nut on the hull
nutLowReWallFunction (y+ < 1); div(phi,nuTilda) bounded Gauss upwind as k and omega; the
same solver and relaxation as k and omega. Two cases run at a time, one core each.
Writes turbulence-models.json and turbulence-models.md beside this script.

Usage: python3 results/suboff-resistance/turbulence_models.py build/freerun [WORK] [SPEED_KN ...]
"""
import json, os, re, shutil, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from summarise import MEASURED  # the tank's resistance, reference.md 2.1
KN = 1852.0 / 3600.0


def write_case(fr, work, kn):
    out = os.path.join(work, f"{kn:g}kn")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    prog = open(os.path.join(ROOT, "bench/openfoam/tow-programme.json")).read()
    assert '"speed_mps": 3.046' in prog
    open(os.path.join(out, "tow-programme.json"), "w").write(prog.replace('"speed_mps": 3.046', f'"speed_mps": {kn * KN:.6g}'))
    subprocess.run([fr, "cfd", "captive", os.path.join(out, "tow-programme.json"), "--engine", "openfoam", "--vehicle",
                    os.path.join(ROOT, "cases/suboff/vehicle.json"), "--mesh", os.path.join(ROOT, "cases/suboff/cfd-mesh-wall-top-speed.json"),
                    "--level", "medium", "--settings", os.path.join(ROOT, "bench/openfoam/openfoam-settings.json"), "--write-only",
                    "-o", os.path.join(out, "openfoam")], check=True, stdout=subprocess.DEVNULL)
    sst = os.path.join(out, "openfoam/cases/tow")
    sa = sst + "-sa"
    shutil.copytree(sst, sa)
    edit(os.path.join(sa, "constant/turbulenceProperties"), lambda s: s.replace("RASModel        kOmegaSST;", "RASModel        SpalartAllmaras;"))
    k = open(os.path.join(sa, "initial/k")).read()
    kinf = re.search(r"internalField\s+uniform\s+([0-9.eE+-]+);", k).group(1)
    nu = float(re.search(r"nu\s+(?:\[[^]]*\]\s*)?([0-9.eE+-]+);", open(os.path.join(sa, "constant/transportProperties")).read()).group(1))
    t = k.replace("object      k;", "object      nuTilda;").replace("[0 2 -2 0 0 0 0]", "[0 2 -1 0 0 0 0]").replace(kinf, f"{3 * nu:.6e}")
    t = re.sub(r"(hull\s*\{)[^}]*\}", r"\1\n        type            fixedValue;\n        value           uniform 0;\n    }", t)
    open(os.path.join(sa, "initial/nuTilda"), "w").write(t)
    edit(os.path.join(sa, "initial/nut"),
         lambda s: re.sub(r"(hull\s*\{)[^}]*\}", r"\1\n        type            nutLowReWallFunction;\n        value           uniform 0;\n    }", s))
    edit(os.path.join(sa, "system/fvSchemes"),
         lambda s: s.replace("    div(phi,omega)  bounded Gauss upwind;\n", "    div(phi,omega)  bounded Gauss upwind;\n    div(phi,nuTilda) bounded Gauss upwind;\n"))
    edit(os.path.join(sa, "system/fvSolution"), lambda s: s.replace('"(U|k|omega)"', '"(U|k|omega|nuTilda)"').replace('"(k|omega)"', '"(k|omega|nuTilda)"'))
    return sst, sa


def edit(path, f):
    s = open(path).read()
    t = f(s)
    if t == s:
        raise SystemExit(f"{path}: the edit for Spalart-Allmaras found nothing to change")
    open(path, "w").write(t)


def collect(case):
    status = open(os.path.join(case, "freerun-status")).read().strip()
    wedge = json.load(open(os.path.join(case, "case.json")))["mesh"]["wedge_angle_deg"]
    rows = [l for l in open(os.path.join(case, "postProcessing/forces/0/force.dat")) if not l.startswith("#")]
    num = lambda l: [float(x) for x in re.findall(r"[-+0-9.eE]+", l)]
    last = num(rows[-1])
    scale = 360.0 / wedge
    tot = [num(l)[1] * scale for l in rows[-100:]]
    log = open(os.path.join(case, "log.simpleFoam")).read()
    return {"status": status, "iterations": int(last[0]), "converged": "SIMPLE solution converged" in log,
            "resistance_N": last[1] * scale, "pressure_N": last[4] * scale, "viscous_N": last[7] * scale,
            "band_last_100_N": [min(tot), max(tot)]}


def main():
    fr = os.path.abspath(sys.argv[1])
    work = sys.argv[2] if len(sys.argv) > 2 else "/tmp/freerun-turbulence-models"
    speeds = [float(x) for x in sys.argv[3:]] or [5.92, 10.0, 13.92, 17.78]
    cases = []
    for kn in speeds:
        sst, sa = write_case(fr, work, kn)
        cases += [(kn, "kOmegaSST", sst), (kn, "SpalartAllmaras", sa)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for i in range(0, len(cases), 2):
        procs = [subprocess.Popen(["bash", os.path.join(c[2], "run.sh")], env=env, stdout=subprocess.DEVNULL) for c in cases[i:i + 2]]
        for p in procs:
            p.wait()
    version = subprocess.run([fr, "--version"], capture_output=True, text=True).stdout.strip()
    rows = []
    for kn, model, case in cases:
        r = collect(case)
        r.update({"speed_kn": kn, "model": model, "measured_N": MEASURED[kn],
                  "error_pct": round(100 * (r["resistance_N"] / MEASURED[kn] - 1), 3)})
        rows.append(r)
    out = {"freerun": "suboff_turbulence_models", "produced_by": "results/suboff-resistance/turbulence_models.py",
           "case_writer": version, "openfoam": "v1912 (Debian), simpleFoam, serial",
           "mesh": "cases/suboff/cfd-mesh-wall-top-speed.json, medium (19,200 cells, 5 deg wedge)", "rows": rows}
    json.dump(out, open(os.path.join(HERE, "turbulence-models.json"), "w"), indent=1)
    by = {(r["speed_kn"], r["model"]): r for r in rows}
    with open(os.path.join(HERE, "turbulence-models.md"), "w") as f:
        f.write("| kn | measured N | SST N (pressure / viscous) | SA N (pressure / viscous) | SA - SST | SST error | SA error | iterations SST / SA |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        for kn in speeds:
            a, b = by[(kn, "kOmegaSST")], by[(kn, "SpalartAllmaras")]
            f.write(f"| {kn:g} | {MEASURED[kn]} | {a['resistance_N']:.2f} ({a['pressure_N']:.2f} / {a['viscous_N']:.2f}) | "
                    f"{b['resistance_N']:.2f} ({b['pressure_N']:.2f} / {b['viscous_N']:.2f}) | "
                    f"{100 * (b['resistance_N'] / a['resistance_N'] - 1):+.1f} % | {a['error_pct']:+.1f} % | {b['error_pct']:+.1f} % | "
                    f"{a['iterations']} / {b['iterations']} |\n")
    print(open(os.path.join(HERE, "turbulence-models.md")).read())


if __name__ == "__main__":
    main()

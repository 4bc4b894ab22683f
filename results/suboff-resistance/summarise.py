#!/usr/bin/env python3
"""Summarise the SUBOFF (and cfd-validation) runs: resistance of each run (a converged run's
final value with the min-max over its force window; otherwise the mean of the last 500
SIMPLE iterations with their min-max band, as the iterative uncertainty),
GCI per speed with `freerun cfd gci` (cells, dim 2), a coarse force history every 50
iterations. Standard library only.

Usage: python3 results/suboff-resistance/summarise.py build/freerun
"""
import csv, json, math, os, re, subprocess, sys

FR = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/freerun")
HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = os.path.join(HERE, "runs")
MEASURED = {5.92: 87.40, 10.0: 242.2, 11.84: 332.9, 13.92: 451.5, 16.0: 576.9, 17.78: 697.0}  # reference.md 2.1, as first read
# the corrected table (reference.md 2.1, "Correction"): the sixth bare-hull point is at 17.99 kn
MEASURED_CORRECTED = {5.92: 87.40, 10.0: 242.2, 11.84: 332.9, 13.92: 451.5, 16.0: 576.9, 17.99: 697.0}
WINDOW = 500


def read_run(d, digits=3):
    """digits: decimals of the forces (N); the small validation bodies need more for their GCI."""
    meta = json.load(open(os.path.join(d, "forces.json")))
    log = open(os.path.join(d, "log.txt")).read() if os.path.exists(os.path.join(d, "log.txt")) else ""
    if "Exit status" not in log:  # still running (or not run by run_cases.sh)
        return None
    rows = list(csv.DictReader(open(os.path.join(d, "forces.csv"))))
    if not rows:
        return None
    mem = re.search(r"Maximum resident set size \(kbytes\): (\d+)", log)
    wall = re.search(r"after (\d+) iterations, ([0-9.]+) s, (\d+) cells", log)
    status = "converged" if "below tolerance" in log else "diverged" if "diverged" in log else "iteration limit"
    # a converged run: its final value, and the band over the force window that stopped it
    # (a mean over WINDOW iterations would reach back into the start of a run that converged
    # in fewer than 2 WINDOW iterations); otherwise the mean over the last WINDOW
    converged = status == "converged"
    tail = rows[-int(meta.get("case", {}).get("simple", {}).get("force_window", 100)):] if converged else rows[-WINDOW:]
    tot = [-float(r["hull_total_X_N"]) for r in tail]
    pre = [-float(r["hull_pressure_X_N"]) for r in tail]
    vis = [-float(r["hull_viscous_X_N"]) for r in tail]
    # coarse history
    with open(os.path.join(d, "history-every50.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["iteration", "resistance_N", "pressure_N", "viscous_N"])
        for r in rows:
            if int(r["iteration"]) % 50 == 0 or r is rows[-1]:
                w.writerow([r["iteration"], -float(r["hull_total_X_N"]), -float(r["hull_pressure_X_N"]), -float(r["hull_viscous_X_N"])])
    mean = (lambda v: v[-1]) if converged else (lambda v: sum(v) / len(v))
    # y+ of the wall-adjacent cell centres from the final wall shear (wall.csv of cfd run)
    yplus = None
    if os.path.exists(os.path.join(d, "wall.csv")):
        yp = sorted(float(r["yplus"]) for r in csv.DictReader(open(os.path.join(d, "wall.csv"))))
        if yp:
            yplus = {"median": round(yp[len(yp) // 2], 3), "max": round(yp[-1], 3), "min": round(yp[0], 3)}
    if status == "diverged":  # no resistance from a diverged run
        return {"speed_mps": meta["reference"]["speed_mps"], "cells": meta["mesh"]["cells"], "version": meta["version"],
                "resistance_N": None, "pressure_N": None, "viscous_N": None, "band_N": None,
                "iterations": int(rows[-1]["iteration"]), "status": status,
                "message": next((l for l in log.splitlines() if l.startswith("diverged")), ""),
                "wall_time_s": None, "peak_rss_kB": int(mem.group(1)) if mem else None}
    return {
        "speed_mps": meta["reference"]["speed_mps"],
        "cells": meta["mesh"]["cells"],
        "version": meta["version"],
        "resistance_N": round(mean(tot), digits),
        "pressure_N": round(mean(pre), digits),
        "viscous_N": round(mean(vis), digits),
        "band_N": [round(min(tot), digits), round(max(tot), digits)],
        "iterations": int(rows[-1]["iteration"]),
        "status": status,
        "wall_yplus": yplus,
        "wall_time_s": float(wall.group(2)) if wall else None,
        "peak_rss_kB": int(mem.group(1)) if mem else None,
    }


def gci(cells, f, dim=2):
    """`freerun cfd gci` on cell counts: dim 2 for the wedge meshes here (refined in x and r), 3 for
    a full revolution refined in every direction."""
    out = subprocess.run([FR, "cfd", "gci", "--cells", "--dim", str(dim), "--h", *map(str, cells), "--f", *map(str, f)],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": (out.stdout + out.stderr).strip()}
    g = {}
    for line in out.stdout.splitlines():
        if "=" not in line:
            continue
        k, _, v = line.partition("=")
        x = float(v.replace("%", "").strip())
        g[k.strip().replace(" ", "_")] = None if math.isnan(x) else x  # no order: null, not NaN
    return g


def main():
    levels, wallres = {}, []
    # the full histories (forces.csv) are not committed: a run without one keeps its row
    # of the committed summary.json
    old_path = os.path.join(HERE, "summary.json")
    old = json.load(open(old_path)) if os.path.exists(old_path) else {}
    old_rows = {}
    for lev, rows in old.get("levels", {}).items():
        for r in rows:
            old_rows[(None, lev, r["speed_kn"])] = r
    for r in old.get("wall_resolved_at_top_speed", {}).get("rows", []):
        old_rows[("wallres-", r["level"], r["speed_kn"])] = {k: v for k, v in r.items() if k != "level"}
    current = current_series(old.get("current", {}).get("rows", []))
    wall_standard = current_series(old.get("wall_standard", {}).get("rows", []), "wallstd")
    for name in sorted(os.listdir(RUNS)):
        m = re.fullmatch(r"(wallres-)?(coarse|medium|fine)-([0-9.]+)kn", name)
        d = os.path.join(RUNS, name)
        if not m:
            continue
        if not os.path.exists(os.path.join(d, "forces.csv")):
            kept = old_rows.get((m.group(1), m.group(2), float(m.group(3))))
            if kept is None:
                continue
            if m.group(1):
                wallres.append({"level": m.group(2), **kept})
            else:
                levels.setdefault(m.group(2), []).append(kept)
            continue
        r = read_run(d)
        if r is None:
            continue
        kn = float(m.group(3))
        r = {"speed_kn": kn, **r, "measured_N": MEASURED.get(kn)}
        if r["measured_N"] and r["resistance_N"] is not None:
            r["error_pct"] = round(100 * (r["resistance_N"] / r["measured_N"] - 1), 2)
        if r["viscous_N"] is not None:
            # ITTC-57 friction line on the wetted surface (reference.md 2.1: rho 998, nu 1.004e-6, S 5.9883 m^2)
            U = r["speed_mps"]
            cf57 = 0.075 / (math.log10(U * 4.356 / 1.004e-6) - 2) ** 2
            r["ittc57_friction_N"] = round(0.5 * 998.0 * U * U * 5.9883 * cf57, 3)
            r["viscous_vs_ittc57_pct"] = round(100 * (r["viscous_N"] / r["ittc57_friction_N"] - 1), 2)
        if m.group(1):
            wallres.append({"level": m.group(2), **r})
        else:
            levels.setdefault(m.group(2), []).append(r)
    wallres.sort(key=lambda r: r["speed_kn"])
    for rows in levels.values():
        rows.sort(key=lambda r: r["speed_kn"])
    def gci_series(rows_of, key="resistance_N"):
        """GCI per tank speed where all three levels have the value; rows_of(level) -> rows."""
        out = []
        for kn in sorted(MEASURED):
            by = {lev: next((r for r in rows_of(lev) if r["speed_kn"] == kn), None) for lev in ("fine", "medium", "coarse")}
            if all(by.values()) and all(by[l][key] is not None for l in by):
                f = [by[l][key] for l in ("fine", "medium", "coarse")]
                g = gci([by[l]["cells"] for l in ("fine", "medium", "coarse")], f)
                row = {"speed_kn": kn, key: f, **g}
                if key == "resistance_N":  # the tank measures the total only
                    row = {"speed_kn": kn, key: f, "measured_N": MEASURED[kn], **g}
                out.append(row)
        return out

    def by_components(rows_of):
        """The pressure and viscous parts converge at their own rates (and with opposite signs
        here), so their sum can show no order where each part has one: GCI per part, and the
        sum of the parts' extrapolated values where both have one."""
        parts = {k: {g["speed_kn"]: g for g in gci_series(rows_of, k)} for k in ("pressure_N", "viscous_N")}
        out = []
        for kn in sorted(parts["pressure_N"]):
            p, v = parts["pressure_N"][kn], parts.get("viscous_N", {}).get(kn)
            row = {"speed_kn": kn, "pressure": p, "viscous": v}
            if v and p.get("extrapolated_f") is not None and v.get("extrapolated_f") is not None:
                row["extrapolated_total_N"] = round(p["extrapolated_f"] + v["extrapolated_f"], 3)
                row["extrapolated_total_error_pct"] = round(100 * (row["extrapolated_total_N"] / MEASURED[kn] - 1), 2)
            out.append(row)
        return out

    gcis = gci_series(lambda lev: levels.get(lev, []))
    wallres_of = lambda lev: [r for r in wallres if r["level"] == lev]
    wallres_gcis = gci_series(wallres_of)
    wallres_parts = by_components(wallres_of)
    versions = sorted({r["version"] for rows in list(levels.values()) + [wallres] for r in rows})
    summary = {
        "freerun": "suboff_resistance_summary",
        "produced_by": "results/suboff-resistance/summarise.py; runs by results/run_cases.sh",
        "versions": versions,
        "reference": "Liu & Huang 1998 Table 14 (Crook 1990), ../shared/data/reference.md section 2.1, bare hull AFF-1",
        "resistance_definition": "-X (body axes) on patch hull: a run that met its force tolerance, the final value, band_N the min and max over its force window; "
                                 "any other run, the mean of the last %d SIMPLE iterations, band_N the min and max over them" % WINDOW,
        "mesh_spec": json.load(open(os.path.join(HERE, "..", "..", "cases", "suboff", "cfd-mesh.json"))),
        "levels": {lev: levels[lev] for lev in ("coarse", "medium", "fine") if lev in levels},
        "gci": gcis,
    }
    if wallres:
        summary["wall_resolved_at_top_speed"] = {
            "mesh_spec": json.load(open(os.path.join(HERE, "..", "..", "cases", "suboff", "cfd-mesh-wall-top-speed.json"))),
            "note": "the first cell for y+ 0.25 at 17.78 kn (cases/suboff/cfd-mesh-wall-top-speed.json), every tank speed on the same mesh of each level; freestream far field",
            "rows": wallres,
            "gci": wallres_gcis,
            "gci_by_component": wallres_parts,
        }
    for key, series in (("current", current), ("wall_standard", wall_standard)):
        if series:
            summary[key] = series
            summary["versions"] = sorted(set(summary["versions"]) | {r["version"] for r in series["rows"]})
    json.dump(summary, open(os.path.join(HERE, "summary.json"), "w"), indent=1)
    print(json.dumps({lev: [(r["speed_kn"], r["resistance_N"], r.get("error_pct"), r["status"]) for r in rows] for lev, rows in summary["levels"].items()}, indent=0))
    print(json.dumps(gcis, indent=0))
    print(json.dumps(wallres_gcis, indent=0))
    for r in wallres_parts:
        print(r["speed_kn"], "pressure p", r["pressure"].get("apparent_order_p"), "viscous p",
              (r["viscous"] or {}).get("apparent_order_p"), "extrapolated total", r.get("extrapolated_total_N"),
              r.get("extrapolated_total_error_pct"))


def current_series(old_rows, prefix="current"):
    """A series of make_current_cases.py: runs `<prefix>-<T>C-<level>-<speed>kn` (`current`: the
    `automatic` wall treatment, the series the project stands behind; `wallstd`: `standard`),
    the corrected table's speeds, water at 15 and 20 deg C.
    Rows keep the keys of the other series, with `water_temperature_C`; the ITTC-57 line uses each run's
    own water. GCI per temperature and speed, of the total and of each part."""
    kept = {(r["water_temperature_C"], r["level"], r["speed_kn"]): r for r in old_rows}
    rows = []
    for name in sorted(os.listdir(RUNS)):
        m = re.fullmatch(prefix + r"-([0-9]+)C-(coarse|medium|fine)-([0-9.]+)kn", name)
        if not m:
            continue
        temp, level, kn = int(m.group(1)), m.group(2), float(m.group(3))
        d = os.path.join(RUNS, name)
        r = read_run(d) if os.path.exists(os.path.join(d, "forces.csv")) else None
        if r is None:
            if (temp, level, kn) in kept:
                rows.append(kept[(temp, level, kn)])
            continue
        meta = json.load(open(os.path.join(d, "forces.json")))
        fluid = meta["case"]["fluid"]
        rho, nu = fluid["density_kgpm3"], fluid["kinematic_viscosity_m2ps"]
        r = {"level": level, "water_temperature_C": temp, "density_kgpm3": rho, "kinematic_viscosity_m2ps": nu,
             "wall_treatment": meta["case"]["turbulence"].get("wall_treatment", "cell_blended"),
             "speed_kn": kn, **r, "measured_N": MEASURED_CORRECTED.get(kn)}
        if r["measured_N"] and r["resistance_N"] is not None:
            r["error_pct"] = round(100 * (r["resistance_N"] / r["measured_N"] - 1), 2)
        if r["viscous_N"] is not None:
            U = r["speed_mps"]
            cf57 = 0.075 / (math.log10(U * 4.356 / nu) - 2) ** 2
            r["ittc57_friction_N"] = round(0.5 * rho * U * U * 5.9883 * cf57, 3)
            r["viscous_vs_ittc57_pct"] = round(100 * (r["viscous_N"] / r["ittc57_friction_N"] - 1), 2)
        rows.append(r)
    if not rows:
        return None
    order = {"coarse": 0, "medium": 1, "fine": 2}
    rows.sort(key=lambda r: (r["water_temperature_C"], r["speed_kn"], order[r["level"]]))
    gcis = []
    for temp in sorted({r["water_temperature_C"] for r in rows}):
        for kn in sorted(MEASURED_CORRECTED):
            by = {r["level"]: r for r in rows if r["water_temperature_C"] == temp and r["speed_kn"] == kn
                  and r["resistance_N"] is not None}
            if len(by) < 3:
                continue
            lv = ("fine", "medium", "coarse")
            g = {"water_temperature_C": temp, "speed_kn": kn, "measured_N": MEASURED_CORRECTED[kn]}
            for part in ("resistance_N", "pressure_N", "viscous_N"):
                g[part] = {"f": [by[l][part] for l in lv], **gci([by[l]["cells"] for l in lv], [by[l][part] for l in lv])}
            ext = [g[p].get("extrapolated_f") for p in ("pressure_N", "viscous_N")]
            if None not in ext:
                g["extrapolated_parts_N"] = round(sum(ext), 3)
                g["extrapolated_parts_error_pct"] = round(100 * (g["extrapolated_parts_N"] / MEASURED_CORRECTED[kn] - 1), 2)
            gcis.append(g)
    return {
        "produced_by": "results/suboff-resistance/make_current_cases.py (cases), results/run_cases.sh (runs), summarise.py",
        "mesh_spec": json.load(open(os.path.join(HERE, "..", "..", "cases", "suboff", "cfd-mesh-wall-top-speed.json"))),
        "note": "the corrected table's speeds (17.99 kn for the sixth point), k-omega SST with the `%s` wall treatment "
                "(docs/validation/flat-plate.md), fresh water at 15 and 20 deg C "
                "(ITTC 7.5-02-01-03; the tests' water temperature is not known), every speed on the same mesh of each level"
                % ("automatic" if prefix == "current" else "standard"),
        "rows": rows,
        "gci": gcis,
        # the same rows by name (<level>-<T>C-<speed>kn), for pointers that do not move as runs are added
        "by_case": {"%s-%dC-%gkn" % (r["level"], r["water_temperature_C"], r["speed_kn"]): r for r in rows},
        "gci_by_case": {"%dC-%gkn" % (g["water_temperature_C"], g["speed_kn"]): g for g in gcis},
    }


THESIS_SPHEROID = {0.5: 0.646, 1.0: 2.325, 1.2: 3.251, 2.0: 8.455, 2.5: 12.851}  # spec section 8, thesis Table I-1 (CFX)
THESIS_SCALED = {1.5: 3.391}  # spec section 8: AMC towing tank, mean of 4 runs, 4.61 % uncertainty


def validation():
    """results/cfd-validation/summary.json: the first series (y+ 1, `<case>-<level>-<speed>mps`)
    and the wall-resolved one (`<case>-wallres-<level>-<speed>mps`) with its GCI.
    A run without its full history (forces.csv, not committed) keeps its committed row."""
    vdir = os.path.join(HERE, "..", "cfd-validation")
    runs = os.path.join(vdir, "runs")
    if not os.path.isdir(runs):
        return
    old_path = os.path.join(vdir, "summary.json")
    old = json.load(open(old_path)) if os.path.exists(old_path) else {}
    keys = ("scaled_suboff", "spheroid", "scaled_suboff_wallres", "spheroid_wallres", "spheroid_wallres_relaxed")
    old_rows = {(k, r["level"], r["speed_mps"]): r for k in keys for r in old.get(k, [])}
    out = {"freerun": "cfd_validation_summary", "produced_by": "results/suboff-resistance/summarise.py",
           **{k: [] for k in keys}}
    # the wall-resolved series as run with the cell_blended wall treatment, before the automatic default
    out.update({k: v for k, v in old.items() if k.endswith("_cell_blended")})
    fresh = False
    for name in sorted(os.listdir(runs)):
        m = re.fullmatch(r"(suboff-scaled|spheroid)-(wallres-)?(coarse|medium|fine)-([0-9.]+)mps(-relax)?", name)
        if not m:
            continue
        d = os.path.join(runs, name)
        key = ("scaled_suboff" if m.group(1) == "suboff-scaled" else "spheroid") + ("_wallres" if m.group(2) else "") + \
              ("_relaxed" if m.group(5) else "")
        v = float(m.group(4))
        if not os.path.exists(os.path.join(d, "forces.csv")):
            kept = old_rows.get((key, m.group(3), v))
            if kept:
                out[key].append(kept)
            continue
        r = read_run(d, digits=5)
        if r is None:  # still running: keep its committed row
            kept = old_rows.get((key, m.group(3), v))
            if kept:
                out[key].append(kept)
            continue
        fresh = True
        ref = (THESIS_SCALED if m.group(1) == "suboff-scaled" else THESIS_SPHEROID).get(v)
        row = {"level": m.group(3), "speed_mps": v, **r, "reference_N": ref}
        if ref and r["resistance_N"] is not None:
            row["difference_pct"] = round(100 * (r["resistance_N"] / ref - 1), 2)
        out[key].append(row)
    if not fresh:
        return  # no full histories in this checkout: keep the committed summary
    order = {"coarse": 0, "medium": 1, "fine": 2}
    for k in keys:
        out[k].sort(key=lambda r: (r["speed_mps"], order[r["level"]]))
    # GCI of the wall-resolved series per speed, the total and each part
    for k in ("scaled_suboff_wallres", "spheroid_wallres"):
        g = []
        for v in sorted({r["speed_mps"] for r in out[k]}):
            by = {r["level"]: r for r in out[k] if r["speed_mps"] == v and r["resistance_N"] is not None}
            if len(by) < 3:
                continue
            lv = ("fine", "medium", "coarse")
            row = {"speed_mps": v}
            for part in ("resistance_N", "pressure_N", "viscous_N"):
                row[part] = {"f": [by[l][part] for l in lv], **gci([by[l]["cells"] for l in lv], [by[l][part] for l in lv])}
            if row["pressure_N"].get("extrapolated_f") is not None and row["viscous_N"].get("extrapolated_f") is not None:
                row["extrapolated_parts_N"] = round(row["pressure_N"]["extrapolated_f"] + row["viscous_N"]["extrapolated_f"], 4)
                ref = by["fine"]["reference_N"]
                if ref:
                    row["extrapolated_parts_difference_pct"] = round(100 * (row["extrapolated_parts_N"] / ref - 1), 2)
            g.append(row)
        out[k + "_gci"] = g
    out["versions"] = sorted({r["version"] for k in keys for r in out[k]})
    json.dump(out, open(os.path.join(vdir, "summary.json"), "w"), indent=1)
    for k in keys:
        for r in out[k]:
            print(k, r["level"], r["speed_mps"], r["resistance_N"], r["pressure_N"], r["viscous_N"], r.get("difference_pct"), r["status"])
    for k in ("scaled_suboff_wallres_gci", "spheroid_wallres_gci"):
        for r in out[k]:
            print(k, r["speed_mps"], {p: (r[p].get("apparent_order_p"), r[p].get("GCI_fine"), r[p].get("extrapolated_f")) for p in ("resistance_N", "pressure_N", "viscous_N")},
                  r.get("extrapolated_parts_N"), r.get("extrapolated_parts_difference_pct"))


if __name__ == "__main__":
    main()
    validation()

#!/usr/bin/env python3
"""Build results/suboff-captive/summary.json from the captive records (python3, stdlib only).

    python3 make_summary.py [--histories LABEL=DIR ...]

Reads records/medium/*.json (+ .csv) beside this script: the static drift sweep of the bare
hull at the medium level, written by `freerun cfd captive` (README.md). With --histories
(LABEL=DIR, DIR the campaign's runs/ directory with runs/<run>/history.csv; labels medium
(the sweep), arm, fine, tight) it recomputes the iterative
convergence band of each run and writes convergence.json; without, it reads convergence.json.
Also reads, when present, records/fine/*.json (the fine level at a few angles, for the
two-level grid difference) and fit/identify-medium.json (the `freerun identify` fit, in
prime form on the vehicle's L = L_OA = 4.356 m), which it converts to L_BP.

Prime form on L_BP = 4.261 m (reference.md 1.5): forces / (0.5 rho U^2 L^2), moments
/ (0.5 rho U^2 L^3), U the run's speed; body axes about the point 2.013 m aft of the nose.
"""
import csv
import glob
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
L_BP = 4.261
L_OA = 4.356
CH = ["X", "Y", "Z", "K", "M", "N"]
COL = {"X": "X_N", "Y": "Y_N", "Z": "Z_N", "K": "K_Nm", "M": "M_Nm", "N": "N_Nm"}


def load_records(folder):
    rows = []
    for side in sorted(glob.glob(os.path.join(folder, "*.json"))):
        meta = json.load(open(side))
        if meta.get("freerun") != "captive_record":
            continue
        with open(os.path.join(folder, meta["csv"])) as f:
            last = list(csv.DictReader(f))[-1]
        test = meta["test"]
        U = float(meta.get("speed_mps", test.get("speed_mps")))
        rho = float(meta.get("water_density_kgpm3", 998.0))
        beta = float(test.get("drift_deg", 0.0))
        q = 0.5 * rho * U * U
        r = {"beta_deg": beta, "name": meta["name"], "U": U, "rho": rho, "r_prime": test.get("r_prime"),
             "u": float(last["u_mps"]), "v": float(last["v_mps"]),
             "dim": {c: float(last[COL[c]]) for c in CH},
             "iterations": meta["producer"].get("solution", ""),
             "cells": meta["producer"]["mesh"]["cells"],
             "version": meta["producer"].get("version", meta.get("freerun_version")),
             "settings": meta["producer"].get("settings")}
        r["prime"] = {c: r["dim"][c] / (q * L_BP ** (2 if c in "XYZ" else 3)) for c in CH}
        rows.append(r)
    rows.sort(key=lambda r: r["beta_deg"])
    return rows


def band_from_history(path, window=100):
    """Range (max - min) of each channel over the last `window` iterations, and the final value."""
    with open(path) as f:
        h = list(csv.DictReader(f))
    tail = h[-window:]
    out = {"iterations": len(h), "window": len(tail), "final_max_residual": float(h[-1]["max_residual"])}
    for c in CH:
        vals = [float(t[COL[c]]) for t in tail]
        out[c] = {"final": vals[-1], "range": max(vals) - min(vals)}
    return out


POWER = {"Xuabsu": 2, "Xvv": 2, "Xrr": 4, "Xudot": 3, "Yv": 2, "Yvabsv": 2, "Nv": 3, "Nvabsv": 3,
         "Yr": 3, "Yrabsr": 4, "Nr": 4, "Nrabsr": 5, "Yvdot": 3, "Nvdot": 4, "Yrdot": 4, "Nrdot": 5}

DERIV_NOTE = ("Linear derivatives in prime form on L_BP: Yv, Nv from `freerun identify` on the static-drift records "
              "with beta <= 4 deg and no v|v| term (fit/identify-drift-linear.json), Yr, Nr likewise from the "
              "rotating-arm records at r' = 0.1, 0.2 (fit/identify-arm-linear.json), acceleration derivatives from "
              "the fit of every record including the PMM sway and yaw runs (fit/identify-pmm.json), each converted from the vehicle's L_OA = 4.356 m prime system by "
              "(L_OA/L_BP)^k, k the term's power of L. `fits` holds the full sets, including the nonlinear fits over the "
              "whole sweep (drift-full: Yv with Yvabsv, Nv with Nvabsv), whose Yv differs strongly from the small-angle "
              "value: see fit_range_spread and README.md. Standard errors from identify reflect the lack of fit only "
              "(steady records repeat one value per run).")


UNCERTAINTY = {
    "iterative": "per run: iterative_band = range of each channel over the last 100 iterations (the stopping window); "
                 "X' 0.04-0.35 %, N' 0.14-0.34 %, Y' 0.3-1.6 % in the sweep, arm Y' 1.9-2.9 %; PMM last two cycles repeat to "
                 "0.04 %; a ten times tighter stopping criterion at 6 deg (iterative_check) moves X', Y', N' by 0.02 % at most",
    "grid": "grid_three_level (22,344 / 64,000 / 180,348 cells, ratio sqrt 2) at beta = 6 and 12 deg: at 12 deg monotone, "
            "GCI_medium X' 1.8 %, Y' 26 %, N' 9.9 %; at 6 deg X' and Y' oscillatory and N' divergent (no GCI claimed; "
            "fine - medium X' -1.2 %, Y' +0.2 %, N' -3.7 %). Arm: fine - medium at r' = 0.2 Y' +12 %, N' +11 % "
            "(grid_two_level_arm). PMM: medium only",
    "scheme": "gradient limiter on/off changes Y by 14-22 %, N by 1-3 %, X by 0-3 % (beta 2 deg at 6.5 kn, 6 deg at 3.046 m/s)",
    "fit": "Yv: -11 % / +19 % for fit ranges beta <= 2 / <= 6 deg, and -0.0011 with Yvabsv over the whole sweep; "
           "Nv 3-5 %; Yr, Nr: +49 % / -9 % with the |r| terms; Yr from the PMM yaw harmonic route about 0",
    "overall_medium_level": "not a formal interval: X' a few %, N' and Nv 5-10 %, Y' 20-30 %, Yv about +-30 %, Yr poorly "
                            "determined (about 0 to +0.0007), Nr about 10-20 %, acceleration derivatives: one run each, "
                            "no grid study, time-step difference T/48 to T/96 1-6 %",
}


def identify_in_lbp(path):
    cj = json.load(open(path))
    out = {}
    for n_, e in cj["terms"].items():
        if n_ in POWER and e.get("value") is not None:
            f = (L_OA / L_BP) ** POWER[n_]
            out[n_] = {"value": float("%.6g" % (e["value"] * f)),
                       "std_error": None if e.get("std_error") is None else float("%.3g" % (e["std_error"] * f))}
    return out


def gci3(cells, f):
    """GCI of fine, medium, coarse (cell counts, 3-D): convergence type, apparent order, GCI fine and medium."""
    h = [n ** (-1.0 / 3.0) for n in cells]
    r21, r32 = h[1] / h[0], h[2] / h[1]
    e21, e32 = f[1] - f[0], f[2] - f[1]
    R = e21 / e32
    kind = ("monotone convergence" if 0 < R < 1 else "oscillatory" if R < 0 else "monotone divergence")
    out = {"fine_medium_coarse": [float("%.6g" % x) for x in f], "R": float("%.4g" % R), "type": kind}
    if kind != "monotone convergence":
        out["note"] = "no order or GCI claimed"
        return out
    s = 1.0
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(200):
        q = math.log((r21 ** p - s) / (r32 ** p - s))
        pn = abs(math.log(abs(e32 / e21)) + q) / math.log(r21)
        if abs(pn - p) < 1e-12:
            break
        p = pn
    r21p = r21 ** p
    out["p"] = float("%.4g" % p)
    out["f_extrapolated"] = float("%.6g" % ((r21p * f[0] - f[1]) / (r21p - 1)))
    out["GCI_fine_pct"] = float("%.3g" % (100 * 1.25 * abs((f[0] - f[1]) / f[0]) / (r21p - 1)))
    out["GCI_medium_pct"] = float("%.3g" % (100 * 1.25 * abs((f[1] - f[2]) / f[1]) / (r32 ** p - 1)))
    return out


def lstsq(cols, y):
    """Least squares y ~ sum_j a_j cols[j]; returns (a, standard errors, rms residual)."""
    n, p = len(y), len(cols)
    A = [[sum(cols[i][k] * cols[j][k] for k in range(n)) for j in range(p)] for i in range(p)]
    b = [sum(cols[i][k] * y[k] for k in range(n)) for i in range(p)]
    # invert A (p <= 3) by Gauss-Jordan
    M = [A[i][:] + [1.0 if i == j else 0.0 for j in range(p)] for i in range(p)]
    for i in range(p):
        piv = max(range(i, p), key=lambda r: abs(M[r][i]))
        M[i], M[piv] = M[piv], M[i]
        d = M[i][i]
        M[i] = [x / d for x in M[i]]
        for r in range(p):
            if r != i:
                f = M[r][i]
                M[r] = [x - f * z for x, z in zip(M[r], M[i])]
    inv = [row[p:] for row in M]
    a = [sum(inv[i][j] * b[j] for j in range(p)) for i in range(p)]
    res = [y[k] - sum(a[j] * cols[j][k] for j in range(p)) for k in range(n)]
    dof = max(1, n - p)
    s2 = sum(e * e for e in res) / dof
    se = [math.sqrt(s2 * inv[i][i]) for i in range(p)]
    return a, se, math.sqrt(sum(e * e for e in res) / n)


def band_prime(r, b):
    """The iterative band of a run (band_from_history) in prime form."""
    q = 0.5 * r["rho"] * r["U"] ** 2
    return {c: float("%.3g" % (b[c]["range"] / (q * L_BP ** (2 if c in "XYZ" else 3)))) for c in CH}


def fit_set(fit_dir, prefix=""):
    """The identify fits of a folder (L_OA prime) in L_BP, and the derivatives taken from them: Yv, Nv from the
    small-angle drift fit, Yr, Nr from the small-r' arm fit, the acceleration derivatives from the fit with the PMM runs."""
    fits = {}
    for tag in ("drift-linear", "drift-full", "arm-linear", "arm-full", "pmm"):
        f = os.path.join(fit_dir, "identify-%s.json" % tag)
        if os.path.exists(f):
            fits[tag] = identify_in_lbp(f)
    derivs = {}
    for tag, keys in (("drift-linear", ("Yv", "Nv")), ("arm-linear", ("Yr", "Nr")),
                      ("pmm", ("Yvdot", "Nvdot", "Yrdot", "Nrdot"))):
        for k in keys:
            if k in fits.get(tag, {}):
                derivs[k] = dict(fits[tag][k], fit=prefix + tag)
    return fits, derivs


def pmm_list(folder, wall_of):
    """The PMM runs of a records folder: the test, the solution, the cycle-to-cycle check."""
    out = []
    for side in sorted(glob.glob(os.path.join(folder, "*.json"))):
        meta = json.load(open(side))
        cyc = meta["producer"].get("cycles", {})
        e = {"name": meta["name"], "test": meta["test"], "solution": meta["producer"].get("solution"),
             "first_harmonic_amplitude_per_cycle": cyc.get("first_harmonic_amplitude_per_cycle"),
             "last_two_cycles_max_relative_change": cyc.get("last_two_cycles_max_relative_change")}
        if wall_of.get(meta["name"]) is not None:
            e["wall_time_s"] = round(wall_of[meta["name"]], 1)
        out.append(e)
    return out


APPENDED = {
    "planes-wf": ("the hull with its four stern appendages as 'planes', the planes sampling their inflow "
                  "'wall_following' (one chord ahead at each strip's own wall distance; with 'ahead', the sampling "
                  "along the body axis, the inner two of each plane's four strips sampled inside the afterbody: cfd/README.md "
                  "'Inflow sampling')", "settings/cfd-captive-planes-wf.json"),
    "sail-wf": ("the hull with its fairwater as 'sail', the sail sampling its inflow 'wall_following' (its "
                "'ahead' point lies on the forebody, farther from the wall than the strips)",
                "settings/cfd-captive-sail-wf.json"),
}
REPRESENTATION = ("The appendages are fixed actuator surfaces (cfd/models/actuator_surface.hpp), not meshed: a lifting line per "
                  "strip with the inflow sampled from the flow one chord ahead, Helmbold lift slope at A_eff = 2 A (hull as "
                  "reflection plane), Oswald 0.9, stall blend at 18 deg, zero-lift drag from Hoerner's section formula; no "
                  "added mass, no junction or tip vortex resolved. The hull, mesh and numerics are those of the bare-hull "
                  "runs, so their grid and scheme uncertainty applies; the representation's own uncertainty is not measured "
                  "(no resolved-appendage run on this machine: results/openfoam-appended).")


def appended_grid(cfg, bare_coarse, bare_medium, bare_fine):
    """Three-level grid study of an appended configuration (records/<cfg>/{coarse,medium,fine},
    beta 6 and 12 deg): the GCI of X', Y', N' and of the appendages' increments over the bare
    hull on the same level (the numerical uncertainty of the actuator-surface model's prediction;
    not its model-form uncertainty)."""
    levels = {lv: load_records(os.path.join(HERE, "records", cfg, lv)) for lv in ("coarse", "medium", "fine")}
    bare = {"coarse": bare_coarse, "medium": bare_medium, "fine": bare_fine}
    out = []
    for f in levels["fine"]:
        b = f["beta_deg"]
        pick = lambda rows: next((r for r in rows if abs(r["beta_deg"] - b) < 1e-9), None)
        rec = {lv: pick(levels[lv]) for lv in levels}
        ref = {lv: pick(bare[lv]) for lv in bare}
        if not (rec["fine"] and rec["medium"]):
            continue
        if not rec["coarse"]:
            # two levels (the coarse mesh cannot carry the plane's strips): fine minus medium
            entry = {"beta_deg": b, "cells_fine_medium": [rec["fine"]["cells"], rec["medium"]["cells"]],
                     "note": "two levels: the coarse mesh leaves a strip of the actuator surface without a cell centre"}
            for ch in ("X", "Y", "N"):
                fm = [rec["fine"]["prime"][ch], rec["medium"]["prime"][ch]]
                entry[ch] = {"fine_medium": [float("%.6g" % x) for x in fm],
                             "fine_minus_medium_pct": round(100 * (fm[0] - fm[1]) / fm[1], 2)}
                if ref["fine"] and ref["medium"]:
                    inc = [fm[0] - ref["fine"]["prime"][ch], fm[1] - ref["medium"]["prime"][ch]]
                    entry[ch + "_increment"] = {"fine_medium": [float("%.6g" % x) for x in inc],
                                                "fine_minus_medium_pct": round(100 * (inc[0] - inc[1]) / inc[1], 2)}
            out.append(entry)
            continue
        cells = [rec[lv]["cells"] for lv in ("fine", "medium", "coarse")]
        entry = {"beta_deg": b, "cells": cells}
        for ch in ("X", "Y", "N"):
            entry[ch] = gci3(cells, [rec[lv]["prime"][ch] for lv in ("fine", "medium", "coarse")])
            if all(ref.values()):
                entry[ch + "_increment"] = gci3(cells, [rec[lv]["prime"][ch] - ref[lv]["prime"][ch]
                                                        for lv in ("fine", "medium", "coarse")])
        out.append(entry)
    return out


def appended_note(cfg, arm, pmm):
    """DERIV_NOTE for an appended configuration: its fit files, and what its arm and PMM
    records allow."""
    have = sorted(r["r_prime_LOA"] for r in arm)
    small = [r for r in have if r <= 0.2 + 1e-9]
    note = ("Linear derivatives in prime form on L_BP: Yv, Nv from `freerun identify` on the static-drift records "
            "with beta <= 4 deg and no v|v| term (fit/%s/identify-drift-linear.json)" % cfg)
    if len(small) >= 2:
        note += ", Yr, Nr likewise from the rotating-arm records at r' = 0.1, 0.2 (fit/%s/identify-arm-linear.json)" % cfg
    elif small:
        note += (", Yr, Nr from the one rotating-arm record at r' = %g (fit/%s/identify-arm-linear.json; the other "
                 "small-r' run did not settle, README.md)" % (small[0], cfg))
    elif have:
        note += ("; no Yr, Nr: no rotating-arm record at r' <= 0.2 settled (README.md), the records at r' = %s "
                 "enter fit/%s/identify-arm-full.json only" % (", ".join("%g" % r for r in have), cfg))
    else:
        note += "; no rotating-arm record"
    if pmm:
        note += ", acceleration derivatives from the fit of every record including the PMM runs (fit/%s/identify-pmm.json)" % cfg
    else:
        note += "; no PMM runs, so no acceleration derivatives"
    return note + (". Each is converted from the vehicle's L_OA = 4.356 m prime system by (L_OA/L_BP)^k, k the term's "
                   "power of L; `fits` holds the full sets, including the nonlinear fits over the whole sweep "
                   "(drift-full). Standard errors from identify reflect the lack of fit only (steady records repeat "
                   "one value per run).")


def appended(cfg, conv, walls, bare_rows, bare_derivs, bare_dt48):
    """The summary entry of an appended configuration from records/<cfg>/{medium,arm,pmm} and fit/<cfg>/."""
    what, settings = APPENDED[cfg]
    med = load_records(os.path.join(HERE, "records", cfg, "medium"))
    if not med:
        return None
    def prime_row(r, label, key):
        row = {key: r[key]} if key else {}
        row.update({c: float("%.6g" % r["prime"][c]) for c in CH})
        b = conv.get(label, {}).get(r["name"])
        if b:
            row["iterative_band"] = band_prime(r, b)
            row["iterations"] = b["iterations"]
        return row
    rows = [prime_row(r, cfg + "-medium", "beta_deg") for r in med]
    for row, r in zip(rows, med):
        row["solution"] = r["iterations"]
        w = walls.get(cfg + "-medium", {}).get(r["name"])
        if w is not None:
            row["wall_time_s"] = round(w, 1)
    arm = []
    for r in load_records(os.path.join(HERE, "records", cfg, "arm")):
        row = prime_row(r, cfg + "-arm", None)
        row["r_prime_LOA"] = r["r_prime"]
        row["r_prime_LBP"] = round(r["r_prime"] * L_BP / L_OA, 6)
        arm.append(row)
    pmm = pmm_list(os.path.join(HERE, "records", cfg, "pmm"), walls.get(cfg + "-pmm", {}))
    fits, derivs = fit_set(os.path.join(HERE, "fit", cfg), cfg + "/")
    inc = {}
    for k, d in derivs.items():
        # acceleration derivatives against the bare hull's at the same 48 steps per period
        b = bare_dt48.get(k) if k.endswith("dot") else (bare_derivs.get(k) or {}).get("value")
        if b:
            inc[k] = {"appended_minus_bare": float("%.4g" % (d["value"] - b)),
                      "pct_of_bare": round(100 * (d["value"] - b) / abs(b), 1),
                      "bare": b}
    b0 = next((r for r in med if abs(r["beta_deg"]) < 1e-9), None)
    bare0 = next((r for r in bare_rows if abs(r["beta_deg"]) < 1e-9), None)
    if b0 and bare0:
        inc["X_at_beta_0"] = {"appended_N": round(b0["dim"]["X"], 2), "bare_N": round(bare0["dim"]["X"], 2),
                              "drag_increment_N": round(bare0["dim"]["X"] - b0["dim"]["X"], 2)}
    return {
        "configuration": what,
        "representation": REPRESENTATION,
        "settings_file": "results/suboff-captive/" + settings,
        "settings": med[0]["settings"],
        "freerun_version": med[0]["version"],
        "cells": med[0]["cells"],
        "derivatives": derivs,
        "derivatives_note": appended_note(cfg, arm, pmm),
        "fits": fits,
        "not_obtained": [k for k in ("Yv", "Nv", "Yr", "Nr", "Yvdot", "Nvdot", "Yrdot", "Nrdot") if k not in derivs],
        "change_from_bare": inc,
        "sweep": [{k: r[k] for k in ("beta_deg",) + tuple(CH)} for r in rows],
        "sweep_runs": [{k: r[k] for k in r if k not in CH} for r in rows],
        "rotating_arm": arm,
        "pmm": pmm,
    }


def main():
    args = sys.argv[1:]
    hist_dirs = []
    if args and args[0] == "--histories":
        hist_dirs = args[1:]
    med = load_records(os.path.join(HERE, "records", "medium"))
    if not med:
        sys.exit("no records in records/medium")
    conv_file = os.path.join(HERE, "convergence.json")
    if hist_dirs:
        conv = {}
        for arg in hist_dirs:  # LABEL=DIR (the campaign's runs/ directory); labels: medium, arm, fine, tight
            label, d = arg.split("=", 1)
            for h in sorted(glob.glob(os.path.join(d, "*", "history.csv"))):
                conv.setdefault(label, {})[os.path.basename(os.path.dirname(h))] = band_from_history(h)
        json.dump(conv, open(conv_file, "w"), indent=1)
        open(conv_file, "a").write("\n")
    conv = json.load(open(conv_file)) if os.path.exists(conv_file) else {}

    walls = {}
    for cf in glob.glob(os.path.join(HERE, "campaign-*.json")):
        tag = os.path.basename(cf)[len("campaign-"):-len(".json")]
        for run in json.load(open(cf)).get("runs", []):
            walls.setdefault(tag, {})[run["name"]] = run.get("wall_time_s")

    # prime rows, iterative band (prime) per channel
    rows = []
    for r in med:
        row = {"beta_deg": r["beta_deg"]}
        row.update({c: float("%.6g" % r["prime"][c]) for c in CH})
        b = conv.get("medium", {}).get(r["name"])
        if b:
            row["iterative_band"] = band_prime(r, b)
            row["iterations"] = b["iterations"]
        if walls.get("medium", {}).get(r["name"]) is not None:
            row["wall_time_s"] = round(walls["medium"][r["name"]], 1)
        rows.append(row)

    # derivatives: Y' = Yv u'v' + Yvabsv v'|v'|, N' likewise (the term table's regressors), all sweep rows
    up = [r["u"] / r["U"] for r in med]
    vp = [r["v"] / r["U"] for r in med]
    uv = [a * b for a, b in zip(up, vp)]
    vav = [b * abs(b) for b in vp]
    own = {}
    for ch, names in (("Y", ("Yv", "Yvabsv")), ("N", ("Nv", "Nvabsv"))):
        a, se, rms = lstsq([uv, vav], [r["prime"][ch] for r in med])
        for n_, v_, s_ in zip(names, a, se):
            own[n_] = {"value": float("%.6g" % v_), "std_error": float("%.3g" % s_)}
        own["rms_residual_" + ch] = float("%.3g" % rms)
    # linear slope from the small angles (beta <= 4 deg), no quadratic term
    small = [i for i, r in enumerate(med) if r["beta_deg"] <= 4.0 + 1e-9]
    spread = {}
    for ch, n_ in (("Y", "Yv"), ("N", "Nv")):
        y = [r["prime"][ch] for r in med]
        for bmax in (2, 4, 6):
            idx = [i for i, r in enumerate(med) if r["beta_deg"] <= bmax + 1e-9]
            if len(idx) >= 2:
                a, _, _ = lstsq([[uv[i] for i in idx]], [y[i] for i in idx])
                spread["%s_linear_beta_le_%d" % (n_, bmax)] = float("%.5g" % a[0])
        for bmax in (6, 10, 18):
            idx = [i for i, r in enumerate(med) if r["beta_deg"] <= bmax + 1e-9]
            if len(idx) >= 3:
                a, _, _ = lstsq([[uv[i] for i in idx], [vav[i] for i in idx]], [y[i] for i in idx])
                spread["%s_with_%sabsv_beta_le_%d" % (n_, n_, bmax)] = float("%.5g" % a[0])
    lin = {}
    if len(small) >= 2:
        for ch, n_ in (("Y", "Yv"), ("N", "Nv")):
            a, se, _ = lstsq([[uv[i] for i in small]], [med[i]["prime"][ch] for i in small])
            lin[n_] = {"value": float("%.6g" % a[0]), "std_error": float("%.3g" % se[0])}

    # freerun identify fits (L_OA prime) converted to L_BP: the term table's power of L of each term
    # (include/freerun/hydrodynamic_terms.hpp) gives the factor (L_OA / L_BP)^k
    fits, derivs = fit_set(os.path.join(HERE, "fit"))
    if "Yv" not in derivs:
        derivs.update({k: dict(lin[k], fit="make_summary.py least squares, beta <= 4 deg") for k in lin})

    arm_rows = []
    for r in load_records(os.path.join(HERE, "records", "arm")):
        row = {"r_prime_LOA": None, "name": r["name"]}
        row.update({c: float("%.6g" % r["prime"][c]) for c in CH})
        b = conv.get("arm", {}).get(r["name"])
        if b:
            row["iterative_band"] = band_prime(r, b)
            row["iterations"] = b["iterations"]
        row["r_prime_LOA"] = r["r_prime"]
        row["r_prime_LBP"] = round(r["r_prime"] * L_BP / L_OA, 6)
        if walls.get("arm", {}).get(r["name"]) is not None:
            row["wall_time_s"] = round(walls["arm"][r["name"]], 1)
        arm_rows.append(row)

    pmm_runs = pmm_list(os.path.join(HERE, "records", "pmm"), walls.get("pmm", {}))

    # two-level grid difference where the fine level exists
    grid = []
    fine = load_records(os.path.join(HERE, "records", "fine"))
    for f in fine:
        m = next((r for r in med if abs(r["beta_deg"] - f["beta_deg"]) < 1e-9), None)
        if m:
            grid.append({"beta_deg": f["beta_deg"], "cells_medium": m["cells"], "cells_fine": f["cells"],
                         "medium": {c: float("%.6g" % m["prime"][c]) for c in CH},
                         "fine": {c: float("%.6g" % f["prime"][c]) for c in CH},
                         "fine_minus_medium_pct": {c: (round(100 * (f["prime"][c] - m["prime"][c]) / m["prime"][c], 2)
                                                       if abs(m["prime"][c]) > 1e-6 else None) for c in CH}})

    # three levels where coarse, medium and fine exist: Celik et al. (2008), the formula of cfd/drivers/gci.cpp
    # (`freerun cfd gci --cells --dim 3`), with the convergence type R = e21/e32 checked first
    gci = []
    coarse = load_records(os.path.join(HERE, "records", "coarse"))
    for f in fine:
        m = next((r for r in med if abs(r["beta_deg"] - f["beta_deg"]) < 1e-9), None)
        c3 = next((r for r in coarse if abs(r["beta_deg"] - f["beta_deg"]) < 1e-9), None)
        if not (m and c3):
            continue
        entry = {"beta_deg": f["beta_deg"], "cells": [f["cells"], m["cells"], c3["cells"]]}
        for ch in ("X", "Y", "N"):
            entry[ch] = gci3([f["cells"], m["cells"], c3["cells"]], [f["prime"][ch], m["prime"][ch], c3["prime"][ch]])
        gci.append(entry)

    # arm at the fine level (two levels)
    arm_grid = []
    arm_med = {r["name"]: r for r in load_records(os.path.join(HERE, "records", "arm"))}
    for f in load_records(os.path.join(HERE, "records", "arm-fine")):
        m = arm_med.get(f["name"])
        if m:
            arm_grid.append({"name": f["name"], "r_prime_LOA": f["r_prime"], "cells_medium": m["cells"],
                             "cells_fine": f["cells"],
                             "medium": {c: float("%.6g" % m["prime"][c]) for c in ("X", "Y", "N")},
                             "fine": {c: float("%.6g" % f["prime"][c]) for c in ("X", "Y", "N")},
                             "fine_minus_medium_pct": {c: round(100 * (f["prime"][c] - m["prime"][c]) / m["prime"][c], 2)
                                                       for c in ("X", "Y", "N")}})

    # PMM time-step check: 48 against 96 steps per period (two levels)
    pmm_dt = {}
    for test, keys in (("sway", ("Yvdot", "Nvdot")), ("yaw", ("Yrdot", "Nrdot"))):
        a = os.path.join(HERE, "fit", "identify-%s-pmm.json" % test)
        b = os.path.join(HERE, "fit", "identify-%s-pmm-dt48.json" % test)
        if os.path.exists(a) and os.path.exists(b):
            fa, fb = identify_in_lbp(a), identify_in_lbp(b)
            for k in keys:
                if k in fa and k in fb:
                    v96, v48 = fa[k]["value"], fb[k]["value"]
                    pmm_dt[k] = {"96_steps_per_period": v96, "48_steps_per_period": v48,
                                 "difference_pct": round(100 * (v48 - v96) / v96, 2),
                                 "richardson_error_96_if_order_2_pct": round(100 * (v96 - v48) / 3 / v96, 2)}
    if pmm_dt:
        pmm_dt["note"] = ("two time steps only (dt = T/48 and T/96, BDF2); sway fitted with the drift records, yaw with "
                          "the arm records; the Richardson figure assumes the formal order 2 and is not a GCI")

    # iterative check: the same run with a ten times tighter stopping criterion (0.02 % over 200 iterations)
    tight = []
    for t in load_records(os.path.join(HERE, "records", "tight")):
        m = next((r for r in med if abs(r["beta_deg"] - t["beta_deg"]) < 1e-9), None)
        if m:
            tight.append({"beta_deg": t["beta_deg"], "solution": t["iterations"],
                          "tight": {c: float("%.6g" % t["prime"][c]) for c in ("X", "Y", "N")},
                          "standard": {c: float("%.6g" % m["prime"][c]) for c in ("X", "Y", "N")},
                          "tight_minus_standard_pct": {c: round(100 * (t["prime"][c] - m["prime"][c]) / m["prime"][c], 3)
                                                       for c in ("X", "Y", "N")}})

    missing = "not obtained: no CFD run of this configuration"
    s = {
        "freerun": "suboff_captive_summary",
        "note": ("Blind CFD captive predictions for DARPA SUBOFF at 6.5 kn (3.344 m/s), freerun's native URANS engine "
                 "(k-omega SST with the automatic wall treatment, steady SIMPLE in the moving frame), no propeller. Prime form on L_BP = 4.261 m "
                 "(forces / (0.5 rho U^2 L^2), moments / (0.5 rho U^2 L^3)), body axes about 2.013 m aft of the nose. "
                 "Not tuned to any published coefficient. Built by make_summary.py from records/."),
        "reference": {"L_BP_m": L_BP, "speed_mps": med[0]["U"], "density_kgpm3": med[0]["rho"],
                      "reference_point_aft_of_nose_m": 2.013},
        "freerun_version": med[0]["version"],
        "mesh": {"spec": "cases/suboff/cfd-captive-mesh.json", "level": "medium", "cells": med[0]["cells"],
                 "note": ("O-grid meridian 80 x 40, 20 sectors; the runner takes the level from --level medium, "
                          "the case file's mesh.level (coarse) is not used for captive runs")},
        "settings_file": "results/suboff-captive/settings/cfd-captive.json",
        "settings_pmm_file": ("results/suboff-captive/settings/cfd-captive-pmm.json (the same case; PMM: BDF2, 96 steps "
                              "per period, 5 outer and 2 pressure correctors, relaxation 0.7 / 0.3 / 0.5)"),
        "settings": med[0]["settings"],
        "bare": {
            "derivatives": derivs,
            "derivatives_note": DERIV_NOTE,
            "fits": fits,
            "derivatives_check": {"least_squares_full_range_Yv_Yvabsv_Nv_Nvabsv": own,
                                  "least_squares_linear_beta_le_4deg": lin, "fit_range_spread": spread},
            "not_obtained": [k for k in ("Yv", "Nv", "Yr", "Nr", "Yvdot", "Nvdot", "Yrdot", "Nrdot") if k not in derivs],
            "numerical_uncertainty": UNCERTAINTY,
            "sweep": [{k: r[k] for k in ("beta_deg",) + tuple(CH)} for r in rows],
            "sweep_runs": [{k: r[k] for k in r if k not in CH} for r in rows],
            "rotating_arm": arm_rows,
            "pmm": pmm_runs,
            "pmm_time_step_check": pmm_dt,
            "iterative_check": tight,
            "grid_two_level_arm": arm_grid,
            "grid_two_level": grid,
            "grid_three_level": gci,
        },
    }
    for cfg in ("planes-wf", "sail-wf"):
        e = appended(cfg, conv, walls, med, derivs,
                     {k: v["48_steps_per_period"] for k, v in pmm_dt.items() if isinstance(v, dict)})
        if e is not None and os.path.isdir(os.path.join(HERE, "records", cfg, "fine")):
            e["grid_three_level"] = appended_grid(cfg, coarse, med, fine)
        s[cfg] = e
        if e is None:
            s[cfg + "_reason"] = missing
    out = os.path.join(HERE, "summary.json")
    with open(out, "w") as f:
        json.dump(s, f, indent=1)
        f.write("\n")
    print("wrote", out, "with", len(rows), "sweep rows")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""results/bb2-captive-standard: summary of the pipeline's standard level (issue 5).

Usage (from the repository root, after
    freerun pipeline cases/bb2/pipeline.json --level standard -o WORK):
    python3 results/bb2-captive-standard/summarise.py WORK [WORK_STANDARD_ONLY]
WORK_STANDARD_ONLY, optional: a work directory of the same level run with programme-standard.json
alone (110 runs, without the turn arms), whose fit goes beside as "standard_cfd_without_turn_arms".

Writes, beside this script:
  summary.json            the fitted derivatives beside the provisional set, the quick
                          level's fit and the previous standard fits (summary-bare-hull.json:
                          the bare hull, far_field, the limiter everywhere;
                          summary-ahead-sampling.json: the casing mesh, the planes sampling
                          "ahead", 110 runs), the fast model's
                          metrics with the fitted set beside MARIN and the CFD free run, and
                          the campaign's size
  identification-report.md, report-<manoeuvre>.md   copies of the pipeline's reports
  pipeline-output.txt     the pipeline's stage list and closing table (no progress lines)
and copies the fitted coefficient file to cases/bb2/coefficients-cfd-coarse.json.
"""
import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TERMS = ["Yv", "Nv", "Yr", "Nr", "Zw", "Mw", "Zq", "Mq", "Yvdot", "Nvdot", "Yrdot", "Nrdot", "Zwdot", "Mwdot",
         "Zqdot", "Mqdot", "Ydr", "Ndr", "Zds", "Mds", "Zdb", "Mdb", "Kp", "Kpdot", "Xuabsu", "Xudot", "Xvv", "Xrr"]
METRICS = ["advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L", "overshoot1_deg", "overshoot2_deg",
           "steady_speed_ratio"]


def terms(path):
    d = json.load(open(path))
    return d["terms"], d


def value(t, k):
    return t[k]["value"] if k in t and t[k].get("value") is not None else None


def metrics(path):
    if not os.path.exists(path):
        return None
    d = json.load(open(path))
    m = d.get("metrics", d)
    return {k: m[k] for k in METRICS if m.get(k) is not None}


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    work = sys.argv[1]
    without_arms = terms(os.path.join(sys.argv[2], "coefficients.json"))[0] if len(sys.argv) == 3 else None
    ahead = json.load(open(os.path.join(HERE, "summary-ahead-sampling.json")))
    level = json.load(open(os.path.join(ROOT, "cases", "bb2", "pipeline.json")))["levels"]["standard"]["captive"]
    fit, fit_doc = terms(os.path.join(work, "coefficients.json"))
    prov, _ = terms(os.path.join(ROOT, "cases", "bb2", "coefficients-provisional.json"))
    quick, _ = terms(os.path.join(ROOT, "results", "bb2-pipeline-quick", "coefficients.json"))
    previous = json.load(open(os.path.join(HERE, "summary-bare-hull.json")))
    marin = json.load(open(os.path.join(ROOT, "cases", "bb2", "marin-turning.json")))
    ref = marin["manoeuvres"]
    camp = json.load(open(os.path.join(work, "captive", "campaign.json")))

    rows = {}
    for k in TERMS:
        f = value(fit, k)
        if f is None:
            continue
        rows[k] = {"standard_cfd": f, "std_error": fit[k].get("std_error"), "records": len(fit[k].get("records", [])),
                   "quick_cfd": value(quick, k), "provisional": value(prov, k),
                   "standard_cfd_bare_hull": previous["derivatives_prime"].get(k, {}).get("standard_cfd"),
                   "standard_cfd_ahead_sampling": ahead["derivatives_prime"].get(k, {}).get("standard_cfd")}
        if without_arms is not None:
            rows[k]["standard_cfd_without_turn_arms"] = value(without_arms, k)
    manoeuvres = {}
    for name in sorted(os.listdir(os.path.join(work, "fast"))):
        mm = {"fast_model_standard_fit": metrics(os.path.join(work, "fast", name, "metrics.json")),
              "cfd_free_run": metrics(os.path.join(work, "cfd", name, "metrics.json"))}
        for label, doc in (("bare_hull", previous), ("ahead_sampling", ahead)):
            prev = doc["manoeuvres"].get(name, {})
            if prev:
                mm[label] = {k: prev[k] for k in ("fast_model_standard_fit", "cfd_free_run") if k in prev}
        base = marin.get("aliases", {}).get(name, name)
        if base in ref:
            mm["marin"] = ref[base]
            fm = mm["fast_model_standard_fit"]
            mm["fast_model_vs_marin_pct"] = {k: round(100 * (fm[k] / v - 1), 1) for k, v in ref[base].items() if k in fm}
        if mm["cfd_free_run"]:
            fm, cf = mm["fast_model_standard_fit"], mm["cfd_free_run"]
            mm["fast_model_vs_cfd_free_run_pct"] = {k: round(100 * (fm[k] / cf[k] - 1), 1) for k in cf if k in fm and cf[k]}
        manoeuvres[name] = {k: v for k, v in mm.items() if v is not None}
    out = {
        "freerun": "bb2_captive_standard_summary",
        "produced_by": "results/bb2-captive-standard/summarise.py from `freerun pipeline cases/bb2/pipeline.json --level standard`",
        "freerun_version": camp["version"],
        "programme": camp["programme_file"],  # as the campaign in WORK recorded it
        "settings": "cases/bb2/" + level["settings"],  # the level's (the campaign keeps their content, not the path)
        "mesh": camp["mesh"],
        "runs": len(camp["runs"]),
        "runs_done": sum(r["status"] == "done" for r in camp["runs"]),
        "campaign_wall_s": camp["wall_time_s"],
        "parallel_runs": camp["parallel_runs"],
        "coefficients": "cases/bb2/coefficients-cfd-coarse.json",
        "derivatives_prime": rows,
        "manoeuvres": manoeuvres,
    }
    with open(os.path.join(HERE, "summary.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    shutil.copy(os.path.join(work, "identification", "report.md"), os.path.join(HERE, "identification-report.md"))
    for name in os.listdir(os.path.join(work, "report")):
        shutil.copy(os.path.join(work, "report", name, "report.md"), os.path.join(HERE, f"report-{name}.md"))
    shutil.copy(os.path.join(work, "coefficients.json"), os.path.join(ROOT, "cases", "bb2", "coefficients-cfd-coarse.json"))
    for k, r in rows.items():
        print(f"{k:7s} std {r['standard_cfd']:+.5f}  quick {r['quick_cfd'] if r['quick_cfd'] is None else round(r['quick_cfd'], 5)}"
              f"  provisional {r['provisional'] if r['provisional'] is None else round(r['provisional'], 5)}")
    for n, m in manoeuvres.items():
        print(n, json.dumps(m.get("fast_model_vs_marin_pct")), json.dumps(m.get("fast_model_vs_cfd_free_run_pct")))


if __name__ == "__main__":
    main()

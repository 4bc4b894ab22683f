#!/usr/bin/env python3
"""Summarise the wall time of a native captive CFD campaign from its campaign.json or log.

campaign.json (written by the runner at the end of a campaign: wall_time_s, and per run
name, status, wall_time_s) is read when LOG ends in .json; otherwise the campaign log (the output of `freerun cfd captive --engine native`, or of the captive
stage of `freerun pipeline`) has one line per finished run:
    [k/N] NAME: done (...) in T s; ...
    [k/N] NAME: failed (...) in T s; ...
NAME is <test>_<point>; the test's type (steady or PMM) comes from the programme.

Usage: captive_campaign_timing.py LOG --programme P [--wall-s W] [--level L]
                                  [--parallel-runs K] [--version V] -o timing.json
"""
import argparse
import json
import re
import statistics
import sys

RUN = re.compile(r"^\[(\d+)/(\d+)\] (\S+): (done|failed|skipped)\b.* in ([0-9.]+) s;")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--programme", required=True)
    ap.add_argument("--wall-s", type=float, help="wall time of the whole campaign, s")
    ap.add_argument("--level", default="")
    ap.add_argument("--parallel-runs", type=int, default=1)
    ap.add_argument("--version", default="")
    ap.add_argument("--machine", default="", help="what else ran on the machine meanwhile")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()

    prog = json.load(open(a.programme))
    kind = {t["name"]: t["type"] for t in prog["tests"]}
    runs, planned = [], None

    def test_of(name):
        test = name
        while test not in kind and "_" in test:
            test = test.rsplit("_", 1)[0]
        if test not in kind:
            sys.exit(f"{a.log}: run '{name}' belongs to no test of {a.programme}")
        return test

    if a.log.endswith(".json"):
        camp = json.load(open(a.log))
        if camp.get("freerun") != "cfd_captive_campaign":
            sys.exit(f"{a.log}: 'freerun' is {camp.get('freerun')!r}, expected 'cfd_captive_campaign'")
        for r in camp["runs"]:
            t = test_of(r["name"])
            runs.append({"run": r["name"], "test": t, "type": kind[t], "outcome": r["status"],
                         "wall_s": float(r["wall_time_s"])})
        planned = len(camp["runs"])
        if a.wall_s is None:
            a.wall_s = camp["wall_time_s"]
        if not a.version:
            a.version = camp.get("version", "")
        if a.parallel_runs == 1:
            a.parallel_runs = camp.get("parallel_runs", 1)
    else:
        with open(a.log) as f:
            for line in f:
                m = RUN.match(line)
                if not m:
                    continue
                planned = int(m.group(2))
                name = m.group(3)
                test = test_of(name)
                runs.append({"run": name, "test": test, "type": kind[test],
                             "outcome": m.group(4), "wall_s": float(m.group(5))})
    if not runs:
        sys.exit(f"{a.log}: no finished run ('[k/N] NAME: done ... in T s') found")

    by_test = {}
    for r in runs:
        by_test.setdefault(r["test"], []).append(r)
    tests = []
    for name, rs in by_test.items():
        w = [r["wall_s"] for r in rs if r["outcome"] != "skipped"]
        tests.append({"test": name, "type": rs[0]["type"], "runs": len(rs),
                      "failed": sum(r["outcome"] == "failed" for r in rs),
                      "wall_s_mean": statistics.mean(w) if w else None,
                      "wall_s_min": min(w) if w else None, "wall_s_max": max(w) if w else None,
                      "wall_s_sum": sum(w)})

    def group(pred):
        w = [r["wall_s"] for r in runs if pred(r) and r["outcome"] != "skipped"]
        return {"runs": len(w), "wall_s_sum": sum(w),
                "wall_s_mean": statistics.mean(w) if w else None}

    out = {
        "freerun": "benchmark",
        "name": "native captive CFD campaign",
        "programme": prog.get("name", a.programme),
        "programme_file": a.programme,
        "level": a.level,
        "parallel_runs": a.parallel_runs,
        "freerun_version": a.version,
        "runs_planned": planned,
        "runs_finished": len(runs),
        "runs_failed": sum(r["outcome"] == "failed" for r in runs),
        "campaign_wall_s": a.wall_s,
        "machine": a.machine,
        "run_wall_s_sum": sum(r["wall_s"] for r in runs),
        "steady": group(lambda r: not r["type"].startswith("pmm")),
        "pmm": group(lambda r: r["type"].startswith("pmm")),
        "tests": tests,
        "runs": runs,
    }
    with open(a.output, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"{len(runs)} runs ({out['runs_failed']} failed), steady {out['steady']['wall_s_mean']}, "
          f"pmm {out['pmm']['wall_s_mean']} s per run; campaign {a.wall_s} s -> {a.output}")


if __name__ == "__main__":
    main()

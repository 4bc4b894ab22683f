#!/usr/bin/env python3
"""BB2 captive check (cases/bb2/programme-cfd-check.json) in the native CFD beside the fast model.

    build/freerun cfd captive cases/bb2/programme-cfd-check.json --engine native --vehicle cases/bb2/vehicle.json \
        --level coarse -o out/captive-check-coarse
    build/freerun captive cases/bb2/programme-cfd-check.json --model rom \
        --coefficients cases/bb2/coefficients-provisional.json -o out/captive-check-rom
    python3 results/bb2-freerun/captive_check.py out/captive-check-coarse out/captive-check-rom
    (medium: --level medium -o out/captive-check-medium, then
     python3 results/bb2-freerun/captive_check.py out/captive-check-medium out/captive-check-rom captive-check-medium.json)

Writes captive-check.json: per run the converged wrench (body axes about the CG, N and N m), the CFD's
per-component loads (hull = total minus the actuator surfaces) and the fast model's wrench. The
tow did not meet the runner's stop test (see README); its wrench is the mean of the last 100
iterations of runs/tow/history.csv, with their min and max.
"""
import csv, json, os, sys

here = os.path.dirname(os.path.abspath(__file__))
cfd, rom = sys.argv[1], sys.argv[2]
CH = ["X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm"]
out = {"description": __doc__.strip().splitlines()[0], "runs": {}}
for name in ["tow", "drift_b4", "drift_b8", "arm_r0.3_b0"]:
    f = list(csv.DictReader(open(os.path.join(rom, name + ".csv"))))[-1]
    e = {"fast_model": {k: round(float(f[k]), 4) for k in CH}}
    rec = os.path.join(cfd, name + ".csv")
    if os.path.exists(rec):
        c = list(csv.DictReader(open(rec)))[-1]
        e["cfd_total"] = {k: round(float(c[k]), 4) for k in CH}
        side = json.load(open(os.path.join(cfd, name + ".json")))
        planes = side["producer"].get("planes", [])
        e["cfd_converged_by"] = side["producer"].get("solution", {}).get("message") if isinstance(side["producer"].get("solution"), dict) else None
    else:
        h = list(csv.DictReader(open(os.path.join(cfd, "runs", name, "history.csv"))))[-100:]
        e["cfd_total"] = {k: round(sum(float(r[k]) for r in h) / len(h), 4) for k in CH}
        e["cfd_total_last100_min"] = {k: round(min(float(r[k]) for r in h), 4) for k in CH}
        e["cfd_total_last100_max"] = {k: round(max(float(r[k]) for r in h), 4) for k in CH}
        e["cfd_converged_by"] = "not by the runner's test: %d iterations, last residual %s" % (int(h[-1]["iteration"]), h[-1]["max_residual"])
        last = h[-1]
        planes = []
        for p in ["up_port", "up_stbd", "down_stbd", "down_port", "sail"]:
            planes.append({"name": p, "force_N": [float(last[p + "_" + a + "_N"]) for a in "XYZ"],
                           "moment_Nm": [float(last[p + "_" + a + "_Nm"]) for a in "KMN"],
                           "mean_alpha_deg": float(last[p + "_alpha_deg"])})
    comp = {}
    tot = [e["cfd_total"][k] for k in CH]
    hull = list(tot)
    stern = [0.0] * 6
    for p in planes:
        w = list(p["force_N"]) + list(p["moment_Nm"])
        if p["name"] == "sail":
            comp["sail"] = {k: round(w[i], 4) for i, k in enumerate(CH)}
            comp["sail"]["mean_alpha_deg"] = round(p["mean_alpha_deg"], 3)
        else:
            stern = [stern[i] + w[i] for i in range(6)]
        hull = [hull[i] - w[i] for i in range(6)]
    comp["stern_planes"] = {k: round(stern[i], 4) for i, k in enumerate(CH)}
    comp["hull"] = {k: round(hull[i], 4) for i, k in enumerate(CH)}
    e["cfd_components"] = comp
    e["cfd_minus_fast_percent"] = {k: (round(100 * (e["cfd_total"][k] - e["fast_model"][k]) / e["fast_model"][k], 1)
                                      if abs(e["fast_model"][k]) > 1e-9 else None) for k in CH}
    out["runs"][name] = e
out["mesh"] = json.load(open(os.path.join(cfd, "campaign.json"))).get("mesh")
json.dump(out, open(os.path.join(here, sys.argv[3] if len(sys.argv) > 3 else "captive-check.json"), "w"), indent=1)
for n, e in out["runs"].items():
    print(n)
    for k in ["fast_model", "cfd_total"]:
        print("  %-12s" % k, " ".join("%s %9.3f" % (c, e[k][c]) for c in CH))
    for k, v in e["cfd_components"].items():
        print("  %-12s" % k, " ".join("%s %9.3f" % (c, v[c]) for c in CH))

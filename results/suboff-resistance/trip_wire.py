#!/usr/bin/env python3
"""The towing-tank model's trip wire in the computed resistance.

Reads the `trip-medium-<speed>kn-cd<C_d>` runs (cases/, the `wallres` medium cases with the
case key `trip_wire`: 0.025 in at 8.5 in from the nose) and the same cases without the wire
(summary.json `wall_resolved_at_top_speed`, level medium), and writes trip-wire.json and
trip-wire.md: per speed and C_d, the wire's own drag, what it does to the hull's friction and
pressure drag, the net change of the resistance and the error against the tank.

Usage: python3 results/suboff-resistance/trip_wire.py
"""
import csv, json, os, re

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = os.path.join(HERE, "runs")


def final(d):
    """Final row of a converged run: hull pressure, viscous, total and the wire's drag (N, positive)."""
    log = open(os.path.join(d, "log.txt")).read()
    if "force change below tolerance" not in log:
        raise SystemExit(f"{d}: the run did not meet its force tolerance (log.txt)")
    rows = list(csv.DictReader(open(os.path.join(d, "forces.csv"))))
    r = rows[-1]
    meta = json.load(open(os.path.join(d, "forces.json")))
    window = rows[-int(meta["case"]["simple"]["force_window"]):]
    total = [-float(x["hull_total_X_N"]) - float(x["trip_wire_X_N"]) for x in window]
    return {
        "version": meta["version"],
        "iterations": int(r["iteration"]),
        "frontal_area_m2": meta["trip_wire"]["frontal_area_m2"],
        "wire_cells": meta["trip_wire"]["cells"],
        "drag_coefficient": meta["case"]["trip_wire"]["drag_coefficient"],
        "pressure_N": -float(r["hull_pressure_X_N"]),
        "viscous_N": -float(r["hull_viscous_X_N"]),
        "wire_N": -float(r["trip_wire_X_N"]),
        "resistance_N": total[-1],
        "band_N": [min(total), max(total)],
    }


def main():
    base = {r["speed_kn"]: r for r in json.load(open(os.path.join(HERE, "summary.json")))["wall_resolved_at_top_speed"]["rows"]
            if r["level"] == "medium"}
    rows = []
    for name in sorted(os.listdir(RUNS)):
        m = re.fullmatch(r"trip-medium-([0-9.]+)kn-cd([0-9.]+)", name)
        if not m or not os.path.exists(os.path.join(RUNS, name, "forces.csv")):
            continue
        kn = float(m.group(1))
        t, b = final(os.path.join(RUNS, name)), base[kn]
        dR = t["resistance_N"] - b["resistance_N"]
        rows.append({
            "speed_kn": kn, "measured_N": b["measured_N"], **t,
            "without_wire": {k: b[k] for k in ("resistance_N", "pressure_N", "viscous_N", "version")},
            "change_N": {"wire": round(t["wire_N"], 3), "viscous": round(t["viscous_N"] - b["viscous_N"], 3),
                         "pressure": round(t["pressure_N"] - b["pressure_N"], 3), "net": round(dR, 3)},
            "net_over_wire": round(dR / t["wire_N"], 3),
            "net_change_pct": round(100 * dR / b["resistance_N"], 2),
            "error_pct": round(100 * (t["resistance_N"] / b["measured_N"] - 1), 2),
            "error_without_wire_pct": round(100 * (b["resistance_N"] / b["measured_N"] - 1), 2),
        })
    rows.sort(key=lambda r: (r["drag_coefficient"], r["speed_kn"]))
    out = {"freerun": "suboff_trip_wire", "produced_by": "results/suboff-resistance/trip_wire.py",
           "wire": "0.025 in (0.635 mm) at 8.5 in (0.2159 m) from the nose, reference.md 1.1",
           "rows": rows}
    json.dump(out, open(os.path.join(HERE, "trip-wire.json"), "w"), indent=1)
    with open(os.path.join(HERE, "trip-wire.md"), "w") as f:
        f.write("| C_d | kn | measured N | without wire N | wire N | friction change N | pressure change N | "
                "net change N (% ) | net / wire | with wire N | error without / with |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            c = r["change_N"]
            f.write(f"| {r['drag_coefficient']} | {r['speed_kn']:g} | {r['measured_N']} | {r['without_wire']['resistance_N']:.2f} | "
                    f"{c['wire']:.2f} | {c['viscous']:+.2f} | {c['pressure']:+.2f} | {c['net']:+.2f} ({r['net_change_pct']:+.2f} %) | "
                    f"{r['net_over_wire']:.2f} | {r['resistance_N']:.2f} | {r['error_without_wire_pct']:+.1f} / {r['error_pct']:+.1f} % |\n")
    print(open(os.path.join(HERE, "trip-wire.md")).read())


if __name__ == "__main__":
    main()

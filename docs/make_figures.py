#!/usr/bin/env python3
"""The figures of the validation pages, drawn from the committed result files (stdlib only).

    python3 docs/make_figures.py            write docs/validation/figures/*.svg
    python3 docs/make_figures.py --check    exit status 1 if a committed figure differs from what the files give
"""
import argparse
import csv
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "validation" / "figures"
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#555555"]


def js(path):
    with open(ROOT / path) as f:
        return json.load(f)


def rows(path):
    with open(ROOT / path, newline="") as f:
        return list(csv.DictReader(f))


def nice_ticks(lo, hi, n=5):
    span = hi - lo if hi > lo else 1.0
    raw = span / n
    step = None
    for m in (1, 2, 2.5, 5, 10):
        for e in range(-6, 7):
            s = m * 10 ** e
            if s >= raw:
                step = s if step is None or s < step else step
    import math
    first = step * math.floor(lo / step)
    ticks, t = [], first
    while t <= hi + 1e-9 * span:
        if t >= lo - 1e-9 * span:
            ticks.append(round(t, 10))
        t += step
    return ticks


def fmt(t):
    return f"{t:g}"


class Plot:
    """A line/marker plot in SVG: series of (x, y) points in data coordinates."""

    def __init__(self, title, xlabel, ylabel, xlim, ylim, width=640, height=400, equal=False):
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.x0, self.x1 = xlim
        self.y0, self.y1 = ylim
        self.w, self.h = width, height
        self.ml, self.mr, self.mt, self.mb = 70, 20, 40, 55
        if equal:  # the same scale on both axes (tracks)
            pw, ph = self.w - self.ml - self.mr, self.h - self.mt - self.mb
            sx, sy = (self.x1 - self.x0) / pw, (self.y1 - self.y0) / ph
            s = max(sx, sy)
            cx, cy = (self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2
            self.x0, self.x1 = cx - s * pw / 2, cx + s * pw / 2
            self.y0, self.y1 = cy - s * ph / 2, cy + s * ph / 2
        self.items = []
        self.legend = []
        self.legend_at = "top right"
        self.outside = []  # drawn outside the plot area (bar labels)

    def X(self, x):
        return self.ml + (x - self.x0) / (self.x1 - self.x0) * (self.w - self.ml - self.mr)

    def Y(self, y):
        return self.h - self.mb - (y - self.y0) / (self.y1 - self.y0) * (self.h - self.mt - self.mb)

    def line(self, pts, label, colour, dash=None, markers=False, width=1.8):
        d = " ".join(f"{self.X(x):.1f},{self.Y(y):.1f}" for x, y in pts)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<polyline points="{d}" fill="none" stroke="{colour}" stroke-width="{width}"{extra}/>')
        if markers:
            for x, y in pts:
                self.items.append(f'<circle cx="{self.X(x):.1f}" cy="{self.Y(y):.1f}" r="3.5" fill="{colour}"/>')
        if label:
            self.legend.append((label, colour, dash))

    def markers(self, pts, label, colour):
        for x, y in pts:
            self.items.append(f'<rect x="{self.X(x) - 4:.1f}" y="{self.Y(y) - 4:.1f}" width="8" height="8" fill="none" '
                              f'stroke="{colour}" stroke-width="1.8"/>')
        self.legend.append((label, colour, None))

    def bars(self, values, labels, colour):
        n = len(values)
        slot = (self.x1 - self.x0) / n
        for i, (v, lab) in enumerate(zip(values, labels)):
            xa, xb = self.X(self.x0 + (i + 0.15) * slot), self.X(self.x0 + (i + 0.85) * slot)
            ya, yb = self.Y(max(v, self.y0)), self.Y(self.y0)
            self.items.append(f'<rect x="{xa:.1f}" y="{ya:.1f}" width="{xb - xa:.1f}" height="{yb - ya:.1f}" fill="{colour}"/>')
            xm = (xa + xb) / 2
            self.items.append(f'<text x="{xm:.1f}" y="{ya - 4:.1f}" font-size="10" text-anchor="middle">{v:.0f}</text>')
            self.outside.append(f'<text x="{xm:.1f}" y="{yb + 12:.1f}" font-size="10" text-anchor="end" '
                              f'transform="rotate(-30 {xm:.1f} {yb + 12:.1f})">{lab}</text>')

    def svg(self, xticks=True):
        o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.w}" height="{self.h}" '
             f'viewBox="0 0 {self.w} {self.h}" font-family="sans-serif">',
             f'<rect width="{self.w}" height="{self.h}" fill="white"/>',
             f'<text x="{self.w / 2:.0f}" y="22" font-size="14" text-anchor="middle">{self.title}</text>']
        left, right, top, bottom = self.ml, self.w - self.mr, self.mt, self.h - self.mb
        o.append(f'<rect x="{left}" y="{top}" width="{right - left}" height="{bottom - top}" fill="none" stroke="#333"/>')
        if xticks:
            for t in nice_ticks(self.x0, self.x1):
                x = self.X(t)
                o.append(f'<line x1="{x:.1f}" y1="{bottom}" x2="{x:.1f}" y2="{bottom + 5}" stroke="#333"/>')
                o.append(f'<text x="{x:.1f}" y="{bottom + 18}" font-size="11" text-anchor="middle">{fmt(t)}</text>')
        for t in nice_ticks(self.y0, self.y1):
            y = self.Y(t)
            o.append(f'<line x1="{left - 5}" y1="{y:.1f}" x2="{left}" y2="{y:.1f}" stroke="#333"/>')
            o.append(f'<line x1="{left}" y1="{y:.1f}" x2="{right}" y2="{y:.1f}" stroke="#ddd"/>')
            o.append(f'<text x="{left - 8}" y="{y + 4:.1f}" font-size="11" text-anchor="end">{fmt(t)}</text>')
        if xticks:
            o.append(f'<text x="{(left + right) / 2:.0f}" y="{self.h - 12}" font-size="12" text-anchor="middle">{self.xlabel}</text>')
        o.append(f'<text x="16" y="{(top + bottom) / 2:.0f}" font-size="12" text-anchor="middle" '
                 f'transform="rotate(-90 16 {(top + bottom) / 2:.0f})">{self.ylabel}</text>')
        o.append(f'<svg x="{left}" y="{top}" width="{right - left}" height="{bottom - top}" '
                 f'viewBox="{left} {top} {right - left} {bottom - top}">')
        o += self.items
        o.append("</svg>")
        o += self.outside
        for i, (label, colour, dash) in enumerate(self.legend):
            y = top + 16 + 16 * i if self.legend_at.startswith("top") else bottom - 10 - 16 * (len(self.legend) - 1 - i)
            extra = f' stroke-dasharray="{dash}"' if dash else ""
            lx = right - 230 if self.legend_at.endswith("right") else left + 10
            o.append(f'<line x1="{lx}" y1="{y - 4}" x2="{lx + 22}" y2="{y - 4}" stroke="{colour}" '
                     f'stroke-width="2"{extra}/>')
            o.append(f'<text x="{lx + 28}" y="{y}" font-size="11">{label}</text>')
        o.append("</svg>")
        return "\n".join(o) + "\n"


def suboff_resistance():
    s = js("results/suboff-resistance/summary.json")["wall_resolved_at_top_speed"]["rows"]
    fine = sorted((r["speed_kn"], r["resistance_N"]) for r in s if r["level"] == "fine")
    tank = sorted({(r["speed_kn"], r["measured_N"]) for r in s})
    p = Plot("SUBOFF bare hull: resistance", "speed (kn)", "resistance (N)", (4, 19), (0, 750))
    p.markers(tank, "towing tank (Liu &amp; Huang 1998)", COLOURS[5])
    p.line(fine, "freerun, fine level (38,420 cells)", COLOURS[0], markers=True)
    return p.svg()


def suboff_captive():
    d = js("results/suboff-captive/summary.json")
    p = Plot("SUBOFF at 6.5 kn, static drift: yaw moment", "drift angle (deg)", "N' (L_BP)", (0, 18), (0, 0.0042))
    p.legend_at = "top left"
    p.line([(r["beta_deg"], r["N"]) for r in d["bare"]["sweep"]], "bare hull", COLOURS[0], markers=True)
    p.line([(r["beta_deg"], r["N"]) for r in d["planes-wf"]["sweep"]], "with the four stern planes", COLOURS[1], markers=True)
    return p.svg()


def bb2_turns():
    L = 3.826
    marin = js("results/bb2-freerun/summary.json")["manoeuvres"]["turn-port-20"]["marin"]
    p = Plot("BB2, 20 deg turn to port: tracks of the CFD free runs", "x / L", "y / L", (-0.3, 5.6), (-3.6, 0.6),
             equal=True)
    p.legend_at = "bottom left"
    for i, level in enumerate(("coarse", "medium", "fine")):
        t = rows(f"results/bb2-freerun/turn-port-20-{level}-casing-wf-trajectory-1s.csv")
        p.line([(float(r["x_m"]) / L, float(r["y_m"]) / L) for r in t], f"CFD, {level} level", COLOURS[i])
    td = marin["tactical_diameter_L"]
    p.line([(2.0, -td), (5.6, -td)], f"MARIN tactical diameter {td} L", COLOURS[5], dash="6 4")
    return p.svg()


def spheroid():
    d = js("results/cfd-validation/summary.json")
    fine = {}
    for r in d["spheroid_wallres"]:
        if r.get("resistance_N") is not None:
            fine[r["speed_mps"]] = r["resistance_N"]  # rows are coarse, medium, fine per speed: the finest kept
    ref = sorted({(r["speed_mps"], r["reference_N"]) for r in d["spheroid_wallres"]})
    p = Plot("6:1 spheroid (L = 1.5 m): axial force", "speed (m/s)", "resistance (N)", (0, 2.8), (0, 14))
    p.markers(ref, "thesis, ANSYS CFX", COLOURS[5])
    p.line(sorted(fine.items()), "freerun, finest converged level", COLOURS[0], markers=True)
    return p.svg()


def rom_speed():
    d = js("results/benchmarks/rom-turning-circle.json")["integrators"]
    chosen = [r for r in d if r["rtol"] in (1e-6, 1e-4)]
    seen, keep = set(), []
    for r in chosen:  # one bar per method and tolerance (the first listed)
        k = (r["method"], r["rtol"])
        if k not in seen:
            seen.add(k)
            keep.append(r)
    labels = [f"{r['method']} {r['rtol']:.0e}" for r in keep]
    vals = [r["turns_per_s"] for r in keep]
    p = Plot("BB2 20 deg turn (200 s): turning circles per second on one core", "", "turns per second",
             (0, len(vals)), (0, 1.1 * max(vals)), height=420)
    p.mb = 110
    p.bars(vals, labels, COLOURS[0])
    return p.svg(xticks=False)


FIGURES = {
    "suboff-resistance.svg": suboff_resistance,
    "suboff-captive.svg": suboff_captive,
    "bb2-turns.svg": bb2_turns,
    "spheroid.svg": spheroid,
    "rom-speed.svg": rom_speed,
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    bad = 0
    for name, make in FIGURES.items():
        text = make()
        f = OUT / name
        if a.check:
            if not f.is_file() or f.read_text() != text:
                print(f"{f.relative_to(ROOT)} differs from what the result files give (run docs/make_figures.py)",
                      file=sys.stderr)
                bad += 1
        else:
            f.write_text(text)
            print(f"wrote {f.relative_to(ROOT)}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

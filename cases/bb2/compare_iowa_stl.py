#!/usr/bin/env python3
"""Distance of the published BB2 surfaces (caslabuiowa/IowaBB2model, surface/*.stl, GPL-3.0;
used only as a check) to the surfaces freerun generates from cases/bb2/geometry.json.

    build/freerun geometry cases/bb2/geometry.json -o /tmp/bb2-stl --resolution 0.01
    python3 cases/bb2/compare_iowa_stl.py /tmp/bb2-stl ../shared/data/bb2-iowa-stl

Every vertex of each published file (coordinates x L = 70.2 m, full scale, x from the data
origin) is moved to freerun's generated axes (x from the nose tip 0.096 m aft of the data
origin, divided by the scale 18.348) and its distance to the nearest triangle of the
matching generated parts is printed, max and RMS, in mm at model scale.
"""
import math
import sys

L0, SCALE, NOSE_X = 70.2, 18.348, 0.096
PARTS = {
    "Hull.stl": ["hull"],
    "PropHub.stl": ["hub"],
    "Sail.stl": ["sail"],
    "SailPlanes1.stl": ["sail_stbd", "sail_port"],
    "SailPlanes1-mirrored.stl": ["sail_stbd", "sail_port"],
    "TailPlaneRoots.stl": ["fairing_up_stbd", "fairing_up_port", "fairing_down_port", "fairing_down_stbd"],
}
for f in ["LowerPt1", "LowerPt2", "LowerSt1", "LowerSt2", "UpperPt1", "UpperPt2", "UpperSt1-mirrored", "UpperSt2-mirrored"]:
    PARTS["TailPlane%s.stl" % f] = ["up_stbd", "up_port", "down_port", "down_stbd"]


def read_stl(path, scale=1.0):
    tris, cur = [], []
    for line in open(path):
        w = line.split()
        if w and w[0] == "vertex":
            cur.append(tuple(float(a) * scale for a in w[1:4]))
            if len(cur) == 3:
                tris.append(cur)
                cur = []
    return tris


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def add(a, b, s): return (a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2])


def closest(p, a, b, c):  # Ericson, Real-Time Collision Detection 5.1.5
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0: return a
    bp = sub(p, b); d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3: return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0: return add(a, ab, d1 / (d1 - d3))
    cp = sub(p, c); d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6: return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0: return add(a, ac, d2 / (d2 - d6))
    va = d3 * d6 - d5 * d4
    if va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        return add(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))
    den = 1.0 / (va + vb + vc)
    return add(add(a, ab, vb * den), ac, vc * den)


class Grid:
    def __init__(self, tris, h):
        self.h, self.cells, self.tris = h, {}, tris
        for t, tri in enumerate(tris):
            lo = [min(v[i] for v in tri) for i in range(3)]
            hi = [max(v[i] for v in tri) for i in range(3)]
            for i in range(int(math.floor(lo[0] / h)), int(math.floor(hi[0] / h)) + 1):
                for j in range(int(math.floor(lo[1] / h)), int(math.floor(hi[1] / h)) + 1):
                    for k in range(int(math.floor(lo[2] / h)), int(math.floor(hi[2] / h)) + 1):
                        self.cells.setdefault((i, j, k), []).append(t)

    def distance(self, p):
        c = [int(math.floor(p[i] / self.h)) for i in range(3)]
        best, ring = float("inf"), 0
        while ring < 200:
            seen = set()
            for i in range(c[0] - ring, c[0] + ring + 1):
                for j in range(c[1] - ring, c[1] + ring + 1):
                    for k in range(c[2] - ring, c[2] + ring + 1):
                        if max(abs(i - c[0]), abs(j - c[1]), abs(k - c[2])) != ring: continue
                        for t in self.cells.get((i, j, k), ()):
                            if t in seen: continue
                            seen.add(t)
                            q = closest(p, *self.tris[t])
                            best = min(best, math.dist(p, q))
            if best <= ring * self.h: break
            ring += 1
        return best


def main(gen_dir, iowa_dir):
    k = L0 / SCALE
    grids = {}
    everything = []
    for parts in {tuple(p) for p in PARTS.values()}:
        for p in parts: everything += read_stl("%s/%s.stl" % (gen_dir, p))
    any_part = Grid(everything, 0.01)
    print("distance of each published vertex to the matching generated part(s), and to any generated part")
    print("(a vertex where the published part meets another lies on that part's surface), mm at model scale")
    print("file                          vertices |  max    rms    p95  | any: max    rms    p95  | worst (any) at x, y, z, model m")
    for f, parts in PARTS.items():
        key = tuple(parts)
        if key not in grids:
            tris = []
            for p in parts: tris += read_stl("%s/%s.stl" % (gen_dir, p))
            grids[key] = Grid(tris, 0.01)
        verts = {v for tri in read_stl("%s/%s" % (iowa_dir, f)) for v in tri}
        ds, da, worst, worst_at = [], [], 0.0, None
        for v in verts:
            p = (v[0] * k - NOSE_X / SCALE, v[1] * k, v[2] * k)
            ds.append(grids[key].distance(p))
            da.append(min(ds[-1], any_part.distance(p)))
            if da[-1] > worst: worst, worst_at = da[-1], p
        n = len(ds)
        def stats(x):
            return (1e3 * max(x), 1e3 * math.sqrt(sum(d * d for d in x) / n), 1e3 * sorted(x)[int(0.95 * (n - 1))])
        print("%-28s %8d | %6.2f %6.2f %6.2f | %6.2f %6.2f %6.2f | (%.3f, %.3f, %.3f)" % (f, n, *stats(ds), *stats(da), *worst_at))


if __name__ == "__main__":
    if len(sys.argv) != 3: sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])

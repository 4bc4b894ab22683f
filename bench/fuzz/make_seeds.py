#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets, bench/fuzz/corpus/<target>/, from valid
files of the tree (run from the source tree after tests/cli/data/bad-input/make_corpus.py,
whose records/good folder gives the record seeds; BUILD/freerun writes a polyMesh):

  python3 bench/fuzz/make_seeds.py BUILD/freerun
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.abspath(os.path.join(HERE, "../.."))
OUT = os.path.join(HERE, "corpus")


def put(target, name, data):
    os.makedirs(os.path.join(OUT, target), exist_ok=True)
    with open(os.path.join(OUT, target, name), "wb") as f:
        f.write(data)


def gmsh_box(n=1):
    """n x n x n hexahedra in the unit box, gmsh 4.1 ASCII, sides as physical groups."""
    idx = {}
    nodes = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                nodes.append((i / n, j / n, k / n))
                idx[(i, j, k)] = len(nodes)
    hexes = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                g = lambda a, b, c: idx[(i + a, j + b, k + c)]
                hexes.append([g(0, 0, 0), g(1, 0, 0), g(1, 1, 0), g(0, 1, 0), g(0, 0, 1), g(1, 0, 1), g(1, 1, 1), g(0, 1, 1)])
    sides = []
    for s in range(6):
        ax, hi = s // 2, s % 2
        quads = []
        for h in hexes:
            on = [t for t in h if abs(nodes[t - 1][ax] - hi) < 1e-12]
            if len(on) == 4:
                u, w = (ax + 1) % 3, (ax + 2) % 3
                import math
                c = [sum(nodes[t - 1][d] for t in on) / 4 for d in range(3)]
                on.sort(key=lambda t: math.atan2(nodes[t - 1][w] - c[w], nodes[t - 1][u] - c[u]))
                quads.append(on)
        sides.append(quads)
    names = ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"]
    o = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$PhysicalNames", "7"]
    o += [f'2 {s + 1} "{names[s]}"' for s in range(6)] + ['3 7 "fluid"', "$EndPhysicalNames", "$Entities", "0 0 6 1"]
    o += [f"{s + 1} 0 0 0 1 1 1 1 {s + 1} 0" for s in range(6)] + ["1 0 0 0 1 1 1 1 7 6 1 2 3 4 5 6", "$EndEntities"]
    o += ["$Nodes", f"1 {len(nodes)} 1 {len(nodes)}", f"3 1 0 {len(nodes)}"] + [str(i + 1) for i in range(len(nodes))]
    o += [f"{x!r} {y!r} {z!r}" for x, y, z in nodes] + ["$EndNodes"]
    nel = sum(len(q) for q in sides) + len(hexes)
    o += ["$Elements", f"7 {nel} 1 {nel}"]
    tag = 0
    for s, quads in enumerate(sides):
        o.append(f"2 {s + 1} 3 {len(quads)}")
        for q in quads:
            tag += 1
            o.append(" ".join(map(str, [tag] + q)))
    o.append(f"3 1 5 {len(hexes)}")
    for h in hexes:
        tag += 1
        o.append(" ".join(map(str, [tag] + h)))
    o.append("$EndElements")
    return ("\n".join(o) + "\n").encode()


def main(binary):
    shutil.rmtree(OUT, ignore_errors=True)
    # JSON loaders: the first byte picks the loader (fuzz_json_loaders.cpp)
    loaders = {0: ["cases/*/vehicle.json"], 1: ["cases/remus100/manoeuvres/*.json", "cases/bb2/manoeuvres/turn-port-20.json"],
               2: ["cases/remus100/coefficients-prestero.json", "tests/cli/data/pipeline-spheroid/coefficients-base.json"],
               3: ["tests/cli/data/pipeline-spheroid/programme.json", "cases/bb2/programme-quick.json"],
               4: ["cases/bb2/marin-turning.json"], 5: ["cases/bb2/sweep-*.json"]}
    for k, patterns in loaders.items():
        for p in patterns:
            for f in sorted(glob.glob(os.path.join(SRC, p))):
                with open(f, "rb") as fh:
                    put("json_loaders", f"{k}-{os.path.basename(os.path.dirname(f))}-{os.path.basename(f)}", bytes([k]) + fh.read())
    # record CSV: the CSVs of a virtual captive campaign
    for f in sorted(glob.glob(os.path.join(SRC, "tests/cli/data/bad-input/records/good/*.csv")))[:4]:
        with open(f, "rb") as fh:
            put("record_csv", os.path.basename(f), fh.read())
    # polyMesh: the tiny spheroid mesh, its five files joined at "@@@" lines (fuzz_polymesh.cpp)
    tmp = tempfile.mkdtemp()
    subprocess.run([binary, "mesh", os.path.join(SRC, "tests/cli/data/pipeline-spheroid/cfd-mesh.json"), "--level", "coarse",
                    "-o", os.path.join(tmp, "m")], check=True, stdout=subprocess.DEVNULL)
    parts = []
    for name in ["points", "faces", "owner", "neighbour", "boundary"]:
        with open(os.path.join(tmp, "m/constant/polyMesh", name), "rb") as fh:
            parts.append(fh.read())
    put("polymesh", "spheroid-coarse", b"\n@@@\n".join(parts))
    shutil.rmtree(tmp)
    put("gmsh", "box-1", gmsh_box(1))
    put("gmsh", "box-2", gmsh_box(2))
    for t in sorted(os.listdir(OUT)):
        n = len(os.listdir(os.path.join(OUT, t)))
        size = sum(os.path.getsize(os.path.join(OUT, t, f)) for f in os.listdir(os.path.join(OUT, t)))
        print(f"{t}: {n} seeds, {size} bytes")


if __name__ == "__main__":
    main(os.path.abspath(sys.argv[1]))

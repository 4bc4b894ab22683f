#!/usr/bin/env python3
"""Case files (and the y+ study's grids) for the TMR flat plate, written to RUN_DIR.

The nested family 35 x 25, 69 x 49, 137 x 97 is the Turbulence Modeling Resource's own
(turbmodels.larc.nasa.gov/flatplate_grids.html; the two coarse ones in tests/cfd/data/tmr-flatplate,
the 137 x 97 read from ../shared/data/tmr-flatplate, the resource's GitHub mirror TMBWG/turbmodels
at c3966dd). The y+ study's 225 x 97 grids are made from the resource's recipe
(flatplate_val_ypluseffect.html, ../shared/data/tmr-flatplate/README.md): x from -0.24 to 2 at
dx = 0.01, y_j = dy1 (r^j - 1) / (r - 1) with the listed first spacing dy1 and constant ratio r.
Wall-function grids (y+ 30 to 100) are the same recipe with dy1 chosen for the target y+ and
r for y(96) = 1; they are not the resource's (it has none).

Usage: make_cases.py RUN_DIR [--dx DX] [study...]   study: family | yplus | wallfn | rsm | rsm_yplus
(default the first three; rsm and rsm_yplus: the nested family and the y+ study with the SSG/LRR-omega
Reynolds-stress model, cfd/models/ssg_lrr_model.hpp, and its standard wall values)
--dx: the y+ and wall-function grids' x spacing (default 0.01, the resource's 225 x 97; 0.08 gives
29 x 97, the same wall-normal distribution with every eighth x point, for a loaded machine)
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# the resource's files beside the project (../shared/data/tmr-flatplate), or FREERUN_TMR_DATA
SHARED = os.environ.get("FREERUN_TMR_DATA", os.path.join(os.path.dirname(ROOT), "shared", "data", "tmr-flatplate"))
FAMILY = {
    "35x25": os.path.join(ROOT, "tests/cfd/data/tmr-flatplate/flatplate_clust2_4levelsdown_35x25.p2dfmt"),
    "69x49": os.path.join(ROOT, "tests/cfd/data/tmr-flatplate/flatplate_clust2_3levelsdown_69x49.p2dfmt"),
    "137x97": os.path.join(SHARED, "flatplate_clust2_2levelsdown_137x97.p2dfmt"),
}
# first spacing and constant stretching factor of the resource's y+ grids
YPLUS = [(0.5e-6, 1.13952), (1e-6, 1.13054), (2e-6, 1.12157), (4e-6, 1.11262), (8e-6, 1.10366), (16e-6, 1.09470),
         (32e-6, 1.08570)]
NU = 2e-7  # Re = 5e6 per unit length at U = 1
TREATMENTS = ["standard", "automatic", "cell_blended"]  # in the order they are run


def ratio_for(dy1, n=96, top=1.0):
    lo, hi = 1.0 + 1e-9, 2.0
    for _ in range(200):
        r = 0.5 * (lo + hi)
        if dy1 * (r**n - 1) / (r - 1) < top:
            lo = r
        else:
            hi = r
    return 0.5 * (lo + hi)


def write_grid(path, dy1, r, dx):
    nx = int(round(2.24 / dx)) + 1
    xs = [-0.24 + dx * i for i in range(nx)]
    ys = [dy1 * (r**j - 1) / (r - 1) for j in range(97)]
    with open(path, "w") as f:
        f.write("1\n%d 97\n" % nx)
        vals = [x for y in ys for x in xs] + [y for y in ys for x in xs]
        for i in range(0, len(vals), 4):
            f.write(" ".join("%.17g" % v for v in vals[i:i + 4]) + "\n")


def case(grid, out_dir, treatment, iterations, model="kOmegaSST"):
    return {
        "freerun": "cfd_case",
        "mesh": {"kind": "plot3d", "path": grid, "layout": "tmr_flat_plate"},
        "fluid": {"density_kgpm3": 1.0, "kinematic_viscosity_m2ps": NU},
        "flow": {"speed_mps": 1.0, "direction": [1.0, 0.0, 0.0], "initial_field": "uniform"},
        # k = 1.125 U^2 / Re_L (intensity sqrt(k / 1.5) / U), omega = k / (0.009 nu) = 125 U / L
        "turbulence": {"model": model, "intensity": math.sqrt(1.125 * NU / 1.5), "viscosity_ratio": 0.009,
                       "wall_treatment": treatment},
        "boundaries": {"inflow": {"type": "velocity_inlet"}, "outflow": {"type": "pressure_outlet"},
                       "top": {"type": "pressure_outlet"}, "plate": {"type": "no_slip_wall"},
                       "symmetry": {"type": "symmetry"}, "front": {"type": "symmetry"}, "back": {"type": "symmetry"}},
        "schemes": {"grad_U": "least_squares", "grad_U_limited": False, "grad_p": "least_squares", "grad_p_limited": False,
                    "grad_turbulence": "least_squares", "grad_turbulence_limited": False, "div_U": "linear_upwind",
                    "div_U_bounded": False, "div_turbulence": "upwind", "nonorthogonal_correction": True,
                    "nonorthogonal_correctors": 0, "ddt": "steady"},
        "solvers": {"U": {"type": "pbicgstab", "tolerance": 1e-14, "rel_tol": 0.01, "max_iter": 100},
                    "p": {"type": "pcg", "tolerance": 1e-14, "rel_tol": 0.01, "max_iter": 1000},
                    "turbulence": {"type": "pbicgstab", "tolerance": 1e-30, "rel_tol": 0.01, "max_iter": 100}},
        "simple": {"iterations": iterations, "relaxation_U": 0.7, "relaxation_p": 0.3, "relaxation_turbulence": 0.5,
                   "residual_tolerance": 1e-9, "force_tolerance": 1e-5, "force_window": 200},
        # the plate's drag per unit span: C_D = X / (q * 1 m * 0.01 m), the resource's C_d
        "forces": {"patches": ["plate"], "reference_point_m": [0.0, 0.0, 0.0], "reference_area_m2": 0.01,
                   "reference_length_m": 1.0, "mesh_axes": "body"},
        "output": {"directory": out_dir, "checkpoint_interval": 0, "progress_interval": 500, "vtk": False},
    }


def main():
    run = os.path.abspath(sys.argv[1])
    args = sys.argv[2:]
    dx = 0.01
    if args[:1] == ["--dx"]:
        dx, args = float(args[1]), args[2:]
    studies = args or ["family", "yplus", "wallfn"]
    tag = "" if dx == 0.01 else "dx%g-" % dx
    os.makedirs(run, exist_ok=True)
    cases = []
    for t in TREATMENTS:
        if "yplus" in studies:
            for dy1, r in YPLUS:
                g = os.path.join(run, "yplus_%sdy%.1e.p2dfmt" % (tag, dy1))
                write_grid(g, dy1, r, dx)
                cases.append(("yplus-%s%.1e-%s" % (tag, dy1, t), g, t, 40000))
        if "family" in studies:
            for name, grid in FAMILY.items():
                cases.append(("family-%s-%s" % (name, t), grid, t, 40000))
        if "wallfn" in studies and t != "standard":  # standard is low-Re only
            # first-cell centre y+ about 30, 60, 100 at x = 1.5 (u_tau ~ 0.0355): y_P = y+ nu / u_tau, dy1 = 2 y_P
            for yp in (30, 60, 100):
                dy1 = 2 * yp * NU / 0.0355
                g = os.path.join(run, "wallfn_%syp%d.p2dfmt" % (tag, yp))
                write_grid(g, dy1, ratio_for(dy1, 96, 1.0), dx)
                cases.append(("wallfn-%syp%d-%s" % (tag, yp, t), g, t, 40000))
    if "rsm" in studies:
        # the same freestream: R_ij = (2/3) k delta_ij from the intensity, omega = 125 U / L
        for name, grid in FAMILY.items():
            cases.append(("rsm-%s-standard" % name, grid, "standard", 40000, "SSGLRR-omega"))
    if "rsm_yplus" in studies:
        for dy1, r in YPLUS:
            g = os.path.join(run, "yplus_%sdy%.1e.p2dfmt" % (tag, dy1))
            write_grid(g, dy1, r, dx)
            cases.append(("rsm-yplus-%s%.1e-standard" % (tag, dy1), g, "standard", 40000, "SSGLRR-omega"))
    names = []
    for entry in cases:
        name, grid, t, its = entry[:4]
        model = entry[4] if len(entry) > 4 else "kOmegaSST"
        path = os.path.join(run, name + ".json")
        c = case(grid, os.path.join(run, name), t, its, model)
        if model != "kOmegaSST" or name.startswith("family-"):
            c["output"]["vtk"] = True  # the u+ profile at x = 0.97 (uplus_profile.py)
        with open(path, "w") as f:
            json.dump(c, f, indent=1)
        names.append(path)
    print("\n".join(names))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Write the case files of the SUBOFF bare-hull series at every tank speed of the corrected
table (reference.md 2.1: the sixth point at 17.99 kn), on the three levels of
cases/suboff/cfd-mesh-wall-top-speed.json, in fresh water at 15 and at 20 deg C (the table's
water temperature is not known), with k-omega SST and one of the two wall treatments of the
TMR flat plate (docs/validation/flat-plate.md):
  current-*  `automatic`: the treatment that keeps c_f within 0.1 % of its own y+ 0.09 value up
             to y+ 2.9 and with wall functions; the series the project stands behind
  wallstd-*  `standard`: the resource's wall value, which reproduces CFL3D's y+ row (and its
             y+ sensitivity); the comparison that measures what the wall treatment moves

Water properties: ITTC Recommended Procedure 7.5-02-01-03 (2011), fresh water:
15 deg C rho 999.10 kg/m^3, nu 1.1386e-6 m^2/s; 20 deg C rho 998.20, nu 1.0034e-6.

Usage: python3 results/suboff-resistance/make_current_cases.py
(writes cases/<series>-<T>C-<level>-<speed>kn.json from cases/wallres-medium-16kn.json).
"""
import copy, json, os

HERE = os.path.dirname(os.path.abspath(__file__))
SPEEDS_KN = (5.92, 10.0, 11.84, 13.92, 16.0, 17.99)
WATER = {15: (999.10, 1.1386e-6), 20: (998.20, 1.0034e-6)}
LEVELS = ("coarse", "medium", "fine")
SERIES = {"current": "automatic", "wallstd": "standard"}


def speed_label(kn):
    return ("%g" % kn)


def main():
    template = json.load(open(os.path.join(HERE, "cases", "wallres-medium-16kn.json")))
    for series, wall in SERIES.items():
      for temp, (rho, nu) in WATER.items():
        for level in LEVELS:
            for kn in SPEEDS_KN:
                c = copy.deepcopy(template)
                name = "%s-%dC-%s-%skn" % (series, temp, level, speed_label(kn))
                c["mesh"]["level"] = level
                # the fine level needs up to about 4,500 SIMPLE iterations to meet the force tolerance
                # (the wallres series' fine cases have the same 6,000)
                c["simple"]["iterations"] = 6000 if level == "fine" else 3000
                c["fluid"] = {"density_kgpm3": rho, "kinematic_viscosity_m2ps": nu}
                c["flow"]["speed_kn"] = kn
                c["turbulence"]["wall_treatment"] = wall
                c["output"]["directory"] = "../runs/" + name
                with open(os.path.join(HERE, "cases", name + ".json"), "w") as f:
                    json.dump(c, f, indent=2)
                    f.write("\n")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The SUBOFF stern appendages' exposed planform for the actuator surfaces' "planform" key.

The resolved planes of cfd/mesh/appended_surface.hpp (Groves et al. 1989 section 1.3):
chord c(r) = -0.466308 r + 0.88859 ft, straight trailing edge at x = 13.146284 ft from the
nose, tip at R_MAX = 5/6 ft, NACA 0020 (thickness a fifth of the chord), radial stock at
x = 12.673 ft (the quarter chord of the chord at mid exposed span, a freerun assumption).
Exposed: outside the hull (SuboffHull::radius_ft, DARPA2 afterbody), from the hull's radius
at the stock (0.132 m) to the tip, each station's leading edge where the hull leaves it if
that is aft of the plane's own. The exposed triangle aft of the stock between the hull's
radius at the trailing edge (0.083 m) and at the stock is left out: its strips would stand
wholly aft of the stock, and a deflected slab of their thickness (a fifth of 0.03 to 0.06 m)
leaves the one row of cell centres the 20-sector captive mesh has in each plane; it is
printed as excluded_area_m2. Body axes: x forward from the reference point 2.013 m
aft of the nose. Prints the JSON planform and the root point."""
import json, math
FT = 0.3048
def radius_ft(x):
    rmax = 5.0 / 6.0
    if x <= 10.645833: return rmax
    rh, K0, K1 = 0.1175, 10.0, 44.6244
    xi = (13.979167 - x) / 3.333333
    x2, x3 = xi * xi, xi ** 3
    s = (rh * rh + rh * K0 * x2 + (20 - 20 * rh * rh - 4 * rh * K0 - K1 / 3) * x3 + (-45 + 45 * rh * rh + 6 * rh * K0 + K1) * xi ** 4
         + (36 - 36 * rh * rh - 4 * rh * K0 - K1) * xi ** 5 + (-10 + 10 * rh * rh + rh * K0 + K1 / 3) * xi ** 6)
    return rmax * math.sqrt(max(s, 0.0))
TE, STOCK, RTIP, REF = 13.146284, 12.673, 5.0 / 6.0, 2.013
chord = lambda r: -0.466308 * r + 0.88859
def hull_x(r):  # the x aft of the stock where the hull's radius falls to r
    a, b = STOCK - 1.0, TE
    for _ in range(80):
        m = 0.5 * (a + b)
        a, b = (m, b) if radius_ft(m) > r else (a, m)
    return 0.5 * (a + b)
r_te = radius_ft(TE)
r_stock = radius_ft(STOCK)
r_root = r_stock
n = 8
rs = [r_root + (RTIP - r_root) * k / n for k in range(n + 1)]
# a station where the exposed leading edge changes from the hull line to the plane's own

le, te, th = [], [], []
for r in rs:
    x_le = TE - chord(r)
    # at the root itself the exposed chord closes to nothing: the first station takes the
    # leading edge 0.5 mm further out (full scale of the model)
    x_le = max(x_le, hull_x(r))
    c = TE - x_le
    le.append(round((REF - x_le * FT), 6)); te.append(round(REF - TE * FT, 6))
    c_m = le[-1] - te[-1]
    th.append(math.floor(1e6 * 0.2 * min(chord(r) * FT, c_m)) / 1e6)
def exposed_chord(r):
    return TE - max(TE - chord(r), hull_x(r))
m = 400
excluded = sum(exposed_chord(r_te + (r_stock - r_te) * (k + 0.5) / m) * (r_stock - r_te) / m for k in range(m)) * FT * FT
out = {"excluded_area_m2": round(excluded, 6), "root_radius_m": round(r_root * FT, 6), "stock_x_body_m": round(REF - STOCK * FT, 6),
       "hull_radius_at_stock_m": round(r_stock * FT, 6), "span_m": round((RTIP - r_root) * FT, 6),
       "planform": {"s_m": [round((r - r_root) * FT, 6) for r in rs], "leading_edge_x_m": le, "trailing_edge_x_m": te, "thickness_m": th}}
print(json.dumps(out, indent=1))

#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes data/room.bde: a Cornell-like room of surfels (BDE ASCII version 2), one object
per wall with its material, and an emissive patch under the ceiling. The room spans
[0, 1] in x and z and [0, 1] in y (y up); the camera looks in through the open side z = 1.
Run once; the result is committed, so the demo does not need Python."""
import sys

H = 0.0125  # grid spacing
n = int(round(1 / H))

def grid(fixed_axis, value, normal, lo=0.0, hi=1.0, lo2=0.0, hi2=1.0):
    pts = []
    m1 = int(round((hi - lo) / H)); m2 = int(round((hi2 - lo2) / H))
    for i in range(m1 + 1):
        for j in range(m2 + 1):
            a, b = lo + i * (hi - lo) / m1, lo2 + j * (hi2 - lo2) / m2
            p = [0.0, 0.0, 0.0]
            others = [k for k in range(3) if k != fixed_axis]
            p[fixed_axis] = value; p[others[0]] = a; p[others[1]] = b
            pts.append((p, normal))
    return pts

objects = [
    ("floor", grid(1, 0.0, (0, 1, 0)), "ambient 0.73 0.73 0.73 diffuse 0.73 0.73 0.73"),
    ("ceiling", grid(1, 1.0, (0, -1, 0)), "ambient 0.73 0.73 0.73 diffuse 0.73 0.73 0.73"),
    ("back wall", grid(2, 0.0, (0, 0, 1)), "ambient 0.73 0.73 0.73 diffuse 0.73 0.73 0.73"),
    ("left wall", grid(0, 0.0, (1, 0, 0)), "ambient 0.65 0.05 0.05 diffuse 0.65 0.05 0.05"),
    ("right wall", grid(0, 1.0, (-1, 0, 0)), "ambient 0.12 0.45 0.15 diffuse 0.12 0.45 0.15"),
    ("lamp", grid(1, 0.995, (0, -1, 0), 0.38, 0.62, 0.38, 0.62), "diffuse 0.78 0.78 0.78 emission 12 12 12"),
]
out = ["2", "# A Cornell-like room of surfels for BDE's demo (scripts/make_room.py)", "fields x y z nx ny nz"]
for name, pts, material in objects:
    out.append(f"object {name}")
    out.append(f"material {material}")
    out.append(f"points {len(pts)}")
    for p, nrm in pts:
        out.append(f"{p[0]:.5g} {p[1]:.5g} {p[2]:.5g} {nrm[0]} {nrm[1]} {nrm[2]}")
open(sys.argv[1] if len(sys.argv) > 1 else "room.bde", "w").write("\n".join(out) + "\n")

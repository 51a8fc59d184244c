# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""A tour of BDE from Python, cell by cell (# %% marks cells for Jupyter or VS Code):
read a scan, estimate and orient its normals, query neighbours, cast rays at its
surfels, render it, write the results.

    python3 examples/python_tour.py data/bun_zipper.ply OUT_DIR

(with the bde package importable: installed, or PYTHONPATH=build/python). It prints
what each step found and writes OUT_DIR/bunny_normals.ply, OUT_DIR/tour.png and
OUT_DIR/tour_depth.png."""

# %% Read any format BDE knows; the arrays are numpy views of BDE's own buffers.
import os
import sys
import time

import numpy as np

import bde

path, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
cloud = bde.read(path)
print(f"{path}: {cloud}, {cloud.report.format} {cloud.report.encoding}")
lo, hi = cloud.positions.min(axis=0), cloud.positions.max(axis=0)
print(f"  bounds {np.round(lo, 4)} .. {np.round(hi, 4)}")

# %% Normals (PCL's maths, k nearest neighbours), oriented outwards over a spanning tree.
t0 = time.perf_counter()
normals, curvature = bde.estimate_normals(cloud.positions, k=16)
parts = bde.orient_mst(cloud.positions, normals)
cloud.normals, cloud.curvature = normals, curvature
print(f"normals of {len(cloud)} points in {time.perf_counter() - t0:.3f} s, {parts} connected part(s), "
      f"median curvature {np.nanmedian(curvature):.4f}")
print("  notes:", bde.write(cloud, os.path.join(out, "bunny_normals.ply")) or "none")

# %% Neighbours: the 8 nearest of every point at once, and everything within a radius.
tree = bde.PointTree(cloud.positions)
indices, sq_distances = tree.knn(cloud.positions, k=8)
spacing = float(np.median(np.sqrt(sq_distances[:, 1])))
print(f"k-NN of all points: median spacing {spacing:.5f}")
near, _ = tree.radius(cloud.positions[0], 3 * spacing)
print(f"  {len(near)} points within {3 * spacing:.5f} of point 0")

# %% Rays against the surfels (discs with radii from the spacing): a depth image.
radii = bde.surfel_radii(cloud.positions)
surfels = bde.SurfelTree(cloud.positions, normals, radii)
centre = (lo + hi) / 2
eye = centre + np.float32([0, 0, 3 * (hi - lo).max()])
w, h = 160, 120
ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
half = 0.6 * (hi - lo).max()
targets = np.stack([centre[0] + (xs / w - 0.5) * 2 * half * w / h,
                    centre[1] - (ys / h - 0.5) * 2 * half, np.full_like(xs, centre[2])], axis=-1)
t, hit = surfels.intersect(eye, (targets - eye).reshape(-1, 3))
print(f"{w * h} rays: {np.count_nonzero(hit >= 0)} hit a surfel")
depth = np.where(np.isfinite(t), t, np.nan).reshape(h, w)
shade = 1 - (depth - np.nanmin(depth)) / (np.nanmax(depth) - np.nanmin(depth) + 1e-9)
linear = np.nan_to_num(shade) ** 2.2  # write_image encodes linear values as sRGB
bde.write_image(np.repeat(linear[..., None], 3, axis=2).astype(np.float32),
                os.path.join(out, "tour_depth.png"))

# %% Render: a scene built in Python (an XML scene works the same: bde.Scene.read).
scene = bde.Scene()  # the camera frames the surfels until placed
scene.render.width, scene.render.height = 320, 240
scene.render.illumination = bde.RenderSettings.Illumination.hard
scene.render.ambient = (0.1, 0.1, 0.1)
scene.add_object(cloud, material=bde.Material(diffuse=(0.8, 0.7, 0.6), specular=(0.2, 0.2, 0.2), phong=20))
rendering = bde.render(scene)
camera = rendering.camera
scene.camera.automatic = False
scene.camera.position, scene.camera.look_at = camera.position, camera.look_at
scene.add_light(camera.position + np.float32([0.1, 0.2, 0]), (0.4, 0.4, 0.4))
rendering = bde.render(scene)
image = rendering.image  # (240, 320, 3) float32, linear
bde.write_image(image, os.path.join(out, "tour.png"))
print(f"rendered {image.shape[1]}x{image.shape[0]}: {rendering.stats.rays} rays in "
      f"{rendering.stats.seconds:.3f} s, mean radiance {image.mean():.3f}")

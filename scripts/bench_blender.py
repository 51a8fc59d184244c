# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Speed of the Blender add-on (docs/performance.md), in headless Blender:

    BLENDER_USER_SCRIPTS=build/blender_scripts blender -b --factory-startup \
        --addons bde_blender --python scripts/bench_blender.py -- TOOLS_DIR DATA_DIR

1. the export of a 1M-face mesh (a 1000 x 1000 grid) to about a million surfels;
2. a 10M-point cloud (a vertex-only mesh with colours and normals, as the importer makes
   it): its export, and the whole F12 (320 x 240, hard shadows); then the same cloud
   without normals, which bde-normals estimates during the export;
3. the whole F12 of the demo's Cornell-like room rebuilt in Blender (blender_cornell.py).
"""

import os
import sys
import tempfile
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_cornell  # noqa: E402
from bde_blender import export  # noqa: E402

TOOLS, DATA = sys.argv[sys.argv.index("--") + 1:][:2]


def bench_export():
    blender_cornell.clear()
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=1001, y_subdivisions=1001, size=2)
    grid = bpy.context.object
    faces = len(grid.data.polygons)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    bpy.context.scene.collection.objects.link(cam)
    cam.location = (0, 0, 3)
    bpy.context.scene.camera = cam
    bpy.context.scene.bde.density = 250000  # about 1M surfels on the 4 m^2
    depsgraph = bpy.context.evaluated_depsgraph_get()
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        cpu = time.process_time()
        result = export.export_scene(depsgraph, folder)
        wall, python = time.perf_counter() - start, time.process_time() - cpu
    print(f"BENCH export: {faces} faces -> {result.surfels} surfels in {wall:.2f} s "
          f"({python:.2f} s CPU)")


def cloud_of(points: int) -> bpy.types.Object:
    """A wavy 10 m square of `points` points with colours and bde_normal normals."""
    rng = np.random.default_rng(1)
    xy = rng.random((points, 2), dtype=np.float32) * 10 - 5
    z = 0.2 * np.sin(xy[:, 0]) * np.cos(xy[:, 1])
    co = np.column_stack([xy, z]).astype(np.float32)
    mesh = bpy.data.meshes.new("scan")
    mesh.vertices.add(points)
    mesh.vertices.foreach_set("co", co.ravel())
    colors = mesh.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
    colors.data.foreach_set("color", rng.random(points * 4, dtype=np.float32))
    normals = mesh.attributes.new("bde_normal", "FLOAT_VECTOR", "POINT")
    normals.data.foreach_set("vector", np.tile(np.float32([0, 0, 1]), points))
    obj = bpy.data.objects.new("scan", mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def timed_export(label):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    with tempfile.TemporaryDirectory() as folder:
        start, cpu = time.perf_counter(), time.process_time()
        result = export.export_scene(depsgraph, folder)
        wall, python = time.perf_counter() - start, time.process_time() - cpu
    print(f"BENCH {label}: {result.surfels} surfels in {wall:.2f} s ({python:.2f} s CPU in "
          "Blender's Python)")


def timed_f12(label):
    scene = bpy.context.scene
    scene.render.filepath = os.path.join(tempfile.gettempdir(), "bde_bench_cloud.png")
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"BENCH {label}: {time.perf_counter() - start:.2f} s")


def bench_cloud(points=10_000_000):
    blender_cornell.clear()
    obj = cloud_of(points)
    scene = bpy.context.scene
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.location, cam.rotation_euler = (0, -9, 6), (0.98, 0, 0)
    scene.camera = cam
    lamp = bpy.data.objects.new("lamp", bpy.data.lights.new("lamp", "POINT"))
    lamp.data.energy, lamp.location = 5000, (3, -4, 6)
    scene.collection.objects.link(lamp)
    scene.render.engine = "BDE"
    scene.render.resolution_x, scene.render.resolution_y = 320, 240
    scene.render.resolution_percentage = 100
    scene.bde.illumination = "hard"
    timed_export(f"cloud export, {points} points with normals")
    timed_f12(f"cloud F12, {points} points with normals (320 x 240, hard)")
    obj.data.attributes.remove(obj.data.attributes["bde_normal"])
    timed_export(f"cloud export, {points} points without normals (bde-normals -k 16)")


blender_cornell.use_tools(os.path.abspath(TOOLS))
bench_export()
bench_cloud()
blender_cornell.cornell(DATA, os.path.join(tempfile.gettempdir(), "bde_cornell.png"))
sys.exit(0)

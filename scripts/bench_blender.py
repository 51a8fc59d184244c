# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Speed of the Blender add-on (docs/performance.md), in headless Blender:

    BLENDER_USER_SCRIPTS=build/blender_scripts blender -b --factory-startup \
        --addons bde_blender --python scripts/bench_blender.py -- TOOLS_DIR DATA_DIR [OUT.png]

1. the export of a 1M-face mesh (a 1000 x 1000 grid) to about a million surfels;
2. the demo's Cornell-like room with the Stanford bunny rebuilt in Blender (walls with
   Diffuse BSDFs, an emissive lamp patch, the bunny's mesh), exported and rendered with F12
   as the demo renders it (Monte Carlo, 64 paths, emitter sampling); its picture goes to
   OUT.png when given.
"""

import math
import os
import sys
import tempfile
import time

import addon_utils
import bpy
from mathutils import Vector

from bde_blender import export

TOOLS, DATA = sys.argv[sys.argv.index("--") + 1:][:2]
OUT = (sys.argv[sys.argv.index("--") + 1:] + [""])[2]
addon_utils.enable("bde_blender", default_set=True)
bpy.context.preferences.addons["bde_blender"].preferences.tools_dir = TOOLS


def clear():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)


def shader(name, color, emission=0.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nodes = m.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    if emission:
        s = nodes.new("ShaderNodeEmission")
        s.inputs["Strength"].default_value = emission
    else:
        s = nodes.new("ShaderNodeBsdfDiffuse")
    s.inputs["Color"].default_value = (*color, 1)
    m.node_tree.links.new(s.outputs[0], nodes["Material Output"].inputs["Surface"])
    return m


def plane(name, location, rotation, size, material, scale=(1, 1, 1)):
    bpy.ops.mesh.primitive_plane_add(size=size, location=location, rotation=rotation)
    obj = bpy.context.object
    obj.name = name
    obj.scale = scale
    obj.data.materials.append(material)
    return obj


def bench_export():
    clear()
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


def cornell():
    """The demo room in Blender's axes (z up; the demo's y is z here, its z is -y)."""
    clear()
    scene = bpy.context.scene
    white, red, green = (shader(n, c) for n, c in (("white", (0.73, 0.73, 0.73)),
                                                    ("red", (0.65, 0.05, 0.05)),
                                                    ("green", (0.12, 0.45, 0.15))))
    plane("floor", (0.5, 0.5, 0), (0, 0, 0), 1, white)
    plane("ceiling", (0.5, 0.5, 1), (math.pi, 0, 0), 1, white)
    plane("back wall", (0.5, 1, 0.5), (math.pi / 2, 0, 0), 1, white)
    plane("left wall", (0, 0.5, 0.5), (0, math.pi / 2, 0), 1, red)
    plane("right wall", (1, 0.5, 0.5), (0, -math.pi / 2, 0), 1, green)
    plane("lamp", (0.5, 0.5, 0.995), (math.pi, 0, 0), 0.24, shader("lamp", (1, 1, 1), 12))
    bpy.ops.import_mesh.ply(filepath=os.path.join(DATA, "bun_zipper.ply"))
    bunny = bpy.context.selected_objects[0]
    bunny.data.materials.append(shader("bunny", (0.85, 0.85, 0.85)))
    bunny.scale = (3, 3, 3)
    bunny.rotation_euler = (math.pi / 2, 0, 0.4)  # the scan is y up
    bunny.location = (0.55, 0.55, -0.1)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.location = (0.5, -1.35, 0.5)
    cam.rotation_euler = Vector((0, 1, 0)).to_track_quat("-Z", "Y").to_euler()
    cam.data.lens = 36 / (2 * math.tan(math.radians(37) / 2))  # 37 degrees, square image
    scene.camera = cam
    scene.world = bpy.data.worlds.new("black")
    scene.world.color = (0, 0, 0)
    scene.render.resolution_x = scene.render.resolution_y = 320
    scene.render.resolution_percentage = 100
    scene.render.engine = "BDE"
    s = scene.bde
    s.illumination, s.samples, s.max_depth, s.antialias = "montecarlo", 64, 4, True
    s.sample_emitters, s.blend, s.density = True, True, 20000
    depsgraph = bpy.context.evaluated_depsgraph_get()
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        result = export.export_scene(depsgraph, folder)
        print(f"BENCH cornell export: {result.surfels} surfels, {result.objects} objects in "
              f"{time.perf_counter() - start:.2f} s")
    scene.render.filepath = OUT or os.path.join(tempfile.gettempdir(), "bde_cornell.png")
    scene.render.image_settings.file_format = "PNG"
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"BENCH cornell F12: {time.perf_counter() - start:.2f} s (320 x 320, 64 paths, "
          f"depth 4, AA), wrote {scene.render.filepath}")


bench_export()
cornell()
sys.exit(0)

# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""A scan rendered from Blender with F12, as a new user does it: File > Import > BDE point
cloud (the bundled stereo scan of a table with a mug, in its own colours), a camera where
the sensor was, a lamp beside it, Render Engine BDE, F12. The cloud has no normals, so
BDE estimates them (with a note in Blender's report):

    BLENDER_USER_SCRIPTS=build/blender_scripts blender -b --factory-startup \\
        --addons bde_blender --python scripts/blender_scan.py -- TOOLS_DIR DATA_DIR OUT.png
"""

import math
import os
import sys
import time

import bpy
from mathutils import Matrix, Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_cornell  # noqa: E402


def scan_scene(data):
    blender_cornell.clear()
    scene = bpy.context.scene
    path = os.path.join(data, "table_scene_mug_stereo_textured.pcd")
    bpy.ops.import_scene.bde_cloud(filepath=path)
    # The scan is in its sensor's frame (x right, y down, z forward): the camera stands at
    # the sensor, looking at the scan's centre with -y up (up in the picture).
    cam = bpy.data.objects.new("sensor", bpy.data.cameras.new("sensor"))
    scene.collection.objects.link(cam)
    forward = Vector((0.065, 0.017, 1.0)).normalized()  # the middle of what it saw
    right = forward.cross(Vector((0, -1, 0))).normalized()
    up = right.cross(forward)
    cam.matrix_world = Matrix((right, up, -forward)).transposed().to_4x4()
    cam.data.lens = 18 / math.tan(math.radians(37) / 2)  # 37 degrees across: all of it
    scene.camera = cam
    lamp = bpy.data.objects.new("lamp", bpy.data.lights.new("lamp", "POINT"))
    lamp.data.energy, lamp.location = 40, (0.25, -0.35, 0.0)
    scene.collection.objects.link(lamp)
    scene.world = bpy.data.worlds.new("dim")
    scene.world.color = (0.01, 0.01, 0.01)
    scene.view_settings.view_transform = "Standard"
    scene.render.resolution_x, scene.render.resolution_y = 640, 480
    scene.render.resolution_percentage = 100
    scene.render.engine = "BDE"
    scene.bde.illumination, scene.bde.antialias = "hard", True
    return scene


if __name__ == "__main__":
    tools, data, out = sys.argv[sys.argv.index("--") + 1:][:3]
    blender_cornell.use_tools(os.path.abspath(tools))
    scene = scan_scene(data)
    scene.render.filepath = os.path.abspath(out)
    scene.render.image_settings.file_format = "PNG"
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"BENCH scan F12: {time.perf_counter() - start:.2f} s (640 x 480, hard shadows, AA, "
          f"normals estimated), wrote {scene.render.filepath}")
    sys.exit(0)

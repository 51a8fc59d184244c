# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The demo's Cornell-like room with the Stanford bunny, rebuilt in Blender and rendered
with F12 through the BDE add-on (walls with Diffuse BSDFs, an emissive lamp patch, the
bunny's mesh; Monte Carlo, 64 paths, emitter sampling, as scenes/cornell_mc.xml):

    BLENDER_USER_SCRIPTS=build/blender_scripts blender -b --factory-startup \
        --addons bde_blender --python scripts/blender_cornell.py -- TOOLS_DIR DATA_DIR OUT.png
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


def use_tools(folder):
    addon_utils.enable("bde_blender", default_set=True)
    bpy.context.preferences.addons["bde_blender"].preferences.tools_dir = folder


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


def cornell(data, out):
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
    bpy.ops.import_mesh.ply(filepath=os.path.join(data, "bun_zipper.ply"))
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
    scene.render.filepath = out
    scene.render.image_settings.file_format = "PNG"
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"BENCH cornell F12: {time.perf_counter() - start:.2f} s (320 x 320, 64 paths, "
          f"depth 4, AA), wrote {scene.render.filepath}")


if __name__ == "__main__":
    tools, data, out = sys.argv[sys.argv.index("--") + 1:][:3]
    use_tools(os.path.abspath(tools))
    cornell(data, os.path.abspath(out))
    sys.exit(0)

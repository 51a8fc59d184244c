# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""What the add-on's tests in headless Blender share: the case's arguments, checks,
scenes built from nothing, renders read back as arrays. Each test file runs one case:

    blender -b --factory-startup --addons bde_blender --python-exit-code 1 \
        --python tests/blender/FILE.py -- CASE TOOLS_DIR DATA_DIR
"""

import os
import shutil
import sys
import tempfile

import addon_utils
import bpy
import numpy as np
from mathutils import Vector

CASE, TOOLS, DATA = sys.argv[sys.argv.index("--") + 1:][:3]
SCRATCH = tempfile.mkdtemp(prefix="bde-blender-test-")


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print(f"ok: {message}")


# --addons loads the add-on without listing it in the preferences, where its settings live.
addon_utils.enable("bde_blender", default_set=True)


def use_tools(folder):
    bpy.context.preferences.addons["bde_blender"].preferences.tools_dir = folder


def empty_scene():
    # Not read_factory_settings: it would disable the add-on again.
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    use_tools(TOOLS)
    scene = bpy.context.scene
    scene.world = bpy.data.worlds.new("black")
    scene.world.color = (0, 0, 0)
    return scene


def principled(name, color, roughness=0.5, specular=0.5):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1)
    bsdf.inputs["Roughness"].default_value = roughness
    (bsdf.inputs.get("Specular") or bsdf.inputs["Specular IOR Level"]).default_value = specular
    return m


def diffuse(name, color):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nodes = m.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    d = nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (*color, 1)
    m.node_tree.links.new(d.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    return m


def add_camera(scene, location, target, lens=35.0):
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.location = location
    direction = Vector(np.subtract(target, location))
    cam.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    cam.data.lens = lens
    scene.camera = cam
    return cam


def add_point_light(scene, location, power, color=(1, 1, 1)):
    data = bpy.data.lights.new("lamp", "POINT")
    data.energy = power
    data.color = color
    data.shadow_soft_size = 0.0
    lamp = bpy.data.objects.new("lamp", data)
    scene.collection.objects.link(lamp)
    lamp.location = location
    return lamp



def render_rgba(scene, name):
    """Renders with the scene's engine and reads the image back, H x W x 4 (linear, via
    OpenEXR: the Render Result's pixels are not readable from Python). Rows bottom first."""
    scene.render.filepath = os.path.join(SCRATCH, name + ".exr")
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.view_settings.view_transform = "Standard"
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(scene.render.filepath)
    w, h = image.size
    return np.array(image.pixels[:], dtype=np.float32).reshape(h, w, 4)


def render_to_array(scene, name):
    """render_rgba's colour: H x W x 3, rows bottom first."""
    return render_rgba(scene, name)[:, :, :3]



def grey_plane_scene():
    """A diffuse plane of albedo 0.5 (Diffuse BSDF), 8 m across, in a black world, 48 x 48."""
    scene = empty_scene()
    bpy.ops.mesh.primitive_plane_add(size=8, location=(0, 0, 0))
    bpy.context.object.data.materials.append(diffuse("grey", (0.5, 0.5, 0.5)))
    scene.render.resolution_x = scene.render.resolution_y = 48
    scene.render.resolution_percentage = 100
    return scene



def check_same_mean_as_cycles(scene, name, bde_settings, cycles_bounces=None):
    """Renders with Cycles (CPU, 256 samples, no denoiser) and with BDE, and checks that
    the images' mean radiance agrees within 5%."""
    scene.render.engine = "CYCLES"
    scene.cycles.use_denoising = False
    scene.cycles.samples = 256
    scene.cycles.device = "CPU"
    if cycles_bounces is not None:
        scene.cycles.max_bounces = cycles_bounces
    cycles = render_to_array(scene, "cycles_" + name)
    scene.render.engine = "BDE"
    for key, value in bde_settings.items():
        setattr(scene.bde, key, value)
    bde = render_to_array(scene, "bde_" + name)
    mc, mb = cycles.mean(), bde.mean()
    check(abs(mb - mc) < 0.05 * mc, f"{name}: mean radiance: Cycles {mc:.5f}, BDE {mb:.5f} "
                                    f"({100 * (mb - mc) / mc:+.2f}%)")




def run_case(namespace):
    """Runs case_CASE of `namespace` (a test file's globals), then cleans up."""
    try:
        namespace["case_" + CASE]()
    finally:
        if os.environ.get("BDE_TEST_KEEP"):  # to look at the renders
            print(f"kept {SCRATCH}")
        else:
            shutil.rmtree(SCRATCH, ignore_errors=True)
    print(f"case {CASE}: passed")

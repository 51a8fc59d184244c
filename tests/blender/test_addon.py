# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The Blender add-on in headless Blender: meshes, materials, lights, the camera, Cycles'
units, progress and errors; one case per run (support.py says how; CTest runs every case,
tests/CMakeLists.txt). A failed check raises, and Blender exits 1.
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from support import (DATA, SCRATCH, TOOLS, add_camera, add_point_light, check,  # noqa: E402
                     check_same_mean_as_cycles, empty_scene, grey_plane_scene,
                     principled, render_to_array, run_case, use_tools)

from bde_blender import conversion, export, exr, sampling  # noqa: E402


def monkey_scene():
    """A green plane, a red monkey above it, a point light and a camera."""
    scene = empty_scene()
    bpy.ops.mesh.primitive_plane_add(size=4, location=(0, 0, 0))
    plane = bpy.context.object
    plane.data.materials.append(principled("green", (0.1, 0.6, 0.1)))
    bpy.ops.mesh.primitive_monkey_add(size=1.2, location=(0, 0, 1))
    monkey = bpy.context.object
    monkey.data.materials.append(principled("red", (0.7, 0.05, 0.05)))
    add_point_light(scene, (2, -3, 4), 800)
    add_camera(scene, (0, -5, 1.6), (0, 0, 1))
    scene.render.resolution_x, scene.render.resolution_y = 80, 60
    scene.render.resolution_percentage = 100
    scene.render.engine = "BDE"
    scene.bde.density = 4000
    return scene, plane, monkey


def case_render_monkey():
    scene, plane, monkey = monkey_scene()
    start = time.time()
    pixels = render_to_array(scene, "monkey")
    print(f"BDE render through Blender: {time.time() - start:.2f} s")
    check(pixels.shape == (60, 80, 3), f"the result has the scene's resolution: {pixels.shape}")
    check(pixels.max() > 0.05, f"the image is not blank (max {pixels.max():.3f})")
    lit = pixels[:, :, 0] > 0.02
    check(lit.mean() > 0.2, f"{lit.mean():.0%} of the pixels are lit")
    # The silhouette, unlit (each surfel its albedo, so shadow does not hide it), against
    # where Blender's own projection puts the monkey's vertices, through a shifted lens.
    scene.bde.illumination = "unlit"
    scene.camera.data.shift_x, scene.camera.data.shift_y = 0.08, -0.05
    pixels = render_to_array(scene, "monkey_unlit")
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = monkey.evaluated_get(depsgraph).to_mesh()
    cols, rows = [], []
    for v in mesh.vertices:
        p = world_to_camera_view(scene, scene.camera, monkey.matrix_world @ v.co)
        cols.append(min(79, int(p.x * 80)))
        rows.append(min(59, int(p.y * 60)))
    cols, rows = np.array(cols), np.array(rows)
    red = (pixels[:, :, 0] > 1.5 * pixels[:, :, 1]) & (pixels[:, :, 0] > 0.01)
    on_monkey = red[rows, cols].mean()
    check(on_monkey > 0.85, f"{on_monkey:.0%} of the monkey's projected vertices land on red pixels")
    inside = np.zeros_like(red)
    inside[max(0, rows.min() - 1):rows.max() + 2, max(0, cols.min() - 1):cols.max() + 2] = True
    outside = (red & ~inside).sum()
    check(outside <= 0.02 * red.sum(), f"red pixels outside the monkey's projected box: {outside}")


def case_export_matches():
    scene, plane, monkey = monkey_scene()
    folder = tempfile.mkdtemp(prefix="bde-export-", dir=SCRATCH)
    result = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)
    root = ET.parse(result.scene_xml).getroot()
    cam = root.find("camera").attrib
    position = np.array([float(cam[k]) for k in ("p_x", "p_y", "p_z")])
    check(np.allclose(position, scene.camera.location, atol=1e-5), f"camera position {position}")
    look = np.array([float(cam[k]) for k in ("d_x", "d_y", "d_z")]) - position
    target = np.subtract((0, 0, 1), scene.camera.location)
    check(np.allclose(look / np.linalg.norm(look), target / np.linalg.norm(target), atol=1e-5),
          "camera looks at the target")
    # Sensor fit AUTO, landscape: the sensor width spans the image width.
    data = scene.camera.data
    angle_x = math.degrees(2 * math.atan(data.sensor_width / (2 * data.lens)))
    angle_y = math.degrees(2 * math.atan(math.tan(math.radians(angle_x) / 2) * 60 / 80))
    check(abs(float(cam["angle_x"]) - angle_x) < 1e-4, f"angle_x {cam['angle_x']} = {angle_x:.5f}")
    check(abs(float(cam["angle_y"]) - angle_y) < 1e-4, f"angle_y {cam['angle_y']} = {angle_y:.5f}")
    check("shift_x" not in cam, "no lens shift written for an unshifted camera")
    data.shift_x, data.shift_y = 0.1, -0.05
    shifted = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)
    cam = ET.parse(shifted.scene_xml).getroot().find("camera").attrib
    check(abs(float(cam["shift_x"]) - 0.1) < 1e-6 and abs(float(cam["shift_y"]) + 0.05) < 1e-6,
          f"Blender's lens shift is the contract's: {cam['shift_x']} {cam['shift_y']}")
    data.shift_x = data.shift_y = 0
    render = root.find("render").attrib
    check((render["width"], render["height"]) == ("80", "60"), "resolution")
    lights = root.findall("light")
    check(len(lights) == 1, "one light")
    intensity = [float(v) for v in lights[0].attrib["intensity"].split()]
    check(np.allclose(intensity, 800 / (4 * math.pi)), f"point light 800 W = {intensity[0]:.4f} W/sr")
    objects = root.findall("object")
    check(len(objects) == 2, "one <object> per mesh and material")
    # Surfel counts against the density: the plane's 16 m^2, the monkey's world area.
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = export.world_triangles(monkey.evaluated_get(depsgraph), monkey.matrix_world)
    vertices, triangles = mesh.vertices, mesh.triangles
    monkey_area = sampling.triangle_areas(*(vertices[triangles[:, k]] for k in range(3))).sum()
    for obj, area in zip(objects, (16.0, monkey_area)):
        v = conversion.read_ply_vertices(obj.attrib["path"])
        expected = area * scene.bde.density
        check(abs(len(v) - expected) < 4 * math.sqrt(expected) + 2,
              f"{len(v)} surfels for {area:.3f} m^2 at {scene.bde.density}/m^2 ({expected:.0f})")
        n = np.column_stack([v["nx"], v["ny"], v["nz"]])
        check(np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-5), "unit normals")
    plane_normals = conversion.read_ply_vertices(objects[0].attrib["path"])
    check(np.allclose(plane_normals["nz"], 1), "the plane's normals are +z")
    # What BDE cannot take is said, once each: a sun, an object without a material.
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    scene.collection.objects.link(sun)
    bpy.ops.mesh.primitive_cube_add(size=0.2, location=(1.5, 1.5, 0.1))
    again = export.export_scene(bpy.context.evaluated_depsgraph_get(), tempfile.mkdtemp(dir=SCRATCH))
    check(any("light 'sun': sun lights are not supported" in w for w in again.warnings), "sun warned")
    check(sum("object 'Cube': no material" in w for w in again.warnings) == 1, "default material warned")
    check(again.objects == 3, "the cube is rendered with the default material")
    material = objects[1].find("material").attrib
    check(np.allclose([float(x) for x in material["diffuse"].split()], (0.7, 0.05, 0.05), atol=1e-6),
          "the monkey's diffuse is its base colour")
    check(abs(float(material["phong"]) - conversion.roughness_to_phong(0.5)) < 1e-3, "phong from roughness")


def case_cycles_units():
    """A diffuse plane under one point light: Cycles and BDE agree on the mean radiance."""
    scene = grey_plane_scene()
    add_point_light(scene, (0.3, -0.2, 1.2), 100)
    add_camera(scene, (0, 0, 3), (0, 0, 0), lens=50)
    # The closed form at the point under the light: L = 0.5 / pi * I / h^2.
    print(f"closed form under the light: {0.5 / math.pi * 100 / (4 * math.pi) / 1.44:.4f}")
    check_same_mean_as_cycles(scene, "point light", {"density": 20000})


def case_cycles_area_light():
    """An area light over a diffuse plane: Cycles and BDE (Monte Carlo with emitter
    sampling) agree on the mean radiance, so the area light's power converts right."""
    scene = grey_plane_scene()
    data = bpy.data.lights.new("panel", "AREA")
    data.energy, data.size = 60, 0.5
    lamp = bpy.data.objects.new("panel", data)
    scene.collection.objects.link(lamp)
    lamp.location = (0.2, 0.1, 1.0)  # an area light emits down its local -z
    # The camera under the panel, so that neither image shows the light itself.
    add_camera(scene, (0, 0, 0.8), (0, 0, 0), lens=35)
    # Direct light only in both: Cycles without bounces; in BDE the panel is emissive
    # surfels, whose light arrives by one bounce (max_depth 1; the plane under it sends
    # nothing further, since every bounce from it reaches the panel or leaves).
    check_same_mean_as_cycles(scene, "area light",
                              {"illumination": "montecarlo", "samples": 256, "max_depth": 1,
                               "sample_emitters": True, "density": 20000},
                              cycles_bounces=0)


def case_progress_and_cancel():
    """bde-render's progress reaches 1 through its phases, and a cancel ends it early
    without an image."""
    from bde_blender import tools
    scene, _, _ = monkey_scene()
    scene.bde.illumination, scene.bde.samples = "montecarlo", 64
    folder = tempfile.mkdtemp(prefix="bde-progress-", dir=SCRATCH)
    exported = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)
    command = [os.path.join(TOOLS, "bde-render"), exported.scene_xml, "-o", exported.image]
    seen, phases = [], []
    tools.run_with_progress(command, seen.append, lambda: False, phase_started=phases.append)
    check(seen and seen[-1] == 1.0 and seen == sorted(seen), f"progress {seen[:3]} ... {seen[-1:]}")
    # Each phase named once, in order: the status bar says what bde-render is doing. (The
    # export gives the mesh's surfels their radii, so bde-render estimates none.)
    check(phases == ["reading", "building the tree", "rendering"], f"phases {phases}")
    os.remove(exported.image)
    scene.bde.samples = 4096
    exported = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)
    start = time.time()
    result = tools.run_with_progress(command, lambda f: None, lambda: time.time() - start > 0.5)
    check(result is None and time.time() - start < 3, f"cancelled after {time.time() - start:.2f} s")
    check(not os.path.exists(exported.image), "no image after a cancel")


def case_import_cloud():
    empty_scene()
    path = os.path.join(DATA, "milk_color.pcd")
    check(bpy.ops.import_scene.bde_cloud(filepath=path) == {"FINISHED"}, "import finished")
    obj = bpy.context.scene.collection.objects.get("milk_color") or bpy.data.objects["milk_color"]
    mesh = obj.data
    check(len(mesh.vertices) == 13704, f"{len(mesh.vertices)} points")
    # The file's colours, read independently as BDE ASCII text.
    text = os.path.join(SCRATCH, "milk.bde")
    subprocess.run([os.path.join(TOOLS, "bde-convert"), path, text, "-q"], check=True)
    rows = [line.split() for line in open(text) if line[:1] not in ("#", "f", "p", "v", "o", "2")]
    rgb = np.array([[float(x) for x in r[3:6]] for r in rows[:100]])
    colors = np.empty(len(mesh.vertices) * 4, dtype=np.float32)
    mesh.color_attributes["Col"].data.foreach_get("color", colors)
    colors = colors.reshape(-1, 4)[:100, :3]
    check(np.allclose(colors, conversion.srgb_to_linear(rgb / 255), atol=1e-5),
          "the first 100 colours are the file's, in linear RGB")
    # A LAS file (tests/io/las_tool.py, an independent writer) imports with its points.
    las, table = os.path.join(SCRATCH, "scan.las"), os.path.join(SCRATCH, "scan.txt")
    las_tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "io", "las_tool.py")
    subprocess.run([sys.executable, las_tool, "write", las, table, "--format", "3", "--version",
                    "1.2", "--points", "40", "--offset", "0", "0", "0"], check=True)
    check(bpy.ops.import_scene.bde_cloud(filepath=las) == {"FINISHED"}, "LAS import finished")
    scan = bpy.data.objects["scan"].data
    expected = np.array([[float(v) for v in line.split()[:3]] for line in open(table).readlines()[1:]])
    got = np.array([v.co[:] for v in scan.vertices])
    check(got.shape == expected.shape and np.allclose(got, expected, rtol=0, atol=1e-3),
          "the LAS file's coordinates")
    # The file's normals as segments, one per point.
    normals = os.path.join(SCRATCH, "bunny_normals.ply")
    subprocess.run([os.path.join(TOOLS, "bde-normals"), os.path.join(DATA, "bun_zipper_res3.ply"),
                    normals, "-q"], check=True)
    check(bpy.ops.object.bde_show_normals(filepath=normals) == {"FINISHED"}, "show normals finished")
    segments = bpy.data.objects["bunny_normals normals"].data
    v = conversion.read_ply_vertices(normals)
    finite = np.isfinite(v["nx"]).sum()
    check(len(segments.edges) == finite == 1889, f"{len(segments.edges)} segments for {finite} normals")
    # As spheres through Geometry Nodes: every point gets one.
    check(bpy.ops.import_scene.bde_cloud(filepath=path, as_spheres=True) == {"FINISHED"}, "spheres")
    spheres = [o for o in bpy.data.objects if o.modifiers.get("BDE spheres")][0]
    evaluated = spheres.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh()
    check(len(evaluated.vertices) >= 13704 * 20, f"{len(evaluated.vertices)} sphere vertices")


def case_exr_passes_in_compositor():
    """bde-render's OpenEXR passes open in Blender's compositor: the Image node shows the
    depth, albedo, normal and sample-count passes beside the combined image."""
    work = tempfile.mkdtemp(prefix="bde-blender-test-")
    scene_path, out = os.path.join(work, "plane.xml"), os.path.join(work, "plane.exr")
    cloud = os.path.join(work, "plane.xyz")
    with open(cloud, "w") as f:
        for i in range(-20, 21):
            for j in range(-20, 21):
                f.write(f"{i * 0.05} {j * 0.05} 0 0 0 1\n")
    with open(scene_path, "w") as f:
        f.write('<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" '
                'up_y="1" up_z="0" angle_y="60"/><render width="16" height="12" '
                'illumination="unlit" passes="albedo normal depth samples"/>'
                f'<data d_path="{cloud}"/><material diffuse="0.25 0.5 0.75"/></scene>')
    subprocess.run([os.path.join(TOOLS, "bde-render"), scene_path, "-o", out, "-q"], check=True)
    image = bpy.data.images.load(out)
    scene = bpy.context.scene
    scene.use_nodes = True
    node = scene.node_tree.nodes.new("CompositorNodeImage")
    node.image = image
    outputs = [o.name for o in node.outputs]
    for name in ("Combined", "Depth", "albedo", "normal", "samples"):
        check(name in outputs, f"the Image node's outputs {outputs} lack {name}")
    shutil.rmtree(work)


def case_denoise_and_adaptive():
    """The panel's denoise and adaptive settings reach bde-render: the scene file carries
    them, the denoised image of a plane under an area light is closer to a long render
    than the noisy one, and adaptive sampling with a loose threshold keeps the light."""
    scene = grey_plane_scene()
    data = bpy.data.lights.new("panel", "AREA")
    data.energy, data.size = 60, 0.5
    lamp = bpy.data.objects.new("panel", data)
    scene.collection.objects.link(lamp)
    lamp.location = (0.2, 0.1, 1.0)
    add_camera(scene, (0, 0, 0.8), (0, 0, 0), lens=35)
    scene.render.engine = "BDE"
    s = scene.bde
    s.illumination, s.samples, s.max_depth, s.sample_emitters = "montecarlo", 8, 1, True
    s.density = 4000
    s.denoise, s.adaptive, s.noise_threshold, s.min_samples = True, True, 0.25, 4
    folder = tempfile.mkdtemp(prefix="bde-denoise-", dir=SCRATCH)
    exported = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)
    render = ET.parse(exported.scene_xml).getroot().find("render").attrib
    check((render["denoise"], render["adaptive"], render["noise_threshold"], render["min_samples"])
          == ("true", "true", "0.25", "4"), f"exported {render}")
    s.adaptive = False
    denoised = render_to_array(scene, "denoised")
    s.denoise = False
    noisy = render_to_array(scene, "noisy")
    s.samples = 256  # the same seed: the seed also places the surfels on the mesh
    reference = render_to_array(scene, "reference")
    rms = lambda img: float(np.sqrt(np.mean((img - reference) ** 2)))
    check(rms(denoised) < 0.5 * rms(noisy), f"rms error: denoised {rms(denoised):.4f}, noisy {rms(noisy):.4f}")
    s.samples, s.adaptive = 8, True
    adaptive = render_to_array(scene, "adaptive")
    check(abs(adaptive.mean() - reference.mean()) < 0.03 * reference.mean(),
          f"adaptive mean {adaptive.mean():.4f} against {reference.mean():.4f}")
    print(f"rms error: denoised {rms(denoised):.4f}, noisy {rms(noisy):.4f}; adaptive mean "
          f"{adaptive.mean():.4f}, reference {reference.mean():.4f}")


def render_multilayer(scene, name):
    """Renders with the scene's engine into a multilayer OpenEXR, read back whole (every
    pass of the render layer, rows top first) with the add-on's reader."""
    scene.render.filepath = os.path.join(SCRATCH, name + ".exr")
    scene.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.exr_codec = "ZIP"
    bpy.ops.render.render(write_still=True)
    return exr.read_exr(scene.render.filepath).channels


def case_passes_and_region():
    """Depth, Normal and Albedo reach Blender's render layer as Cycles' Depth, Normal and
    Diffuse Color passes of the same scene have them; a render region renders that region
    alone, pixel for pixel the whole render's; the engine keeps Blender's shader nodes."""
    from bde_blender import engine
    check(engine.BDERenderEngine.bl_use_shading_nodes_custom is False,
          "BDE reads Blender's shader nodes: the Shader Editor stays")
    check("BDE" in bpy.types.EEVEE_MATERIAL_PT_surface.COMPAT_ENGINES, "the material's Surface panel shows")
    scene, plane, monkey = monkey_scene()
    layer = scene.view_layers[0]
    layer.use_pass_z = layer.use_pass_normal = layer.use_pass_diffuse_color = True
    scene.render.engine = "CYCLES"
    scene.cycles.samples, scene.cycles.use_denoising, scene.cycles.device = 16, False, "CPU"
    cycles = render_multilayer(scene, "cycles_passes")
    scene.render.engine = "BDE"
    s = scene.bde
    s.pass_depth = s.pass_normal = s.pass_albedo = True
    bde = render_multilayer(scene, "bde_passes")
    # Compared where both see the plane or the monkey away from edges (same depth to 2%).
    both = (cycles["ViewLayer.Depth.Z"] < 1e9) & (bde["ViewLayer.Depth.Z"] < 1e9)
    ratio = bde["ViewLayer.Depth.Z"][both] / cycles["ViewLayer.Depth.Z"][both]
    agree = np.abs(ratio - 1) < 0.02
    check(both.sum() > 1500 and agree.mean() > 0.95,
          f"Depth: {agree.mean():.1%} of {both.sum()} pixels within 2% of Cycles' (median {np.median(ratio):.4f})")
    normal = lambda c: np.dstack([c[f"ViewLayer.Normal.{k}"] for k in "XYZ"])[both][agree]  # noqa: E731
    cosines = (normal(bde) * normal(cycles)).sum(axis=1)
    check(np.median(cosines) > 0.99, f"Normal: median cos {np.median(cosines):.4f} against Cycles'")
    albedo = np.dstack([bde[f"ViewLayer.Albedo.{k}"] for k in "RGB"])[both][agree]
    diffuse_color = np.dstack([cycles[f"ViewLayer.DiffCol.{k}"] for k in "RGB"])[both][agree]
    check(np.allclose(np.median(albedo, axis=0), np.median(diffuse_color, axis=0), atol=0.01),
          f"Albedo {np.median(albedo, axis=0)} is Cycles' Diffuse Color {np.median(diffuse_color, axis=0)}")

    whole = render_to_array(scene, "whole")
    r = scene.render
    r.use_border, r.use_crop_to_border = True, False
    r.border_min_x, r.border_max_x, r.border_min_y, r.border_max_y = 0.25, 0.75, 0.2, 0.6
    region = render_to_array(scene, "region")
    rows, cols = slice(12, 36), slice(20, 60)  # bottom first: y 0.2-0.6 of 60, x 0.25-0.75 of 80
    check(np.array_equal(region[rows, cols], whole[rows, cols]),
          "the region's pixels are the whole render's, bit for bit")
    outside = region.copy()
    outside[rows, cols] = 0
    check(not outside.any() and region[rows, cols].any(), "nothing rendered outside the region")
    r.use_crop_to_border = True
    cropped = render_to_array(scene, "cropped")
    check(cropped.shape == (24, 40, 3) and np.array_equal(cropped, whole[rows, cols]),
          f"cropped to the region: {cropped.shape}")


def case_missing_tools():
    scene, _, _ = monkey_scene()
    use_tools(tempfile.mkdtemp(prefix="no-tools-", dir=SCRATCH))
    try:
        bpy.ops.render.render()
        raise AssertionError("the render should have reported an error")
    except RuntimeError as e:
        check("bde-render not found in the BDE tools folder" in str(e), f"report: {e}")
    try:
        bpy.ops.import_scene.bde_cloud(filepath=os.path.join(DATA, "bunny.pcd"))
        raise AssertionError("the import should have reported an error")
    except RuntimeError as e:
        check("bde-convert not found in the BDE tools folder" in str(e), f"report: {e}")


def case_bad_scene_reports():
    """A failing bde-render (here: a scene without faces) is a one-line report."""
    scene = empty_scene()
    add_camera(scene, (0, -5, 1), (0, 0, 0))
    scene.render.engine = "BDE"
    try:
        bpy.ops.render.render()
        raise AssertionError("expected a report")
    except RuntimeError as e:
        check("nothing to render" in str(e), f"report: {e}")


run_case(globals())
# Blender's exit code counts every error report, the expected ones of these cases too; the
# outcome is this script's (an exception exits 1 through --python-exit-code).
sys.exit(0)

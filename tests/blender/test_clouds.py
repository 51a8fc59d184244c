# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Point clouds rendered from Blender, and meshes without holes: one case per run
(support.py says how; CTest runs every case, tests/CMakeLists.txt).

- a scan imported with the add-on's own importer, then F12: its projected pixels are
  covered and lit, its normals estimated by BDE with a note;
- a cloud of two colours shows both where they project; its material's base colour
  multiplies them, or an Attribute node makes them the albedo alone;
- a Geometry Nodes Mesh to Points cloud renders, with Geometry Nodes' radii;
- clouds and meshes together; an empty object is one warning;
- a finely tessellated smooth mesh against Cycles, direct light only: no holes.
"""

import math
import os
import sys
import xml.etree.ElementTree as ET

import bpy
import numpy as np
from bpy_extras.object_utils import world_to_camera_view

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from support import (DATA, SCRATCH, add_camera, add_point_light, check, diffuse,  # noqa: E402
                     empty_scene, principled, render_rgba, render_to_array, run_case)

from bde_blender import conversion, export  # noqa: E402


def bde_scene(width=96, height=72):
    scene = empty_scene()
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.engine = "BDE"
    return scene


def projected_pixels(scene, points):
    """The (row, column) of each world point in the rendered image (rows bottom first, as
    render_to_array returns them), and whether it is inside the frame."""
    w, h = scene.render.resolution_x, scene.render.resolution_y
    cam = scene.camera
    p = np.array([world_to_camera_view(scene, cam, v)[:] for v in points])
    inside = (p[:, 0] >= 0) & (p[:, 0] < 1) & (p[:, 1] >= 0) & (p[:, 1] < 1) & (p[:, 2] > 0)
    cols = np.clip((p[:, 0] * w).astype(int), 0, w - 1)
    rows = np.clip((p[:, 1] * h).astype(int), 0, h - 1)
    return rows, cols, inside


def export_now(scene):
    folder = os.path.join(SCRATCH, f"export{len(os.listdir(SCRATCH))}")
    os.makedirs(folder)
    return export.export_scene(bpy.context.evaluated_depsgraph_get(), folder)


def sample_points(obj, every):
    from mathutils import Vector
    mesh = obj.data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return [obj.matrix_world @ Vector(v) for v in co.reshape(-1, 3)[::every]]


def case_scan_import_f12():
    """The flow a new user tries: File > Import > BDE point cloud, a camera, a light, F12."""
    scene = bde_scene()
    path = os.path.join(DATA, "bun_zipper.ply")  # 35,947 points, no normals
    check(bpy.ops.import_scene.bde_cloud(filepath=path) == {"FINISHED"}, "import finished")
    bunny = bpy.data.objects["bun_zipper"]
    bunny.rotation_euler = (math.pi / 2, 0, 0)  # the scan is y up
    bpy.context.view_layer.update()
    add_camera(scene, (0, -0.45, 0.11), (-0.02, 0, 0.1), lens=50)
    add_point_light(scene, (0.05, -0.5, 0.2), 8)  # beside the camera: all it sees is lit
    exported = export_now(scene)
    check(exported.objects == 1 and exported.surfels == 35947, f"{exported.surfels} surfels")
    check(any("normals estimated by BDE (k = 16, oriented towards the camera)" in n
              for n in exported.notes), f"a note says the normals are estimated: {exported.notes}")
    # The estimate is bde-normals' own: the file the scene points at has unit normals.
    path = ET.parse(exported.scene_xml).getroot().find("object").attrib["path"]
    v = conversion.read_ply_vertices(path)
    n = np.column_stack([v["nx"], v["ny"], v["nz"]])
    check(np.isfinite(n).all(axis=1).mean() > 0.99, "estimated normals")
    pixels = render_to_array(scene, "bunny_f12")
    rows, cols, inside = projected_pixels(scene, sample_points(bunny, 1))
    check(inside.mean() > 0.99, f"{inside.mean():.0%} of the bunny is in the frame")
    footprint = np.zeros(pixels.shape[:2], bool)
    footprint[rows[inside], cols[inside]] = True
    lit = pixels.mean(axis=2) > 0.01
    interior = erode(footprint)
    covered = lit[interior].mean()
    check(interior.sum() > 500 and covered > 0.99,
          f"{covered:.2%} of the {interior.sum()} pixels inside the bunny's projection are lit")
    near = ~erode(~footprint, 2)  # the footprint and two pixels around it
    check(not lit[~near].any(), "nothing lit outside the bunny's projection")


def erode(mask, steps=1):
    """`mask` less its pixels within `steps` (chessboard distance) of one outside it."""
    out = mask.copy()
    for dy in range(-steps, steps + 1):
        for dx in range(-steps, steps + 1):
            shifted = np.zeros_like(mask)
            h, w = mask.shape
            shifted[max(dy, 0):h + min(dy, 0), max(dx, 0):w + min(dx, 0)] = \
                mask[max(-dy, 0):h + min(-dy, 0), max(-dx, 0):w + min(-dx, 0)]
            out &= shifted
    return out


def case_estimate_progress_and_cancel():
    """Estimating a cloud's normals during the export reports its progress and stops at
    Esc: bde-normals ends, no normals file is left, the export raises Cancelled."""
    scene = bde_scene()
    add_camera(scene, (0, 0, 3), (0, 0, 0))
    rng = np.random.default_rng(2)
    co = np.column_stack([rng.random((1_000_000, 2)) * 2 - 1, np.zeros(1_000_000)])
    mesh = bpy.data.meshes.new("flat")
    mesh.vertices.add(len(co))
    mesh.vertices.foreach_set("co", co.astype(np.float32).ravel())
    scene.collection.objects.link(bpy.data.objects.new("flat", mesh))
    seen, said = [], []
    folder = os.path.join(SCRATCH, "cancelled")
    os.makedirs(folder)
    feedback = export.Feedback(status=said.append, progress=seen.append,
                               cancelled=lambda: any(0 < f < 1 for f in seen))
    try:
        export.export_scene(bpy.context.evaluated_depsgraph_get(), folder, feedback=feedback)
        raise AssertionError("expected the export to be cancelled")
    except export.Cancelled:
        pass
    check(any("estimating the normals of 'flat' (1000000 points)" in t for t in said), f"status {said}")
    check(seen[0] == 0.0 and all(0 <= f < 1 for f in seen), f"progress {seen[:3]} ... {seen[-1:]}")
    check(not [f for f in os.listdir(folder) if "normals" in f], f"no normals file: {os.listdir(folder)}")
    # Not cancelled, the same export finishes with its normals.
    seen.clear()
    feedback.cancelled = lambda: False
    done = export.export_scene(bpy.context.evaluated_depsgraph_get(), folder, feedback=feedback)
    check(done.surfels == 1_000_000 and seen[-1] == 1.0, f"{done.surfels} surfels, progress to {seen[-1]}")


def two_colour_cloud(name, material=None, attribute_name="Col", kind="FLOAT_COLOR"):
    """A 1 m square of 120 x 120 points at z = 0 facing +z: red for x < 0, blue for x > 0
    (a colour attribute of `kind`, linear values), normals in bde_normal."""
    xs = (np.arange(120) + 0.5) / 120 - 0.5
    x, y = (g.ravel() for g in np.meshgrid(xs, xs))
    co = np.column_stack([x, y, np.zeros_like(x)]).astype(np.float32)
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(co))
    mesh.vertices.foreach_set("co", co.ravel())
    rgba = np.where((x < 0)[:, None], [[0.8, 0.05, 0.05, 1]], [[0.05, 0.1, 0.8, 1]])
    colors = mesh.color_attributes.new(attribute_name, kind, "POINT")
    colors.data.foreach_set("color", rgba.astype(np.float32).ravel())
    normals = mesh.attributes.new("bde_normal", "FLOAT_VECTOR", "POINT")
    normals.data.foreach_set("vector", np.tile([0, 0, 1.0], len(co)).astype(np.float32))
    if material is not None:
        mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def left_right(pixels):
    """Mean colour of the image's left and right thirds (the cloud's two halves)."""
    w = pixels.shape[1]
    return pixels[:, : w // 3].reshape(-1, 3).mean(0), pixels[:, -w // 3:].reshape(-1, 3).mean(0)


def case_two_colours():
    """Both colours where they project, unlit: the colour attribute is the albedo (8-bit
    sRGB on the way, so within 1%); a material's base colour multiplies it; an Attribute
    node feeding Base Color makes the colours the albedo alone."""
    scene = bde_scene(60, 60)
    scene.bde.illumination = "unlit"
    add_camera(scene, (0, 0, 1.2), (0, 0, 0), lens=50)
    obj = two_colour_cloud("two colours")
    exported = export_now(scene)
    check(not exported.notes, f"normals read from bde_normal: no estimate ({exported.notes})")
    material = ET.parse(exported.scene_xml).getroot().find("object/material").attrib
    check("diffuse" not in material, f"the point colours are the albedo: {material}")
    left, right = left_right(render_to_array(scene, "two_colours"))
    check(np.allclose(left, (0.8, 0.05, 0.05), rtol=0.01, atol=0.002), f"left is red: {left}")
    check(np.allclose(right, (0.05, 0.1, 0.8), rtol=0.01, atol=0.002), f"right is blue: {right}")

    obj.data.materials.append(principled("half", (0.5, 1.0, 0.25)))
    left, right = left_right(render_to_array(scene, "two_colours_tinted"))
    check(np.allclose(left, (0.4, 0.05, 0.0125), rtol=0.02, atol=0.002),
          f"the base colour multiplies the colours: left {left}")
    check(np.allclose(right, (0.025, 0.1, 0.2), rtol=0.02, atol=0.002), f"right {right}")

    m = obj.data.materials[0]
    attribute = m.node_tree.nodes.new("ShaderNodeAttribute")
    attribute.attribute_name = "Col"
    m.node_tree.links.new(attribute.outputs["Color"],
                          m.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    exported = export_now(scene)
    check(not any("driven by a node link" in w for w in exported.warnings),
          f"an Attribute node is read, not warned about: {exported.warnings}")
    left, right = left_right(render_to_array(scene, "two_colours_attribute"))
    check(np.allclose(left, (0.8, 0.05, 0.05), rtol=0.01, atol=0.002), f"Attribute node: left {left}")
    check(np.allclose(right, (0.05, 0.1, 0.8), rtol=0.01, atol=0.002), f"right {right}")

    # Byte colours (Blender keeps them as sRGB bytes, and gives them back scene-linear).
    bpy.data.objects.remove(obj)
    two_colour_cloud("bytes", kind="BYTE_COLOR")
    left, right = left_right(render_to_array(scene, "two_colours_bytes"))
    check(np.allclose(left, (0.8, 0.05, 0.05), rtol=0.01, atol=0.002), f"byte colours: left {left}")
    check(np.allclose(right, (0.05, 0.1, 0.8), rtol=0.01, atol=0.002), f"right {right}")


def case_mesh_colour_attribute():
    """A mesh whose material takes Base Color from an Attribute node shows the attribute's
    colours, as Cycles does, on the corner domain (a byte attribute) and the point
    domain (float); without the node, the material's own colour."""
    scene = bde_scene(60, 60)
    scene.bde.illumination = "unlit"
    add_camera(scene, (0, 0, 1.2), (0, 0, 0), lens=50)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=40, y_subdivisions=40, size=1)
    plane = bpy.context.object
    mesh = plane.data
    material = principled("painted", (0.2, 0.9, 0.2))
    mesh.materials.append(material)
    nodes = material.node_tree.nodes
    attribute = nodes.new("ShaderNodeAttribute")
    attribute.attribute_name = "paint"
    red, blue = (0.8, 0.05, 0.05, 1), (0.05, 0.1, 0.8, 1)
    for domain, kind in (("CORNER", "BYTE_COLOR"), ("POINT", "FLOAT_COLOR")):
        if mesh.color_attributes.get("paint"):
            mesh.color_attributes.remove(mesh.color_attributes["paint"])
        paint = mesh.color_attributes.new("paint", kind, domain)
        if domain == "CORNER":
            loops = np.empty(len(mesh.loops), dtype=np.int32)
            mesh.loops.foreach_get("vertex_index", loops)
            where = loops
        else:
            where = np.arange(len(mesh.vertices))
        co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
        mesh.vertices.foreach_get("co", co)
        x = co.reshape(-1, 3)[where, 0]
        rgba = np.where((x < 0)[:, None], [red], [blue]).astype(np.float32)
        paint.data.foreach_set("color", rgba.ravel())
        material.node_tree.links.new(attribute.outputs["Color"],
                                     nodes["Principled BSDF"].inputs["Base Color"])
        left, right = left_right(render_to_array(scene, f"paint_{domain}"))
        check(np.allclose(left, red[:3], rtol=0.02, atol=0.003), f"{domain}: left is red {left}")
        check(np.allclose(right, blue[:3], rtol=0.02, atol=0.003), f"{domain}: right is blue {right}")
    for link in list(material.node_tree.links):
        if link.from_node == attribute:
            material.node_tree.links.remove(link)
    left, right = left_right(render_to_array(scene, "paint_unlinked"))
    check(np.allclose(left, (0.2, 0.9, 0.2), atol=0.003) and np.allclose(right, (0.2, 0.9, 0.2), atol=0.003),
          f"without the Attribute node, the base colour: {left} {right}")


def case_geometry_nodes_points():
    """Mesh to Points on an icosphere: a POINTCLOUD instance, each point a surfel of
    Geometry Nodes' radius (scaled with the object), lit by the light."""
    scene = bde_scene()
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=4, radius=1.0)
    ico = bpy.context.object
    ico.scale = (2, 2, 2)
    tree = bpy.data.node_groups.new("to points", "GeometryNodeTree")
    tree.inputs.new("NodeSocketGeometry", "Geometry")
    tree.outputs.new("NodeSocketGeometry", "Geometry")
    group_in, group_out = tree.nodes.new("NodeGroupInput"), tree.nodes.new("NodeGroupOutput")
    to_points = tree.nodes.new("GeometryNodeMeshToPoints")
    to_points.inputs["Radius"].default_value = 0.04
    tree.links.new(group_in.outputs["Geometry"], to_points.inputs["Mesh"])
    tree.links.new(to_points.outputs["Points"], group_out.inputs["Geometry"])
    ico.modifiers.new("points", "NODES").node_group = tree
    add_camera(scene, (0, -7, 0), (0, 0, 0), lens=50)
    add_point_light(scene, (0, -6, 3), 3000)
    exported = export_now(scene)
    vertices = len(ico.data.vertices)
    check(exported.objects == 1 and exported.surfels == vertices,
          f"{exported.surfels} surfels for {vertices} points")
    check(not any("skipped" in w for w in exported.warnings),
          f"the empty mesh beside the points is not an empty object: {exported.warnings}")
    path = ET.parse(exported.scene_xml).getroot().find("object").attrib["path"]
    radii = conversion.read_ply_vertices(path)["radius"]
    check(np.allclose(radii, 0.08), f"Geometry Nodes' radius x the scale: {radii[:3]}")
    pixels = render_to_array(scene, "gn_points")
    points = sample_points(ico, 1)
    rows, cols, inside = projected_pixels(scene, points)
    # The points whose disc faces the camera (within 60 degrees): their pixel sees them.
    p = np.array([v[:] for v in points])
    to_camera = np.array(scene.camera.location) - p
    facing = (p * to_camera).sum(1) / (np.linalg.norm(p, axis=1) * np.linalg.norm(to_camera, axis=1)) > 0.5
    lit = (pixels.mean(axis=2)[rows, cols] > 0.01)[inside & facing].mean()
    check(lit > 0.97, f"{lit:.1%} of the {(inside & facing).sum()} points facing the camera land "
          "on lit pixels")


def case_clouds_and_meshes():
    """A mesh plane and a cloud above it render together; an empty mesh and an edges-only
    one are a warning each; a scene of only those says there is nothing to render."""
    scene = bde_scene(64, 64)
    bpy.ops.mesh.primitive_plane_add(size=4, location=(0, 0, -0.5))
    bpy.context.object.data.materials.append(principled("green", (0.1, 0.6, 0.1)))
    cloud = two_colour_cloud("cloud")
    empty = bpy.data.objects.new("empty mesh", bpy.data.meshes.new("empty mesh"))
    scene.collection.objects.link(empty)
    wire = bpy.data.meshes.new("wire")
    wire.from_pydata([(0, 0, 0), (1, 0, 0)], [(0, 1)], [])
    scene.collection.objects.link(bpy.data.objects.new("wire", wire))
    add_camera(scene, (0, 0, 3), (0, 0, 0), lens=35)
    scene.bde.illumination = "unlit"
    exported = export_now(scene)
    check(exported.objects == 2, f"two objects: {exported.objects}")
    for name in ("empty mesh", "wire"):
        said = [w for w in exported.warnings if f"'{name}'" in w]
        check(len(said) == 1 and "skipped" in said[0], f"{name}: {said}")
    pixels = render_to_array(scene, "together")
    centre, corner = pixels[32, 32], pixels[3, 3]
    check(corner[1] > 2 * corner[0] and corner[1] > 0.3, f"the plane shows at the corner: {corner}")
    check(max(centre[0], centre[2]) > 2 * centre[1], f"the cloud shows at the centre: {centre}")
    for obj in list(bpy.data.objects):
        if obj.name not in ("empty mesh", "wire", "camera"):
            bpy.data.objects.remove(obj)
    del cloud
    try:
        export_now(scene)
        raise AssertionError("expected nothing to render")
    except ValueError as e:
        check(str(e) == "nothing to render: the scene has no mesh with faces and no point "
              "cloud", f"said: {e}")


def coverage_against_cycles(scene, name):
    """Renders `scene` with Cycles (direct light only, transparent film for the silhouette)
    and BDE (hard shadows, default density). Returns, over the pixels inside Cycles'
    silhouette, two pixels from its rim, and lit in Cycles: the share where BDE is darker
    than half of Cycles, and BDE's mean over Cycles' (holes show the dark inside)."""
    scene.render.engine = "CYCLES"
    scene.cycles.use_denoising = False
    scene.cycles.samples = 64
    scene.cycles.device = "CPU"
    scene.cycles.max_bounces = 0
    # Both images box-filtered over the pixel: Cycles' filter 1 pixel wide, BDE's 2 x 2
    # supersampling (anti-aliasing), so that a shadow's or silhouette's edge is the same
    # partly lit pixel in both, not a blur in one and a step in the other.
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 1.0
    scene.bde.antialias = True
    scene.render.film_transparent = True
    cycles = render_rgba(scene, f"cycles_{name}")
    scene.render.film_transparent = False
    scene.render.engine = "BDE"
    bde = render_to_array(scene, f"bde_{name}").mean(axis=2)
    inside = erode(cycles[:, :, 3] > 0.999, 2)
    reference = cycles[:, :, :3].mean(axis=2)
    lit = inside & (reference > 0.05 * np.percentile(reference[inside], 99))
    dark = lit & (bde < 0.5 * reference)
    print(f"{name}: {lit.sum()} lit pixels inside the silhouette, {dark.sum()} where BDE is "
          f"darker than half of Cycles ({dark.sum() / lit.sum():.3%}); means inside: Cycles "
          f"{reference[lit].mean():.4f}, BDE {bde[lit].mean():.4f}")
    return dark.sum() / lit.sum(), bde[lit].mean() / reference[lit].mean()


def case_fine_mesh_no_holes():
    """Finely tessellated smooth meshes (a sphere of 327,680 faces, a torus of 131,072,
    most faces smaller than a surfel's share of the area at the default density) against
    Cycles: under 0.1% of the lit pixels inside the silhouette are darker than half of
    Cycles' (measured: none; the independent per-triangle draw this sampling replaced left
    0.47% dark and the mean 2.8% low). The Stanford bunny's 69,451 faces, a scan with thin
    ears and creases: its mean within 0.5% of Cycles' (measured -0.07%; the old draw
    -1.6%), and under 0.5% of its pixels dark (measured 0.36%, at the ears' rims and in
    the creases, where shadow rays at grazing angles meet the shingled discs: a limit of
    discs, not a hole)."""
    scene = bde_scene(160, 120)
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=7, radius=0.5, location=(-0.6, 0, 0.5))
    bpy.ops.object.shade_smooth()
    bpy.context.object.data.materials.append(diffuse("grey", (0.6, 0.6, 0.6)))
    bpy.ops.mesh.primitive_torus_add(major_segments=256, minor_segments=256, major_radius=0.4,
                                     minor_radius=0.15, location=(0.55, 0, 0.45),
                                     rotation=(1.2, 0, 0.3))
    bpy.ops.object.shade_smooth()
    bpy.context.object.data.materials.append(diffuse("white", (0.8, 0.8, 0.8)))
    add_camera(scene, (0, -3.2, 0.6), (0, 0, 0.45), lens=50)
    add_point_light(scene, (-1.5, -3, 2.5), 1500)
    share, mean = coverage_against_cycles(scene, "smooth")
    check(share < 0.001, f"smooth meshes: {share:.3%} of the lit pixels dark (under 0.1%)")
    check(abs(mean - 1) < 0.005, f"smooth meshes: BDE's mean {mean - 1:+.2%} from Cycles'")

    for obj in [o for o in bpy.data.objects if o.type == "MESH"]:
        bpy.data.objects.remove(obj)
    bpy.ops.import_mesh.ply(filepath=os.path.join(DATA, "bun_zipper.ply"))
    bunny = bpy.context.selected_objects[0]
    bpy.ops.object.shade_smooth()
    bunny.data.materials.append(diffuse("white", (0.8, 0.8, 0.8)))
    bunny.scale = (8, 8, 8)
    bunny.rotation_euler = (math.pi / 2, 0, 0)
    bunny.location = (0.1, 0, -0.25)
    share, mean = coverage_against_cycles(scene, "bunny")
    check(abs(mean - 1) < 0.005, f"the bunny: BDE's mean {mean - 1:+.2%} from Cycles'")
    check(share < 0.005, f"the bunny: {share:.3%} of the lit pixels dark (under 0.5%)")


run_case(globals())
sys.exit(0)

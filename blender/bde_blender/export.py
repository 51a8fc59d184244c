# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The evaluated Blender scene as a BDE scene: surfel clouds (PLY) and the scene XML.

Meshes are sampled area-uniformly at the scene's density (conversion.sample_triangles),
one <object> per mesh and material slot; Principled, Diffuse and Emission shaders become
the contract's materials; point lights become <light>s and area lights emissive surfels;
the camera, resolution and world colour follow Blender's. Arrays come through foreach_get
into numpy: no Python loop per vertex or face.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import bpy
import numpy as np

from . import conversion as cv


@dataclass
class ExportResult:
    scene_xml: str
    image: str
    width: int
    height: int
    surfels: int = 0
    objects: int = 0
    warnings: list = field(default_factory=list)


# ---- materials

def _input_value(node, name, warnings, material_name):
    socket = node.inputs.get(name)
    if socket is None:
        return None
    if socket.is_linked:
        warnings.append(f"material '{material_name}': '{name}' is driven by a node link; "
                        "BDE uses its own value")
    return socket.default_value


def _surface_node(material):
    if not material.use_nodes or material.node_tree is None:
        return None
    outputs = [n for n in material.node_tree.nodes if n.type == "OUTPUT_MATERIAL"]
    active = [n for n in outputs if n.is_active_output] or outputs
    if not active or not active[0].inputs["Surface"].is_linked:
        return None
    return active[0].inputs["Surface"].links[0].from_node


def contract_material(material, warnings: list) -> cv.ContractMaterial | None:
    """The contract's material of a Blender material, or None when BDE cannot read it."""
    if material is None:
        return None
    node = _surface_node(material)
    name = material.name
    if node is None:
        if material.use_nodes:
            return None
        return cv.ContractMaterial(diffuse=tuple(material.diffuse_color[:3]))
    if node.type == "BSDF_PRINCIPLED":
        v = lambda n: _input_value(node, n, warnings, name)  # noqa: E731
        return cv.principled_material(v("Base Color"), v("Metallic"), v("Specular"),
                                      v("Roughness"), v("Emission"), v("Emission Strength"))
    if node.type == "BSDF_DIFFUSE":
        return cv.ContractMaterial(diffuse=tuple(_input_value(node, "Color", warnings, name)[:3]))
    if node.type == "EMISSION":
        color = _input_value(node, "Color", warnings, name)
        strength = _input_value(node, "Strength", warnings, name)
        return cv.ContractMaterial(diffuse=(0.0, 0.0, 0.0),
                                   emission=tuple(c * strength for c in color[:3]))
    return None


# ---- meshes

def _array(collection, attribute, count, width, dtype):
    out = np.empty(count * width, dtype=dtype)
    collection.foreach_get(attribute, out)
    return out.reshape(count, width) if width > 1 else out


def world_triangles(obj, matrix):
    """The evaluated mesh of `obj` in world space: vertices (V x 3), triangles (T x 3
    vertex indices), their corners' split normals (T x 3 x 3, as Blender shades) and
    material slot indices (T). float32, as the surfel files store them."""
    mesh = obj.to_mesh()
    try:
        mesh.calc_loop_triangles()
        mesh.calc_normals_split()
        nt, nv = len(mesh.loop_triangles), len(mesh.vertices)
        co = _array(mesh.vertices, "co", nv, 3, np.float32)
        tri = _array(mesh.loop_triangles, "vertices", nt, 3, np.int32)
        split = _array(mesh.loop_triangles, "split_normals", nt, 9, np.float32).reshape(nt, 3, 3)
        slots = _array(mesh.loop_triangles, "material_index", nt, 1, np.int32)
    finally:
        obj.to_mesh_clear()
    m = np.array(matrix, dtype=np.float64)
    world = (co @ m[:3, :3].T.astype(np.float32)) + m[:3, 3].astype(np.float32)
    # Normals by the inverse transpose (non-uniform scale).
    normal_matrix = np.linalg.inv(m[:3, :3]).T.astype(np.float32)
    normals = split @ normal_matrix.T
    return world, tri, normals, slots


# ---- lights

def _area_light_samples(light, matrix, density):
    """Emissive surfels of an area light's shape, facing its emitting side (local -z): one
    at the centre of each cell of a regular grid over the light (about area x density of
    them; for a disk or ellipse the cells whose centre is inside), each with the radius of
    half the cell's diagonal so that the discs' union closes the shape. Random points with
    neighbour-spacing radii would leave holes (about a tenth of the area for uniform
    points), which both bounce rays and emitter sampling would see as a dimmer light.
    Returns positions, unit normals and radii (world units) and the shape's area."""
    sx = light.size
    sy = light.size_y if light.shape in ("RECTANGLE", "ELLIPSE") else light.size
    round_shape = light.shape in ("DISK", "ELLIPSE")
    area = sx * sy * (math.pi / 4 if round_shape else 1.0)
    per_unit = math.sqrt(max(density, 1e-12))
    nx, ny = max(8, round(sx * per_unit)), max(8, round(sy * per_unit))
    u = (np.arange(nx) + 0.5) / nx - 0.5
    v = (np.arange(ny) + 0.5) / ny - 0.5
    uu, vv = (g.ravel() for g in np.meshgrid(u, v))
    if round_shape:
        inside = uu ** 2 + vv ** 2 <= 0.25
        uu, vv = uu[inside], vv[inside]
    local = np.column_stack([uu * sx, vv * sy, np.zeros(len(uu))])
    m = np.array(matrix, dtype=np.float64)
    positions = local @ m[:3, :3].T + m[:3, 3]
    facing = np.linalg.inv(m[:3, :3]).T @ np.array([0.0, 0.0, -1.0])
    normals = np.tile(facing / np.linalg.norm(facing), (len(uu), 1))
    cell_x = np.linalg.norm(m[:3, 0]) * sx / nx
    cell_y = np.linalg.norm(m[:3, 1]) * sy / ny
    # 1% above half the diagonal, so that float rounding leaves no pinholes at the corners.
    radius = 0.505 * math.hypot(cell_x, cell_y)
    radii = np.full(len(uu), radius, dtype=np.float32)
    return positions.astype(np.float32), normals.astype(np.float32), radii, area


# ---- the scene

def _render_attributes(scene, width, height, image):
    s = scene.bde
    r = {"width": width, "height": height, "surfel": s.surfel,
         "surfel_radius": "auto" if s.surfel_radius_auto else f"{s.surfel_radius:.9g}",
         "AA": str(s.antialias).lower(), "illumination": s.illumination,
         "samples": s.samples, "sampler": s.sampler, "max_depth": s.max_depth,
         "seed": s.seed, "exposure": f"{s.exposure:.9g}", "threads": s.threads,
         "roulette": str(s.roulette).lower(), "sample_emitters": str(s.sample_emitters).lower(),
         "importance": str(s.importance).lower(), "adaptive": str(s.adaptive).lower(),
         "noise_threshold": f"{s.noise_threshold:.9g}", "min_samples": s.min_samples,
         "denoise": str(s.denoise).lower(), "blend": str(s.blend).lower(), "output": image}
    r["ambient"] = cv.triple(_world_color(scene))
    return r


def _world_color(scene):
    """The world's uniform colour (a Background node's colour x strength, or the plain
    world colour): the contract's ambient environment."""
    world = scene.world
    if world is None:
        return (0.0, 0.0, 0.0)
    if world.use_nodes and world.node_tree:
        for node in world.node_tree.nodes:
            if node.type == "BACKGROUND":
                c, s = node.inputs["Color"].default_value, node.inputs["Strength"].default_value
                return tuple(float(x) * s for x in c[:3])
    return tuple(world.color[:3])


def _camera_attributes(scene, width, height):
    cam_ob = scene.camera
    if cam_ob is None:
        raise ValueError("the scene has no camera")
    m = np.array(cam_ob.matrix_world, dtype=np.float64)
    rotation = m[:3, :3] / np.linalg.norm(m[:3, :3], axis=0)
    position = m[:3, 3]
    forward = rotation @ np.array([0.0, 0.0, -1.0])
    up = rotation @ np.array([0.0, 1.0, 0.0])
    corners = np.array([tuple(v) for v in cam_ob.data.view_frame(scene=scene)])
    look = position + forward
    cam = {"p_x": position[0], "p_y": position[1], "p_z": position[2],
           "d_x": look[0], "d_y": look[1], "d_z": look[2],
           "up_x": up[0], "up_y": up[1], "up_z": up[2],
           "hither": cam_ob.data.clip_start, "yon": cam_ob.data.clip_end}
    if cam_ob.data.type == "ORTHO":
        cam["model"] = "orthographic"
        cam["ortho_width"] = corners[:, 0].max() - corners[:, 0].min()
    else:
        angle_x, angle_y = cv.camera_angles(corners)
        cam["angle_x"], cam["angle_y"] = angle_x, angle_y
    return {k: (f"{v:.9g}" if isinstance(v, float) or isinstance(v, np.floating) else v)
            for k, v in cam.items()}


def export_scene(depsgraph, folder: str) -> ExportResult:
    """Writes scene.xml and one PLY per surfel object into `folder`."""
    scene = depsgraph.scene
    settings = scene.bde
    pct = scene.render.resolution_percentage / 100.0
    width = max(1, int(scene.render.resolution_x * pct))
    height = max(1, int(scene.render.resolution_y * pct))
    image = os.path.join(folder, "image.pfm")
    result = ExportResult(os.path.join(folder, "scene.xml"), image, width, height)
    out = cv.ContractScene(camera=_camera_attributes(scene, width, height),
                           render=_render_attributes(scene, width, height, image))
    rng = np.random.default_rng(settings.seed)
    warned_default = set()

    # Gather the triangles first: a total budget needs the total area.
    parts = []  # (name, vertices, triangles, corner normals, material)
    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type not in ("MESH", "CURVE", "SURFACE", "META", "FONT"):
            continue
        vertices, triangles, normals, slots = world_triangles(obj, instance.matrix_world)
        materials = [s.material for s in obj.material_slots] or [None]
        used = np.unique(slots) if len(slots) else []
        for slot in used:
            mat = materials[min(int(slot), len(materials) - 1)]
            converted = contract_material(mat, result.warnings)
            if converted is None:
                key = (obj.name, mat.name if mat else "")
                if key not in warned_default:
                    warned_default.add(key)
                    what = f"material '{mat.name}'" if mat else "no material"
                    result.warnings.append(f"object '{obj.name}': {what} BDE can read "
                                           "(Principled, Diffuse or Emission): default material")
                converted = cv.ContractMaterial()
            keep = slots == slot if len(used) > 1 else slice(None)
            parts.append((f"{obj.name}" + (f" [{mat.name}]" if mat else ""),
                          vertices, triangles[keep], normals[keep], converted))

    density = settings.density
    if settings.density_mode == "BUDGET":
        area = sum(cv.triangle_areas(*(v[t[:, k]] for k in range(3))).sum()
                   for _, v, t, _, _ in parts)
        density = settings.budget / max(area, 1e-12)

    for name, vertices, triangles, normals, material in parts:
        positions, unit_normals = cv.sample_triangles(vertices, triangles, normals, density, rng)
        if len(positions) == 0:
            continue
        _add_cloud(out, result, folder, name, positions, unit_normals, material)

    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type != "LIGHT":
            continue
        light = obj.data
        m = np.array(instance.matrix_world, dtype=np.float64)
        if light.type == "POINT":
            out.lights.append((m[:3, 3], cv.point_light_intensity(light.energy, light.color)))
        elif light.type == "AREA":
            positions, normals, radii, area = _area_light_samples(light, instance.matrix_world,
                                                                  density)
            emission = cv.area_light_radiance(light.energy, light.color, area)
            material = cv.ContractMaterial(diffuse=(0.0, 0.0, 0.0), emission=emission)
            _add_cloud(out, result, folder, f"{obj.name} (area light)", positions, normals,
                       material, radii)
        else:
            result.warnings.append(f"light '{obj.name}': {light.type.lower()} lights are not "
                                   "supported by BDE (point and area lights are); left out")
    if not out.objects:
        raise ValueError("nothing to render: the scene has no mesh with faces")
    with open(result.scene_xml, "w", encoding="utf-8") as f:
        f.write(out.to_xml())
    return result


def _add_cloud(out, result, folder, name, positions, normals, material, radii=None):
    path = os.path.join(folder, f"object{len(out.objects)}.ply")
    cv.write_ply(path, positions, normals, radii)
    out.objects.append((path, material, name))
    result.surfels += len(positions)
    result.objects += 1

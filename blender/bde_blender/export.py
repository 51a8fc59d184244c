# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The evaluated Blender scene as a BDE scene: surfel clouds (PLY) and the scene XML.

Point clouds (clouds.py) become surfels from their own points, with their normals,
radii and colours where they have them, normals estimated by bde-normals where not;
meshes are sampled at the scene's density so that their surfels cover them
(sampling.py), one <object> per mesh and material slot; Principled, Diffuse and Emission
shaders become the contract's materials (materials.py); point lights become <light>s and
area lights emissive surfels; the camera, resolution and world colour follow Blender's
(render_settings.py). Arrays come through foreach_get into numpy: no Python loop per
point or face.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass, field
from typing import Callable

import bpy
import numpy as np

from . import clouds, materials, properties, render_settings, sampling, tools
from . import conversion as cv


@dataclass
class ExportResult:
    scene_xml: str
    image: str
    width: int
    height: int
    camera: dict  # the <camera> attributes
    surfels: int = 0
    objects: int = 0
    warnings: list = field(default_factory=list)   # what BDE left out or changed
    notes: list = field(default_factory=list)      # what BDE did on its own (estimates)


@dataclass
class Feedback:
    """How a long export talks to Blender: what it is doing (the status bar), how far the
    step under way is, and whether the user pressed Esc."""

    status: Callable[[str], None] = lambda text: None
    progress: Callable[[float], None] = lambda fraction: None
    cancelled: Callable[[], bool] = lambda: False


class Cancelled(Exception):
    """The export was cancelled (Esc) while a BDE tool ran: nothing to render."""


@dataclass
class _Exporter:
    """The state of one export: where files go, what was written, what was said."""

    folder: str
    scene: object
    out: cv.ContractScene
    result: ExportResult
    tools_folder: str
    feedback: Feedback
    warned: set = field(default_factory=set)

    def warn_once(self, key, text):
        if key not in self.warned:
            self.warned.add(key)
            self.result.warnings.append(text)

    def material(self, obj_name, material):
        """The contract's reading of `material` for object `obj_name` (None: none)."""
        reading = materials.read_material(material, self.result.warnings)
        if reading is None and material is not None:
            self.warn_once((obj_name, material.name),
                           f"object '{obj_name}': material '{material.name}' BDE can read "
                           "(Principled, Diffuse or Emission): default material")
        return reading

    def write(self, positions, normals, radii=None, colors=None) -> str:
        """The next object's surfel file, written; returns its path."""
        path = os.path.join(self.folder, f"object{len(self.out.objects)}.ply")
        cv.write_ply(path, positions, normals, radii, colors)
        return path

    def add(self, name, path, count, material):
        """An <object> of `count` surfels in `path`."""
        self.out.objects.append((path, material, name))
        self.result.surfels += count
        self.result.objects += 1

    def write_and_add(self, name, positions, normals, material, radii=None, colors=None):
        self.add(name, self.write(positions, normals, radii, colors), len(positions), material)


def _colors_as_albedo(colors, material):
    """Per-surfel colours times the material's diffuse factor (1 when it has none), and the
    material without its diffuse: the scene contract then takes the file's colours as the
    albedo."""
    factor = np.asarray(material.diffuse or (1, 1, 1), dtype=np.float32)
    return colors * factor, dataclasses.replace(material, diffuse=None)


# ---- meshes

def _array(collection, attribute, count, width, dtype):
    out = np.empty(count * width, dtype=dtype)
    collection.foreach_get(attribute, out)
    return out.reshape(count, width) if width > 1 else out


_COLOR_TYPES = ("FLOAT_COLOR", "BYTE_COLOR")


@dataclass
class WorldMesh:
    """An evaluated mesh in world space, float32 as the surfel files store it: vertices
    (V x 3), triangles (T x 3 vertex indices), their corners' split normals (T x 3 x 3, as
    Blender shades), material slot indices (T), and the corners' linear colours
    (T x 3 x 3) of each colour attribute asked for that the mesh has, by name."""

    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray
    slots: np.ndarray
    colors: dict


def _corner_colors(mesh, names, triangles, loops):
    """The colour attributes `names` of `mesh` at the triangles' corners (point or corner
    domain), linear RGB."""
    out = {}
    for name in names:
        attribute = mesh.attributes.get(name)
        if attribute is None or attribute.data_type not in _COLOR_TYPES or \
                attribute.domain not in ("POINT", "CORNER"):
            continue
        values = _array(attribute.data, "color", len(attribute.data), 4, np.float32)[:, :3]
        out[name] = values[triangles if attribute.domain == "POINT" else loops]
    return out


def world_triangles(obj, matrix, color_names=()) -> WorldMesh:
    """The evaluated mesh of `obj` placed by `matrix`, with the colour attributes
    `color_names` at its corners."""
    mesh = obj.to_mesh()
    try:
        mesh.calc_loop_triangles()
        if hasattr(mesh, "calc_normals_split"):  # 4.1 and later keep them up to date
            mesh.calc_normals_split()
        nt, nv = len(mesh.loop_triangles), len(mesh.vertices)
        co = _array(mesh.vertices, "co", nv, 3, np.float32)
        tri = _array(mesh.loop_triangles, "vertices", nt, 3, np.int32)
        split = _array(mesh.loop_triangles, "split_normals", nt, 9, np.float32).reshape(nt, 3, 3)
        slots = _array(mesh.loop_triangles, "material_index", nt, 1, np.int32)
        colors = {}
        if color_names:
            loops = _array(mesh.loop_triangles, "loops", nt, 3, np.int32)
            colors = _corner_colors(mesh, color_names, tri, loops)
    finally:
        obj.to_mesh_clear()
    m = np.array(matrix, dtype=np.float64)
    world = (co @ m[:3, :3].T.astype(np.float32)) + m[:3, 3].astype(np.float32)
    # Normals by the inverse transpose (non-uniform scale).
    normal_matrix = np.linalg.inv(m[:3, :3]).T.astype(np.float32)
    normals = split @ normal_matrix.T
    return WorldMesh(world, tri, normals, slots, colors)


def _color_attributes_read(obj):
    """The colour attributes the object's materials read through Attribute nodes."""
    names = set()
    for slot in obj.material_slots:
        reading = materials.read_material(slot.material, []) if slot.material else None
        if reading is not None and reading.color_attribute:
            names.add(reading.color_attribute)
    return sorted(names)


@dataclass
class _MeshPart:
    name: str
    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray
    material: cv.ContractMaterial
    colors: np.ndarray | None = None  # the corners' colours, times the material's factor


def _mesh_parts(ex, obj, matrix):
    """One _MeshPart per material slot the evaluated mesh of `obj` uses. A material whose
    base colour is a colour attribute (an Attribute node) gets the corners' colours times
    its factor as the surfels' albedo, as Cycles shows them."""
    mesh = world_triangles(obj, matrix, _color_attributes_read(obj))
    slot_materials = [s.material for s in obj.material_slots] or [None]
    used = np.unique(mesh.slots) if len(mesh.slots) else []
    for slot in used:
        mat = slot_materials[min(int(slot), len(slot_materials) - 1)]
        reading = ex.material(obj.name, mat)
        if mat is None:
            ex.warn_once((obj.name, ""), f"object '{obj.name}': no material BDE can read "
                         "(Principled, Diffuse or Emission): default material")
        contract = reading.material if reading else cv.ContractMaterial()
        keep = mesh.slots == slot if len(used) > 1 else slice(None)
        part = _MeshPart(obj.name + (f" [{mat.name}]" if mat else ""), mesh.vertices,
                         mesh.triangles[keep], mesh.normals[keep], contract)
        name = reading.color_attribute if reading else None
        if name and name in mesh.colors:
            part.colors, part.material = _colors_as_albedo(mesh.colors[name][keep], contract)
        elif name:
            ex.warn_once((obj.name, "colours"), f"object '{obj.name}': its material reads "
                         f"colour attribute '{name}', which it does not have; white")
        yield part


def _export_meshes(ex, parts, rng):
    settings = ex.scene.bde
    density = settings.density
    if settings.density_mode == "BUDGET":
        area = sum(sampling.triangle_areas(*(p.vertices[p.triangles[:, k]] for k in range(3))).sum()
                   for p in parts)
        density = settings.budget / max(area, 1e-12)
    for part in parts:
        samples = sampling.sample_surface(part.vertices, part.triangles, part.normals, density,
                                          rng, part.colors)
        if len(samples.positions):
            # A fixed radius in the panel is every surfel's; auto: the sampling's covering one.
            ex.write_and_add(part.name, samples.positions, samples.normals, part.material,
                             samples.radii if settings.surfel_radius_auto else None,
                             samples.colors)
    return density


# ---- clouds

def _cloud_material(ex, obj):
    """The contract's material of a cloud object and the colour attribute its material
    reads (if any). Without a material: the cloud's colours alone, or the default grey."""
    slot_materials = [s.material for s in obj.material_slots if s.material is not None]
    if not slot_materials:
        return None, None
    reading = ex.material(obj.name, slot_materials[0])
    return (reading.material, reading.color_attribute) if reading else (cv.ContractMaterial(), None)


def _estimate_normals(ex, name, path, count):
    """Runs bde-normals on a cloud file without normals, as the panel says (k, orientation);
    returns the file with normals."""
    s = ex.scene.bde
    command = [tools.find_tool("bde-normals", ex.tools_folder), path, path[:-4] + "_normals.ply",
               "-k", str(s.normals_k)]
    how = {"CAMERA": "oriented towards the camera", "MST": "oriented by a spanning tree",
           "NONE": "not oriented"}[s.normals_orient]
    if s.normals_orient == "CAMERA":
        viewpoint = ",".join(f"{v:.9g}" for v in ex.scene.camera.matrix_world.translation)
        command += ["--orient", "viewpoint", "--viewpoint", viewpoint]
    else:
        command += ["--orient", s.normals_orient.lower()]
    ex.feedback.status(f"BDE: estimating the normals of '{name}' ({count} points)")
    if tools.run_with_progress(command, ex.feedback.progress, ex.feedback.cancelled,
                               phase="estimating normals") is None:
        raise Cancelled()
    wanted = s.normal_attribute or clouds.NORMAL_ATTRIBUTES[0]
    ex.result.notes.append(f"object '{name}': no normal attribute ('{wanted}'); normals "
                           f"estimated by BDE (k = {s.normals_k}, {how})")
    return command[2]


def _export_cloud(ex, obj, data, matrix):
    material, color_attribute = _cloud_material(ex, obj)
    cloud = clouds.read_cloud(data, matrix, ex.scene.bde.normal_attribute, color_attribute)
    if len(cloud.positions) == 0:
        return False
    if color_attribute and cloud.color_attribute != color_attribute:
        ex.warn_once((obj.name, "colours"), f"object '{obj.name}': its material reads colour "
                     f"attribute '{color_attribute}', which it does not have; white")
    colors = None
    if cloud.colors is not None:
        # Without a material, the colours alone (a factor of 1, not the default grey's).
        colors, material = _colors_as_albedo(cloud.colors,
                                             material or cv.ContractMaterial(diffuse=None))
    path = ex.write(cloud.positions, cloud.normals, cloud.radii, colors)
    if cloud.normals is None:
        path = _estimate_normals(ex, obj.name, path, len(cloud.positions))
    ex.add(obj.name, path, len(cloud.positions), material or cv.ContractMaterial())
    return True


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


def _export_lights(ex, instances, density):
    for obj, matrix in instances:
        light = obj.data
        m = np.array(matrix, dtype=np.float64)
        if light.type == "POINT":
            ex.out.lights.append((m[:3, 3], cv.point_light_intensity(light.energy, light.color)))
        elif light.type == "AREA":
            positions, normals, radii, area = _area_light_samples(light, matrix, density)
            emission = cv.area_light_radiance(light.energy, light.color, area)
            material = cv.ContractMaterial(diffuse=(0.0, 0.0, 0.0), emission=emission)
            ex.write_and_add(f"{obj.name} (area light)", positions, normals, material, radii)
        else:
            ex.result.warnings.append(f"light '{obj.name}': {light.type.lower()} lights are not "
                                      "supported by BDE (point and area lights are); left out")


# ---- the scene

_SURFACE_TYPES = ("MESH", "CURVE", "SURFACE", "META", "FONT")


def export_scene(depsgraph, folder: str, tools_folder: str | None = None,
                 feedback: Feedback | None = None) -> ExportResult:
    """Writes scene.xml and one PLY per surfel object into `folder`. `tools_folder`: where
    bde-normals is (None: the add-on's preference); `feedback` hears each long step and
    may cancel it (then Cancelled is raised)."""
    scene = depsgraph.scene
    pct = scene.render.resolution_percentage / 100.0
    width = max(1, int(scene.render.resolution_x * pct))
    height = max(1, int(scene.render.resolution_y * pct))
    image = os.path.join(folder, "image.exr")
    camera = render_settings.camera_attributes(scene)
    result = ExportResult(os.path.join(folder, "scene.xml"), image, width, height, camera)
    out = cv.ContractScene(camera=camera,
                           render=render_settings.render_attributes(scene, width, height, image))
    if tools_folder is None:
        tools_folder = properties.tools_folder(bpy.context)
    ex = _Exporter(folder, scene, out, result, tools_folder, feedback or Feedback())
    rng = np.random.default_rng(scene.bde.seed)

    # Meshes are gathered first (a total budget needs the total area); clouds are written
    # as they come. Every object that yields nothing anywhere is said once at the end.
    parts, lights, seen, rendered = [], [], set(), set()
    for instance in depsgraph.object_instances:
        obj, matrix = instance.object, instance.matrix_world.copy()
        if obj.type == "LIGHT":
            lights.append((obj, matrix))
            continue
        if obj.type == "POINTCLOUD" or (obj.type == "MESH" and clouds.is_cloud_mesh(obj.data)):
            if _export_cloud(ex, obj, obj.data, matrix):
                rendered.add(obj.name)
        elif obj.type in _SURFACE_TYPES:
            found = list(_mesh_parts(ex, obj, matrix))
            parts += found
            if found:
                rendered.add(obj.name)
        else:
            continue  # cameras, empties, armatures: nothing to draw
        seen.add(obj.name)
    density = _export_meshes(ex, parts, rng)
    _export_lights(ex, lights, density)
    for name in sorted(seen - rendered):
        result.warnings.append(f"object '{name}' has no faces and no points: skipped")
    if not out.objects:
        raise ValueError("nothing to render: the scene has no mesh with faces and no point cloud")
    with open(result.scene_xml, "w", encoding="utf-8") as f:
        f.write(out.to_xml())
    return result

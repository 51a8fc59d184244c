# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""File > Import > BDE point cloud (any format BDE reads, through bde-convert), shown as
points or small spheres (Geometry Nodes), and a cloud file's normals drawn as segments
(the thesis's two helper plugins)."""

from __future__ import annotations

import os
import subprocess
import tempfile

import bpy
import numpy as np
from bpy.props import BoolProperty, FloatProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from . import conversion, properties, tools


def read_cloud(context, path: str) -> np.ndarray:
    """Any cloud BDE reads, as the vertex array of a binary PLY made by bde-convert."""
    convert = tools.find_tool("bde-convert", properties.tools_folder(context))
    with tempfile.TemporaryDirectory(prefix="bde-blender-") as folder:
        ply = os.path.join(folder, "cloud.ply")
        done = subprocess.run([convert, path, ply, "--binary", "-q"], capture_output=True,
                              text=True)
        if done.returncode != 0:
            raise tools.BDEError(tools.last_error_line(done.stderr))
        return conversion.read_ply_vertices(ply).copy()


def _field(vertices: np.ndarray, names) -> np.ndarray | None:
    if not all(n in vertices.dtype.names for n in names):
        return None
    return np.column_stack([vertices[n].astype(np.float32) for n in names])


def cloud_mesh(name: str, vertices: np.ndarray) -> bpy.types.Mesh:
    """A mesh of the cloud's points, with its colours (linear, 'Col') and normals
    ('bde_normal') as point attributes."""
    mesh = bpy.data.meshes.new(name)
    xyz = _field(vertices, ("x", "y", "z"))
    mesh.vertices.add(len(xyz))
    mesh.vertices.foreach_set("co", xyz.ravel())
    rgb = _field(vertices, ("red", "green", "blue"))
    if rgb is not None:
        rgba = np.ones((len(rgb), 4), dtype=np.float32)
        rgba[:, :3] = conversion.srgb_to_linear(rgb / 255.0)
        attribute = mesh.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
        attribute.data.foreach_set("color", rgba.ravel())
    normals = _field(vertices, ("nx", "ny", "nz"))
    if normals is not None:
        attribute = mesh.attributes.new("bde_normal", "FLOAT_VECTOR", "POINT")
        attribute.data.foreach_set("vector", normals.ravel())
    mesh.update()
    return mesh


def sphere_nodes(radius: float) -> bpy.types.NodeTree:
    """Geometry Nodes that put a small UV sphere on every point (the thesis's UV-sphere
    plugin): Instance on Points, then Realize Instances so the colours come along."""
    tree = bpy.data.node_groups.new("BDE spheres", "GeometryNodeTree")
    if hasattr(tree, "interface"):  # 4.0 and later
        tree.interface.new_socket("Geometry", in_out="INPUT", socket_type="NodeSocketGeometry")
        tree.interface.new_socket("Geometry", in_out="OUTPUT", socket_type="NodeSocketGeometry")
    else:
        tree.inputs.new("NodeSocketGeometry", "Geometry")
        tree.outputs.new("NodeSocketGeometry", "Geometry")
    nodes, links = tree.nodes, tree.links
    group_in, group_out = nodes.new("NodeGroupInput"), nodes.new("NodeGroupOutput")
    to_points = nodes.new("GeometryNodeMeshToPoints")
    sphere = nodes.new("GeometryNodeMeshUVSphere")
    sphere.inputs["Segments"].default_value = 8
    sphere.inputs["Rings"].default_value = 4
    sphere.inputs["Radius"].default_value = radius
    instance = nodes.new("GeometryNodeInstanceOnPoints")
    realize = nodes.new("GeometryNodeRealizeInstances")
    links.new(group_in.outputs["Geometry"], to_points.inputs["Mesh"])
    links.new(to_points.outputs["Points"], instance.inputs["Points"])
    links.new(sphere.outputs["Mesh"], instance.inputs["Instance"])
    links.new(instance.outputs["Instances"], realize.inputs["Geometry"])
    links.new(realize.outputs["Geometry"], group_out.inputs["Geometry"])
    return tree


def normal_segments(name: str, vertices: np.ndarray, length: float) -> bpy.types.Mesh:
    """One edge per point with a finite normal, from the point along its normal."""
    xyz = _field(vertices, ("x", "y", "z"))
    normals = _field(vertices, ("nx", "ny", "nz"))
    if normals is None:
        raise tools.BDEError("the cloud has no normals to show")
    keep = np.isfinite(normals).all(axis=1)
    xyz, normals = xyz[keep], normals[keep]
    n = len(xyz)
    co = np.empty((2 * n, 3), dtype=np.float32)
    co[0::2], co[1::2] = xyz, xyz + length * normals
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(2 * n)
    mesh.vertices.foreach_set("co", co.ravel())
    mesh.edges.add(n)
    mesh.edges.foreach_set("vertices", np.arange(2 * n, dtype=np.int32))
    mesh.update()
    return mesh


def median_spacing(xyz: np.ndarray) -> float:
    """A quick length scale: the median edge of the bounding box over sqrt(points)."""
    extent = np.ptp(xyz, axis=0)
    return float(np.median(extent) / max(1.0, np.sqrt(len(xyz))))


def _link(context, name, mesh):
    obj = bpy.data.objects.new(name, mesh)
    context.collection.objects.link(obj)
    return obj


class IMPORT_OT_bde_cloud(bpy.types.Operator, ImportHelper):
    """Import a point cloud (BDE, PCD, PLY, XYZ, LAS) through bde-convert"""

    bl_idname = "import_scene.bde_cloud"
    bl_label = "Import BDE point cloud"
    bl_options = {"REGISTER", "UNDO"}
    filter_glob: StringProperty(default="*.bde;*.pcd;*.ply;*.xyz;*.las", options={"HIDDEN"})
    as_spheres: BoolProperty(name="Show as spheres", default=False,
                             description="Put a small sphere on every point (Geometry Nodes)")
    sphere_radius: FloatProperty(name="Sphere radius", default=0.0, min=0.0,
                                 description="0: from the spacing of the points")
    show_normals: BoolProperty(name="Show normals", default=False,
                               description="Also draw the normals as line segments")

    def execute(self, context):
        try:
            vertices = read_cloud(context, self.filepath)
        except (tools.BDEError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"BDE: {e}")
            return {"CANCELLED"}
        name = os.path.splitext(os.path.basename(self.filepath))[0]
        obj = _link(context, name, cloud_mesh(name, vertices))
        spacing = median_spacing(_field(vertices, ("x", "y", "z"))) if len(vertices) else 0.0
        if self.as_spheres:
            modifier = obj.modifiers.new("BDE spheres", "NODES")
            modifier.node_group = sphere_nodes(self.sphere_radius or 0.5 * spacing)
        if self.show_normals and _field(vertices, ("nx", "ny", "nz")) is not None:
            _link(context, name + " normals", normal_segments(name + " normals", vertices, 3 * spacing))
        self.report({"INFO"}, f"BDE: {len(vertices)} points from {self.filepath}")
        return {"FINISHED"}


class OBJECT_OT_bde_show_normals(bpy.types.Operator, ImportHelper):
    """Draw the normals stored in a cloud file as line segments"""

    bl_idname = "object.bde_show_normals"
    bl_label = "Show BDE normals"
    bl_options = {"REGISTER", "UNDO"}
    filter_glob: StringProperty(default="*.bde;*.pcd;*.ply;*.xyz;*.las", options={"HIDDEN"})
    length: FloatProperty(name="Length", default=0.0, min=0.0,
                          description="Segment length; 0: three times the points' spacing")

    def execute(self, context):
        try:
            vertices = read_cloud(context, self.filepath)
            length = self.length or 3 * median_spacing(_field(vertices, ("x", "y", "z")))
            name = os.path.splitext(os.path.basename(self.filepath))[0] + " normals"
            mesh = normal_segments(name, vertices, length)
        except (tools.BDEError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"BDE: {e}")
            return {"CANCELLED"}
        _link(context, name, mesh)
        self.report({"INFO"}, f"BDE: {len(mesh.edges)} normals from {self.filepath}")
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(IMPORT_OT_bde_cloud.bl_idname, text="BDE point cloud (.bde/.pcd/.ply/.xyz/.las)")
    self.layout.operator(OBJECT_OT_bde_show_normals.bl_idname, text="BDE normals as segments")


classes = (IMPORT_OT_bde_cloud, OBJECT_OT_bde_show_normals)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    for c in reversed(classes):
        bpy.utils.unregister_class(c)

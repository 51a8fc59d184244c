# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Point clouds in the evaluated scene, as arrays in world space.

A cloud is what Cycles would draw as points, or what a scan imported into Blender is:
- a mesh with vertices and neither edges nor faces (the add-on's importer, Blender's
  PLY and OBJ importers on a point cloud);
- the point-cloud component of evaluated geometry (Geometry Nodes' Mesh to Points,
  Distribute Points on Faces, Points), which the depsgraph hands over as an instance of
  type POINTCLOUD, and PointCloud objects themselves where the build has them.
Every array comes through foreach_get: no Python loop per point.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Normal attributes looked for after the one the panel names, in this order: the add-on's
# importer writes bde_normal; "normal" is the usual name in Geometry Nodes.
NORMAL_ATTRIBUTES = ("bde_normal", "normal")
_COLOR_TYPES = ("FLOAT_COLOR", "BYTE_COLOR")


@dataclass
class Cloud:
    """One cloud in world space: positions (N x 3), and where the object has them unit
    normals (N x 3), radii (N) and linear RGB colours (N x 3), all float32."""

    positions: np.ndarray
    normals: np.ndarray | None = None
    radii: np.ndarray | None = None
    colors: np.ndarray | None = None
    normal_attribute: str | None = None   # the attribute the normals came from
    color_attribute: str | None = None    # the attribute the colours came from


def is_cloud_mesh(mesh) -> bool:
    """A mesh of loose vertices only: a point cloud, not a surface."""
    return len(mesh.vertices) > 0 and len(mesh.polygons) == 0 and len(mesh.edges) == 0


def _point_attribute(attributes, name, data_types):
    attribute = attributes.get(name) if name else None
    if attribute is None or attribute.domain != "POINT" or attribute.data_type not in data_types:
        return None
    return attribute


def _read(attribute, field: str, count: int, width: int) -> np.ndarray:
    out = np.empty(count * width, dtype=np.float32)
    attribute.data.foreach_get(field, out)
    return out.reshape(count, width) if width > 1 else out


def _positions(data, count: int) -> np.ndarray:
    if hasattr(data, "vertices"):  # a mesh (3.x has no position attribute)
        out = np.empty(count * 3, dtype=np.float32)
        data.vertices.foreach_get("co", out)
        return out.reshape(count, 3)
    return _read(data.attributes["position"], "vector", count, 3)


def _color_attribute(data, preferred: str | None):
    """The colour attribute to read: `preferred` (the material's Attribute node) when the
    object has it, else a mesh's render colour attribute, else the first colour attribute
    on points."""
    found = _point_attribute(data.attributes, preferred, _COLOR_TYPES)
    if found is not None or preferred:
        return found
    colors = getattr(data, "color_attributes", None)
    if colors is not None and len(colors) and 0 <= colors.render_color_index < len(colors):
        found = _point_attribute(data.attributes, colors[colors.render_color_index].name,
                                 _COLOR_TYPES)
        if found is not None:
            return found
    for attribute in data.attributes:
        if attribute.domain == "POINT" and attribute.data_type in _COLOR_TYPES:
            return attribute
    return None


def _world(points, matrix, *, direction=False):
    """Points (or, with `direction`, unit normals) of object space in world space, float32
    as Blender keeps them; the identity (an imported scan, as a rule) costs nothing."""
    m = np.asarray(matrix, dtype=np.float64)
    if np.array_equal(m, np.eye(4)):
        return points
    if not direction:
        return points @ m[:3, :3].T.astype(np.float32) + m[:3, 3].astype(np.float32)
    # Normals by the inverse transpose (non-uniform scale), renormalised.
    n = points @ np.linalg.inv(m[:3, :3]).astype(np.float32)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), np.float32(1e-30))
    return n


def read_cloud(data, matrix, normal_attribute: str = "", color_attribute: str | None = None) -> Cloud:
    """The cloud of a vertex-only mesh or a PointCloud `data` placed by `matrix` (the
    instance's world matrix). Normals from `normal_attribute`, else the first of
    NORMAL_ATTRIBUTES the object has (a float vector on points); radii from `radius`
    (scaled by the matrix's largest scale factor); colours as color_attribute() finds
    them, linear (Blender's `color` is scene-linear for byte and float colours alike)."""
    count = len(data.vertices) if hasattr(data, "vertices") else len(data.points)
    cloud = Cloud(_world(_positions(data, count), matrix))
    for name in dict.fromkeys((normal_attribute, *NORMAL_ATTRIBUTES)):
        attribute = _point_attribute(data.attributes, name, ("FLOAT_VECTOR",))
        if attribute is not None:
            cloud.normals = _world(_read(attribute, "vector", count, 3), matrix, direction=True)
            cloud.normal_attribute = name
            break
    radius = _point_attribute(data.attributes, "radius", ("FLOAT",))
    if radius is not None:
        scale = float(np.linalg.norm(np.asarray(matrix, dtype=np.float64)[:3, :3], axis=0).max())
        cloud.radii = _read(radius, "value", count, 1) * np.float32(scale)
    color = _color_attribute(data, color_attribute)
    if color is not None:
        cloud.colors = _read(color, "color", count, 4)[:, :3].copy()
        cloud.color_attribute = color.name
    return cloud

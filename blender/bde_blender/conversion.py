# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Blender's quantities in the scene contract's terms (docs/scene-xml.md), without bpy.

Everything here takes plain numbers and numpy arrays, so that it can be tested outside
Blender. The add-on's export gathers them from the scene and calls these.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence
from xml.sax.saxutils import quoteattr

import numpy as np


# ---- lights

def point_light_intensity(power_w: float, color: Sequence[float]) -> tuple[float, float, float]:
    """Radiant intensity (W/sr per channel) of a point light of `power_w` watts.

    An isotropic point source spreads its power over 4 pi steradians: I = P / (4 pi), as
    Cycles converts a point light's power.
    """
    scale = power_w / (4.0 * math.pi)
    return tuple(float(c) * scale for c in color[:3])


def area_light_radiance(power_w: float, color: Sequence[float], area: float) -> tuple[float, float, float]:
    """Emitted radiance of a Blender area light of `power_w` watts over `area`, one-sided.

    Cycles gives an area light the radiance L = P / (4 A) (its eval factor 1/4 x 1/area),
    not the P / (pi A) of a Lambertian emitter that radiates P watts; BDE matches Cycles,
    so that a scene looks the same in both (tests/blender: within 5% of Cycles).
    """
    scale = power_w / (4.0 * max(area, 1e-12))
    return tuple(float(c) * scale for c in color[:3])


# ---- materials

def roughness_to_phong(roughness: float) -> float:
    """The Phong exponent whose lobe matches a microfacet roughness.

    With Disney's alpha = roughness^2, the Blinn-Phong exponent of the same lobe width is
    n = 2 / alpha^2 - 2 (Walter et al. 2007, section 5.2); clamped to [1, 10000].
    """
    alpha = max(float(roughness), 1e-3) ** 2
    return float(min(10000.0, max(1.0, 2.0 / (alpha * alpha) - 2.0)))


@dataclass
class ContractMaterial:
    """A <material> of the scene contract (linear RGB triples, the Phong exponent).
    diffuse None: left out, so that a cloud's own colours are its albedo."""

    diffuse: tuple | None = (0.8, 0.8, 0.8)
    specular: tuple = (0.0, 0.0, 0.0)
    phong: float = 1.0
    emission: tuple = (0.0, 0.0, 0.0)
    ambient: tuple = (0.0, 0.0, 0.0)


def principled_material(base_color, metallic: float, dielectric_f0: float, roughness: float,
                        emission_color, emission_strength: float) -> ContractMaterial:
    """The contract's material of a Principled BSDF.

    Diffuse is the base colour less its metallic share. The specular colour at normal
    incidence is `dielectric_f0` for dielectrics (3.x: 0.08 x Specular; 4.x: from the IOR
    and Specular IOR Level; materials.py) and the base colour for metals. Emission is
    colour x strength.
    """
    base = np.asarray(base_color[:3], dtype=float)
    dielectric = float(dielectric_f0) * np.ones(3)
    spec = (1.0 - metallic) * dielectric + metallic * base
    return ContractMaterial(
        diffuse=tuple((1.0 - metallic) * base),
        specular=tuple(np.clip(spec, 0.0, 1.0)),
        phong=roughness_to_phong(roughness),
        emission=tuple(float(c) * emission_strength for c in emission_color[:3]),
    )


# ---- the camera

def camera_angles(frame_corners: np.ndarray) -> tuple[float, float]:
    """Full horizontal and vertical fields of view (degrees) of a camera frame.

    `frame_corners`: the 4 corners of Camera.view_frame() in camera space (looking down
    -z), which already account for lens, sensor size and sensor fit.
    """
    c = np.asarray(frame_corners, dtype=float)
    depth = abs(c[0, 2])
    half_x = (c[:, 0].max() - c[:, 0].min()) / 2.0
    half_y = (c[:, 1].max() - c[:, 1].min()) / 2.0
    return (math.degrees(2.0 * math.atan(half_x / depth)),
            math.degrees(2.0 * math.atan(half_y / depth)))


def camera_shift(frame_corners: np.ndarray, wide: bool) -> tuple[float, float]:
    """The lens shift (the scene contract's shift_x, shift_y) of a camera frame: its
    centre off the view axis, as fractions of its larger side (the width when `wide`,
    the image being at least as wide as tall in pixels). Corners as camera_angles takes
    them; perspective frames are compared at their depth, orthographic ones as they are."""
    c = np.asarray(frame_corners, dtype=float)
    centre = (c[:, :2].max(axis=0) + c[:, :2].min(axis=0)) / 2.0
    sides = c[:, :2].max(axis=0) - c[:, :2].min(axis=0)
    larger = sides[0] if wide else sides[1]
    return float(centre[0] / larger), float(centre[1] / larger)


# ---- surfel files

def write_ply(path: str, positions: np.ndarray, normals: np.ndarray | None = None,
              radii: np.ndarray | None = None, colors: np.ndarray | None = None) -> None:
    """A binary little-endian PLY of float x y z, and where given float nx ny nz, float
    radius and uchar red green blue (8-bit sRGB, as every BDE format keeps colours), which
    every BDE tool reads. One numpy record array, written at once."""
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if normals is not None:
        fields += [("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4")]
    if radii is not None:
        fields += [("radius", "<f4")]
    if colors is not None:
        fields += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
    body = np.empty(len(positions), dtype=np.dtype(fields))
    for k, name in enumerate("xyz"):
        body[name] = positions[:, k]
    if normals is not None:
        for k, name in enumerate(("nx", "ny", "nz")):
            body[name] = normals[:, k]
    if radii is not None:
        body["radius"] = radii
    if colors is not None:
        srgb = linear_to_srgb8(colors)
        for k, name in enumerate(("red", "green", "blue")):
            body[name] = srgb[:, k]
    types = {"<f4": "float", "u1": "uchar"}
    header = ("ply\nformat binary_little_endian 1.0\ncomment written by the BDE Blender add-on\n"
              f"element vertex {len(positions)}\n"
              + "".join(f"property {types[t]} {name}\n" for name, t in fields) + "end_header\n")
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        body.tofile(f)


# ---- PLY and PFM back in

_PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "<i2", "ushort": "<u2", "int": "<i4",
              "uint": "<u4", "float": "<f4", "double": "<f8", "int8": "i1", "uint8": "u1",
              "int16": "<i2", "uint16": "<u2", "int32": "<i4", "uint32": "<u4",
              "float32": "<f4", "float64": "<f8"}


def read_ply_vertices(path: str) -> np.ndarray:
    """The vertex element of a binary little-endian PLY (as bde-convert writes) as a
    numpy structured array, one field per property."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise ValueError(f"{path}: not a PLY file")
    header = data[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise ValueError(f"{path}: expected binary_little_endian PLY")
    fields, count, in_vertex = [], 0, False
    for line in header:
        words = line.split()
        if words[:1] == ["element"]:
            in_vertex = words[1] == "vertex"
            if in_vertex:
                count = int(words[2])
        elif words[:1] == ["property"] and in_vertex:
            fields.append((words[2], _PLY_TYPES[words[1]]))
    return np.frombuffer(data, dtype=np.dtype(fields), count=count, offset=end + 11)


def read_pfm(path: str) -> np.ndarray:
    """A colour PFM as an H x W x 3 float32 array, rows bottom to top (as the file stores
    them, and as Blender's render result wants them)."""
    with open(path, "rb") as f:
        magic = f.readline().strip()
        if magic != b"PF":
            raise ValueError(f"{path}: not a colour PFM")
        width, height = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        dtype = "<f4" if scale < 0 else ">f4"
        pixels = np.frombuffer(f.read(width * height * 12), dtype=dtype)
    return pixels.reshape(height, width, 3).astype(np.float32)


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """8-bit sRGB in [0, 1] to linear (IEC 61966-2-1)."""
    c = np.asarray(c, dtype=np.float32)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


def linear_to_srgb8(c: np.ndarray) -> np.ndarray:
    """Linear RGB, clamped to [0, 1], as 8-bit sRGB (IEC 61966-2-1), rounded to nearest:
    what BDE's cloud formats hold, and decode with srgb_to_linear."""
    c = np.clip(np.asarray(c, dtype=np.float32), 0.0, 1.0)
    encoded = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055)
    return np.rint(encoded * 255.0).astype(np.uint8)


# ---- the scene XML

def _triple(v) -> str:
    return " ".join(f"{float(x):.9g}" for x in v)


@dataclass
class ContractScene:
    """Everything the export writes into the scene XML."""

    camera: dict = field(default_factory=dict)      # attribute -> value of <camera>
    render: dict = field(default_factory=dict)      # attribute -> value of <render>
    objects: list = field(default_factory=list)     # (path, ContractMaterial, name)
    lights: list = field(default_factory=list)      # (position, intensity)

    def to_xml(self) -> str:
        def attributes(d: dict) -> str:
            return " ".join(f"{k}={quoteattr(str(v))}" for k, v in d.items())
        lines = ['<?xml version="1.0"?>', "<!-- written by the BDE Blender add-on -->", "<scene>",
                 f"  <camera {attributes(self.camera)}/>", f"  <render {attributes(self.render)}/>"]
        for path, m, name in self.objects:
            lines.append(f"  <!-- {name} -->")
            lines.append(f"  <object path={quoteattr(path)}>")
            diffuse = "" if m.diffuse is None else f'diffuse="{_triple(m.diffuse)}" '
            lines.append(f'    <material ambient="{_triple(m.ambient)}" {diffuse}'
                         f'specular="{_triple(m.specular)}" phong="{m.phong:.6g}" '
                         f'emission="{_triple(m.emission)}"/>')
            lines.append("  </object>")
        for position, intensity in self.lights:
            lines.append(f'  <light position="{_triple(position)}" intensity="{_triple(intensity)}"/>')
        lines.append("</scene>")
        return "\n".join(lines) + "\n"


def triple(v) -> str:
    """A triple as the contract writes it: "x y z"."""
    return _triple(v)


# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Blender materials as the scene contract's materials, for Blender 3.x and 4.x alike.

Sockets are looked up by identifier, never by position: Blender 4.0 renamed several of
the Principled BSDF's inputs ("Specular" became "Specular IOR Level", "Emission" became
"Emission Color") and reordered them. Nothing here imports bpy: the node trees are read
only through the attributes every node tree has (type, inputs, links, default_value),
so tests can pass stand-ins (tests/blender/test_units.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import conversion as cv

# Identifiers of the Principled BSDF's inputs: the 4.x name first, then the 3.x one.
_BASE_COLOR = ("Base Color",)
_METALLIC = ("Metallic",)
_ROUGHNESS = ("Roughness",)
_SPECULAR_LEVEL = ("Specular IOR Level",)   # 4.x: F0 from IOR x 2 x level
_SPECULAR = ("Specular",)                   # 3.x: F0 = 0.08 x specular
_IOR = ("IOR",)
_EMISSION_COLOR = ("Emission Color", "Emission")
_EMISSION_STRENGTH = ("Emission Strength",)


@dataclass
class MaterialReading:
    """What the export takes from a Blender material: the contract's material, and the
    colour attribute that drives its base colour (an Attribute node feeding Base Color or
    Color), if one does: then the material's diffuse is what the colours are multiplied
    by (1 - metallic for a Principled BSDF, 1 for a Diffuse BSDF), so a cloud's colours
    are its albedo alone."""

    material: cv.ContractMaterial
    color_attribute: str | None = None


def find_input(node, identifiers):
    """The node's input socket with the first of `identifiers` it has (None: none)."""
    by_identifier = {s.identifier: s for s in node.inputs}
    for identifier in identifiers:
        if identifier in by_identifier:
            return by_identifier[identifier]
    return None


def _linked_attribute(socket):
    """The attribute name of an Attribute node linked straight into `socket`, else None."""
    if socket is None or not socket.is_linked:
        return None
    source = socket.links[0].from_node
    if source.type == "ATTRIBUTE" and getattr(source, "attribute_type", "GEOMETRY") == "GEOMETRY":
        return source.attribute_name
    return None


class _Reader:
    """Reads a node's socket values, warning once per socket driven by another node (BDE
    uses the socket's own value then), except where an Attribute node is expected."""

    def __init__(self, node, material_name: str, warnings: list):
        self.node, self.material_name, self.warnings = node, material_name, warnings

    def value(self, identifiers, default=None, colour_attribute_ok=False):
        socket = find_input(self.node, identifiers)
        if socket is None:
            return default
        if socket.is_linked and not (colour_attribute_ok and _linked_attribute(socket)):
            self.warnings.append(f"material '{self.material_name}': '{socket.name}' is driven "
                                 "by a node link; BDE uses its own value")
        return socket.default_value


def surface_node(material):
    """The shader node linked into the active Material Output's Surface, or None."""
    if not material.use_nodes or material.node_tree is None:
        return None
    outputs = [n for n in material.node_tree.nodes if n.type == "OUTPUT_MATERIAL"]
    active = [n for n in outputs if getattr(n, "is_active_output", True)] or outputs
    if not active:
        return None
    surface = find_input(active[0], ("Surface",))
    if surface is None or not surface.is_linked:
        return None
    return surface.links[0].from_node


def _principled(node, read: _Reader) -> MaterialReading:
    specular_level = read.value(_SPECULAR_LEVEL)
    if specular_level is not None:  # 4.x: F0 = ((ior - 1) / (ior + 1))^2 x 2 x level
        ior = float(read.value(_IOR, 1.5))
        dielectric_f0 = ((ior - 1.0) / (ior + 1.0)) ** 2 * 2.0 * float(specular_level)
    else:  # 3.x: 0.5 is 4%
        dielectric_f0 = 0.08 * float(read.value(_SPECULAR, 0.5))
    attribute = _linked_attribute(find_input(node, _BASE_COLOR))
    base = read.value(_BASE_COLOR, (0.8, 0.8, 0.8, 1.0), colour_attribute_ok=True)
    if attribute:  # the colours are the base colour: the material keeps its factors only
        base = (1.0, 1.0, 1.0, 1.0)
    material = cv.principled_material(base, float(read.value(_METALLIC, 0.0)), dielectric_f0,
                                      float(read.value(_ROUGHNESS, 0.5)),
                                      read.value(_EMISSION_COLOR, (0.0, 0.0, 0.0, 1.0)),
                                      float(read.value(_EMISSION_STRENGTH, 0.0)))
    return MaterialReading(material, attribute)


def read_material(material, warnings: list) -> MaterialReading | None:
    """The contract's material of a Blender material (Principled BSDF, Diffuse BSDF,
    Emission, or no nodes at all), or None when BDE cannot read it."""
    if material is None:
        return None
    node = surface_node(material)
    if node is None:
        if material.use_nodes:
            return None
        return MaterialReading(cv.ContractMaterial(diffuse=tuple(material.diffuse_color[:3])))
    read = _Reader(node, material.name, warnings)
    if node.type == "BSDF_PRINCIPLED":
        return _principled(node, read)
    if node.type == "BSDF_DIFFUSE":
        attribute = _linked_attribute(find_input(node, ("Color",)))
        color = read.value(("Color",), (0.8, 0.8, 0.8, 1.0), colour_attribute_ok=True)
        return MaterialReading(cv.ContractMaterial(diffuse=(1.0, 1.0, 1.0) if attribute
                                                   else tuple(color[:3])), attribute)
    if node.type == "EMISSION":
        color = read.value(("Color",), (1.0, 1.0, 1.0, 1.0))
        strength = float(read.value(("Strength",), 1.0))
        return MaterialReading(cv.ContractMaterial(diffuse=(0.0, 0.0, 0.0),
                                                   emission=tuple(c * strength for c in color[:3])))
    return None

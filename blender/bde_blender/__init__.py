# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""BDE as a Blender render engine, and BDE's clouds and normals brought into Blender.

Laid out as Cycles' add-on is: properties (scene settings, preferences), engine (the
RenderEngine), ui (the panel), operators (import, show normals); export and conversion
turn the scene into BDE's scene XML and surfel clouds; tools finds and runs the BDE tools.
"""

bl_info = {
    "name": "BDE (Black Diamond Engine)",
    "author": "the BDE authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > BDE; File > Import > BDE point cloud",
    "description": "Render the scene with BDE's point-based ray tracer; import point clouds "
                   "and their normals",
    "category": "Render",
}

from . import engine, operators, properties, ui  # noqa: E402

_modules = (properties, engine, ui, operators)


def register():
    for m in _modules:
        m.register()


def unregister():
    for m in reversed(_modules):
        m.unregister()

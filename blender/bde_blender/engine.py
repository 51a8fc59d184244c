# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The BDE render engine: F12 exports the evaluated scene and runs bde-render on it, with
its phase and progress in Blender's status bar, Esc to cancel, and the linear image in
the render result."""

from __future__ import annotations

import tempfile

import bpy
import numpy as np

from . import conversion, export, properties, tools


class BDERenderEngine(bpy.types.RenderEngine):
    bl_idname = "BDE"
    bl_label = "BDE"
    bl_use_preview = False
    bl_use_postprocess = True

    def render(self, depsgraph):
        try:
            self._render(depsgraph)
        except (tools.BDEError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"BDE: {e}")

    def _render(self, depsgraph):
        bde_render = tools.find_tool("bde-render", properties.tools_folder(bpy.context))
        with tempfile.TemporaryDirectory(prefix="bde-blender-") as folder:
            self.update_stats("", "BDE: exporting the scene")
            exported = export.export_scene(depsgraph, folder,
                                           status=lambda text: self.update_stats("", text))
            for warning in exported.warnings:
                self.report({"WARNING"}, f"BDE: {warning}")
            for note in exported.notes:
                self.report({"INFO"}, f"BDE: {note}")
            done = tools.run_with_progress(
                [bde_render, exported.scene_xml, "-o", exported.image],
                self.update_progress, self.test_break,
                phase_started=lambda phase: self.update_stats(
                    "", f"BDE: {phase} ({exported.surfels} surfels)"))
            if done is None:
                return  # cancelled (Esc)
            pixels = conversion.read_pfm(exported.image)
        self._write(pixels, exported.width, exported.height)

    def _write(self, pixels: np.ndarray, width: int, height: int):
        result = self.begin_result(0, 0, width, height)
        rgba = np.ones((height * width, 4), dtype=np.float32)
        rgba[:, :3] = pixels.reshape(-1, 3)  # both bottom row first
        result.layers[0].passes["Combined"].rect = rgba
        self.end_result(result)


# Blender's own panels that apply to BDE as well (output size, camera and light data,
# materials, world), the way Cycles and LuxCoreRender list themselves.
_SHARED_PANEL_PREFIXES = ("RENDER_PT_format", "RENDER_PT_frame", "RENDER_PT_output",
                          "RENDER_PT_color_management", "DATA_PT_", "EEVEE_MATERIAL_PT_",
                          "MATERIAL_PT_", "EEVEE_WORLD_PT_", "WORLD_PT_")


def _shared_panels():
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if engines is not None and "BLENDER_EEVEE" in engines and \
                panel.__name__.startswith(_SHARED_PANEL_PREFIXES):
            yield panel


def register():
    bpy.utils.register_class(BDERenderEngine)
    for panel in _shared_panels():
        panel.COMPAT_ENGINES.add(BDERenderEngine.bl_idname)


def unregister():
    for panel in _shared_panels():
        panel.COMPAT_ENGINES.discard(BDERenderEngine.bl_idname)
    bpy.utils.unregister_class(BDERenderEngine)

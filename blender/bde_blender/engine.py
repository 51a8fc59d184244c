# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The BDE render engine: F12 exports the evaluated scene and runs bde-render on it, with
its phase and progress in Blender's status bar, Esc to cancel, and the linear image in
the render result, with the Depth, Normal and Albedo passes the panel asks for (for the
compositor and its Denoise node); a render region renders that region alone."""

from __future__ import annotations

import tempfile

import bpy
import numpy as np

from . import exr, export, properties, tools

# The passes BDE adds to Blender's render layers: Blender's pass name, its channel ids and
# type, the panel's switch, bde-render's pass and its EXR channels.
PASSES = (("Depth", "Z", "VALUE", "pass_depth", "depth", ("Z",)),
          ("Normal", "XYZ", "VECTOR", "pass_normal", "normal", ("normal.X", "normal.Y", "normal.Z")),
          ("Albedo", "RGB", "COLOR", "pass_albedo", "albedo", ("albedo.R", "albedo.G", "albedo.B")))


def requested_passes(scene):
    return [p for p in PASSES if getattr(scene.bde, p[3])]


def render_region(scene, width: int, height: int):
    """The pixels to render, (x0, y0, x1, y1) with rows from the top as bde-render's
    --crop takes them: the render region (border) when one is set, else the whole image."""
    r = scene.render
    if not r.use_border:
        return 0, 0, width, height
    x0, x1 = round(r.border_min_x * width), round(r.border_max_x * width)
    y0, y1 = height - round(r.border_max_y * height), height - round(r.border_min_y * height)
    return x0, y0, max(x1, x0 + 1), max(y1, y0 + 1)


def planar_depth(distance: np.ndarray, camera: dict, region, width: int, height: int):
    """bde-render's depth (distance along each pixel's ray) as Blender's Depth pass holds
    it: the distance along the camera's axis. Pixels that see nothing keep 1e10."""
    if camera.get("model") == "orthographic":
        return distance
    x0, y0, x1, y1 = region
    tx = np.tan(np.radians(float(camera["angle_x"])) / 2)
    ty = np.tan(np.radians(float(camera["angle_y"])) / 2)
    u = ((np.arange(x0, x1) + 0.5) / width * 2 - 1) * tx
    v = (1 - (np.arange(y0, y1) + 0.5) / height * 2) * ty
    scale = 1 / np.sqrt(1 + u[None, :] ** 2 + v[:, None] ** 2)
    return np.where(distance >= 1e10, distance, distance * scale).astype(np.float32)


class BDERenderEngine(bpy.types.RenderEngine):
    bl_idname = "BDE"
    bl_label = "BDE"
    bl_use_preview = False
    bl_use_postprocess = True
    # BDE reads Blender's own shader nodes: keep the Shader Editor with them, and let the
    # viewport's material preview show them through EEVEE.
    bl_use_shading_nodes_custom = False
    bl_use_eevee_viewport = True

    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        for name, ids, kind, *_ in requested_passes(scene):
            self.register_pass(scene, renderlayer, name, len(ids), ids, kind)

    def render(self, depsgraph):
        try:
            self._render(depsgraph)
        except (tools.BDEError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"BDE: {e}")

    def _render(self, depsgraph):
        bde_render = tools.find_tool("bde-render", properties.tools_folder(bpy.context))
        with tempfile.TemporaryDirectory(prefix="bde-blender-") as folder:
            self.update_stats("", "BDE: exporting the scene")
            feedback = export.Feedback(status=lambda text: self.update_stats("", text),
                                       progress=self.update_progress, cancelled=self.test_break)
            try:
                exported = export.export_scene(depsgraph, folder, feedback=feedback)
            except export.Cancelled:
                return  # Esc while a tool ran for the export
            for warning in exported.warnings:
                self.report({"WARNING"}, f"BDE: {warning}")
            for note in exported.notes:
                self.report({"INFO"}, f"BDE: {note}")
            scene = depsgraph.scene
            region = render_region(scene, exported.width, exported.height)
            command = [bde_render, exported.scene_xml, "-o", exported.image,
                       "--passes", ",".join(p[4] for p in PASSES)]
            if region != (0, 0, exported.width, exported.height):
                command += ["--crop", ",".join(str(v) for v in region)]
                if scene.bde.denoise:
                    self.report({"WARNING"}, "BDE: a render region is rendered without "
                                "denoising (the denoiser takes whole images)")
            done = tools.run_with_progress(
                command, self.update_progress, self.test_break,
                phase_started=lambda phase: self.update_stats(
                    "", f"BDE: {phase} ({exported.surfels} surfels)"))
            if done is None:
                return  # cancelled (Esc)
            image = exr.read_exr(exported.image)
        self._write(scene, image, exported, region)

    def _write(self, scene, image: exr.Exr, exported, region):
        """The region's pixels into Blender's render result (rows bottom first there; with a
        render region, the result's origin is the region's corner)."""
        x0, y0, x1, y1 = region
        w, h = x1 - x0, y1 - y0
        result = self.begin_result(0, 0, w, h)
        layer = result.layers[0]
        rgba = np.ones((h, w, 4), dtype=np.float32)
        for k, channel in enumerate("RGB"):
            rgba[:, :, k] = image.channels[channel]
        layer.passes["Combined"].rect = rgba[::-1].reshape(-1, 4)
        for name, ids, _, _, bde_pass, channels in requested_passes(scene):
            values = np.dstack([image.channels[c] for c in channels])
            if bde_pass == "depth":
                values = planar_depth(values[:, :, 0], exported.camera, region,
                                      exported.width, exported.height)[:, :, None]
            layer.passes[name].rect = np.ascontiguousarray(values[::-1]).reshape(-1, len(ids))
        self.end_result(result)


# Blender's own panels that apply to BDE as well (output size, camera and light data,
# materials, world), the way Cycles and LuxCoreRender list themselves: those EEVEE shows,
# under 3.x's names and EEVEE Next's (4.2 to 4.x: BLENDER_EEVEE_NEXT, EEVEE_NEXT_*_PT_).
_SHARED_PANEL_PREFIXES = ("RENDER_PT_format", "RENDER_PT_frame", "RENDER_PT_output",
                          "RENDER_PT_color_management", "DATA_PT_", "EEVEE_MATERIAL_PT_",
                          "EEVEE_NEXT_MATERIAL_PT_", "MATERIAL_PT_", "EEVEE_WORLD_PT_",
                          "EEVEE_NEXT_WORLD_PT_", "WORLD_PT_")
_EEVEE_IDS = {"BLENDER_EEVEE", "BLENDER_EEVEE_NEXT"}


def _shared_panels():
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if engines is not None and engines & _EEVEE_IDS and \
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

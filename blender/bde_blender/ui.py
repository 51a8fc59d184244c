# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The BDE panel in Render Properties (the thesis's panel, with its Render button)."""

from __future__ import annotations

import bpy


class RENDER_PT_bde(bpy.types.Panel):
    bl_label = "BDE"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    @classmethod
    def poll(cls, context):
        return context.engine == "BDE"

    def draw(self, context):
        s = context.scene.bde
        layout = self.layout
        layout.use_property_split = True
        layout.operator("render.render", text="Render", icon="RENDER_STILL")
        col = layout.column()
        col.prop(s, "illumination")
        sub = col.column()
        sub.enabled = s.illumination == "montecarlo"
        for name in ("samples", "sampler", "max_depth", "sample_emitters", "importance", "roulette",
                     "denoise", "adaptive"):
            sub.prop(s, name)
        adaptive = sub.column()
        adaptive.enabled = s.adaptive
        adaptive.prop(s, "noise_threshold")
        adaptive.prop(s, "min_samples")
        col.prop(s, "antialias")
        col.prop(s, "seed")
        col.prop(s, "exposure")
        col.prop(s, "threads")
        box = layout.box()
        box.label(text="Surfels")
        box.prop(s, "surfel")
        box.prop(s, "surfel_radius_auto")
        row = box.row()
        row.enabled = not s.surfel_radius_auto
        row.prop(s, "surfel_radius")
        box.prop(s, "blend")
        box.prop(s, "density_mode")
        box.prop(s, "density" if s.density_mode == "DENSITY" else "budget")
        box = layout.box()
        box.label(text="Passes")
        row = box.row()
        for name in ("pass_depth", "pass_normal", "pass_albedo"):
            row.prop(s, name)
        box = layout.box()
        box.label(text="Point clouds")
        box.prop(s, "normal_attribute")
        box.prop(s, "normals_k")
        box.prop(s, "normals_orient")


classes = (RENDER_PT_bde,)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)

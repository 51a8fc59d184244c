# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The BDE panel in Render Properties (the thesis's panel, with its Render button)."""

from __future__ import annotations

import bpy


class _BDEPanel:
    """Where every BDE panel sits: Render Properties, with BDE the engine."""

    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    @classmethod
    def poll(cls, context):
        return context.engine == "BDE"


class RENDER_PT_bde(_BDEPanel, bpy.types.Panel):
    bl_label = "BDE"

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


class _BDESubPanel(_BDEPanel):
    bl_parent_id = "RENDER_PT_bde"


class RENDER_PT_bde_surfels(_BDESubPanel, bpy.types.Panel):
    bl_label = "Surfels"

    def draw(self, context):
        s = context.scene.bde
        layout = self.layout
        layout.use_property_split = True
        layout.prop(s, "surfel")
        layout.prop(s, "surfel_radius_auto")
        row = layout.row()
        row.enabled = not s.surfel_radius_auto
        row.prop(s, "surfel_radius")
        layout.prop(s, "blend")
        layout.prop(s, "density_mode")
        layout.prop(s, "density" if s.density_mode == "DENSITY" else "budget")


class RENDER_PT_bde_clouds(_BDESubPanel, bpy.types.Panel):
    """How point clouds in the scene become surfels (the attributes read, the normals
    estimated where they have none)."""

    bl_label = "Point Clouds"

    def draw(self, context):
        s = context.scene.bde
        layout = self.layout
        layout.use_property_split = True
        layout.prop(s, "normal_attribute")
        col = layout.column(heading="Estimated normals")
        col.prop(s, "normals_k")
        col.prop(s, "normals_orient")


class RENDER_PT_bde_passes(_BDESubPanel, bpy.types.Panel):
    bl_label = "Passes"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        s = context.scene.bde
        layout = self.layout
        layout.use_property_split = True
        col = layout.column(heading="Include")
        for name in ("pass_depth", "pass_normal", "pass_albedo"):
            col.prop(s, name)


classes = (RENDER_PT_bde, RENDER_PT_bde_surfels, RENDER_PT_bde_clouds, RENDER_PT_bde_passes)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)

# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""BDE's render settings on every scene (scene.bde), with the scene contract's words as
their tooltips (docs/scene-xml.md), and the add-on's preferences."""

from __future__ import annotations

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, StringProperty


class BDERenderSettings(bpy.types.PropertyGroup):
    illumination: EnumProperty(
        name="Illumination",
        items=[("hard", "Hard shadows", "Point lights with shadow rays, Phong shading, plus the "
                "ambient and emission terms"),
               ("montecarlo", "Monte Carlo", "Global illumination by path tracing"),
               ("unlit", "Unlit", "The cloud's own colours, no lighting")],
        default="hard")
    samples: IntProperty(name="Samples", min=1, max=1 << 20, default=16,
                         description="Paths per pixel in montecarlo")
    sampler: EnumProperty(
        name="Sampler",
        items=[("qmc", "QMC", "A low-discrepancy sequence"),
               ("random", "Random", "Independent random samples"),
               ("deterministic", "Deterministic", "A fixed regular pattern")],
        default="qmc")
    max_depth: IntProperty(name="Max depth", min=0, max=64, default=4,
                           description="The most bounces after the first hit (0 = the first "
                           "hit lit by point lights only, plus its own emission; area lights "
                           "and emissive surfaces are reached by a bounce, so need 1)")
    antialias: BoolProperty(name="Anti-aliasing", default=False,
                            description="4x supersampling (four sub-pixel rays per pixel, averaged)")
    surfel: EnumProperty(
        name="Surfel", items=[("disc", "Disc", "Oriented discs (need normals)"),
                              ("sphere", "Sphere", "Spheres")], default="disc")
    surfel_radius_auto: BoolProperty(
        name="Auto radius", default=True,
        description="Estimate the surfel radius from the spacing of neighbours")
    surfel_radius: FloatProperty(name="Radius", min=1e-6, default=0.01, subtype="DISTANCE",
                                 description="The surfel radius in world units")
    blend: BoolProperty(name="Blend", default=False,
                        description="Blend overlapping surfels seen by camera rays (the "
                        "thesis's section 8.5)")
    sample_emitters: BoolProperty(name="Sample emitters", default=False,
                                  description="Next-event estimation to emissive surfels as "
                                  "well as to point lights (small emitters converge faster)")
    importance: BoolProperty(name="Importance sampling", default=True,
                             description="Bounces drawn from the whole BRDF (glossy lobes too), "
                             "and with emitter sampling both weighted by multiple importance "
                             "sampling; off: cosine bounces only")
    adaptive: BoolProperty(name="Adaptive sampling", default=False,
                           description="Stop a pixel's paths once the relative standard error "
                           "of its mean falls below the noise threshold (as Cycles' noise "
                           "threshold)")
    noise_threshold: FloatProperty(name="Noise threshold", min=1e-6, default=0.01,
                                   description="The relative standard error at which a pixel "
                                   "stops (adaptive sampling)")
    min_samples: IntProperty(name="Min samples", min=1, max=1 << 20, default=16,
                             description="Paths every pixel takes before it may stop")
    denoise: BoolProperty(name="Denoise", default=False,
                          description="Denoise the Monte Carlo estimate (an edge-avoiding "
                          "a-trous filter guided by the first hits' albedo, normal and depth)")
    roulette: BoolProperty(name="Russian roulette", default=False,
                           description="Russian roulette after 3 bounces (unbiased)")
    seed: IntProperty(name="Seed", min=0, default=1,
                      description="The same seed gives the same image whatever the threads")
    exposure: FloatProperty(name="Exposure", min=0.0, default=1.0,
                            description="Multiplies radiance before output")
    threads: IntProperty(name="Threads", min=0, max=1024, default=0,
                         description="0 = all cores")
    density_mode: EnumProperty(
        name="Surfels",
        items=[("DENSITY", "Per area", "A number of surfels per square unit of surface"),
               ("BUDGET", "Total", "A total number of surfels, spread by area")],
        default="DENSITY")
    density: FloatProperty(name="Density", min=1e-6, default=20000.0,
                           description="Surfels per square unit (area-uniform samples)")
    budget: IntProperty(name="Budget", min=1, default=500000,
                        description="Surfels sampled on the scene's meshes, spread by area "
                        "(point clouds keep their own points)")
    pass_depth: BoolProperty(name="Depth", default=False,
                             description="A Depth pass in the render layer (distance along the "
                             "camera's axis, as Blender's; 1e10 where nothing is seen)")
    pass_normal: BoolProperty(name="Normal", default=False,
                              description="A Normal pass in the render layer (world-space "
                              "normals of the first hits, facing the camera)")
    pass_albedo: BoolProperty(name="Albedo", default=False,
                              description="An Albedo pass in the render layer (the first hits' "
                              "diffuse colour), for the compositor's Denoise node")
    normal_attribute: StringProperty(
        name="Normal attribute", default="bde_normal",
        description="The point attribute (a float vector) a point cloud's normals are read "
        "from; then bde_normal and normal are tried; a cloud with none gets normals "
        "estimated by BDE")
    normals_k: IntProperty(name="Neighbours", min=3, max=1024, default=16,
                           description="Neighbours of each point in the normal estimate "
                           "(bde-normals -k) of clouds without normals")
    normals_orient: EnumProperty(
        name="Orient",
        items=[("CAMERA", "Towards the camera", "Each normal turned towards the camera "
                "(bde-normals --orient viewpoint)"),
               ("MST", "Spanning tree", "Consistent over the cloud by a minimum spanning "
                "tree (bde-normals --orient mst; closed objects, slower)"),
               ("NONE", "None", "As the fit gives them (surfels are two-sided, so shading "
                "is the same)")],
        default="CAMERA",
        description="How estimated normals are oriented")


class BDEPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    tools_dir: StringProperty(
        name="BDE tools folder", subtype="DIR_PATH", default="",
        description="Folder holding bde-render and bde-convert (empty: found on PATH, else "
        "in the project's build/tools)")

    def draw(self, context):
        self.layout.prop(self, "tools_dir")


def tools_folder(context) -> str:
    addon = context.preferences.addons.get(__package__)
    folder = addon.preferences.tools_dir if addon else ""
    return bpy.path.abspath(folder) if folder else ""


classes = (BDERenderSettings, BDEPreferences)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.bde = bpy.props.PointerProperty(type=BDERenderSettings)


def unregister():
    del bpy.types.Scene.bde
    for c in reversed(classes):
        bpy.utils.unregister_class(c)

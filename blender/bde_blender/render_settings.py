# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The scene's camera, BDE settings and world as the scene contract's <camera> and
<render> attributes (docs/scene-xml.md)."""

from __future__ import annotations

import numpy as np

from . import conversion as cv


def render_attributes(scene, width: int, height: int, image: str) -> dict:
    """The <render> attributes of the scene's BDE settings, resolution and world."""
    s = scene.bde
    r = {"width": width, "height": height, "surfel": s.surfel,
         "surfel_radius": "auto" if s.surfel_radius_auto else f"{s.surfel_radius:.9g}",
         "AA": str(s.antialias).lower(), "illumination": s.illumination,
         "samples": s.samples, "sampler": s.sampler, "max_depth": s.max_depth,
         "seed": s.seed, "exposure": f"{s.exposure:.9g}", "threads": s.threads,
         "roulette": str(s.roulette).lower(), "sample_emitters": str(s.sample_emitters).lower(),
         "importance": str(s.importance).lower(), "adaptive": str(s.adaptive).lower(),
         "noise_threshold": f"{s.noise_threshold:.9g}", "min_samples": s.min_samples,
         "denoise": str(s.denoise).lower(), "blend": str(s.blend).lower(), "output": image}
    r["ambient"] = cv.triple(world_color(scene))
    return r


def world_color(scene):
    """The world's uniform colour (a Background node's colour x strength, or the plain
    world colour): the contract's ambient environment."""
    world = scene.world
    if world is None:
        return (0.0, 0.0, 0.0)
    if world.use_nodes and world.node_tree:
        for node in world.node_tree.nodes:
            if node.type == "BACKGROUND":
                c, s = node.inputs["Color"].default_value, node.inputs["Strength"].default_value
                return tuple(float(x) * s for x in c[:3])
    return tuple(world.color[:3])


def camera_attributes(scene) -> dict:
    """The <camera> attributes of the scene's camera (position, the point looked at, up,
    clipping, fields of view through view_frame, or the orthographic width, and the lens
    shift)."""
    cam_ob = scene.camera
    if cam_ob is None:
        raise ValueError("the scene has no camera")
    m = np.array(cam_ob.matrix_world, dtype=np.float64)
    rotation = m[:3, :3] / np.linalg.norm(m[:3, :3], axis=0)
    position = m[:3, 3]
    forward = rotation @ np.array([0.0, 0.0, -1.0])
    up = rotation @ np.array([0.0, 1.0, 0.0])
    corners = np.array([tuple(v) for v in cam_ob.data.view_frame(scene=scene)])
    look = position + forward
    cam = {"p_x": position[0], "p_y": position[1], "p_z": position[2],
           "d_x": look[0], "d_y": look[1], "d_z": look[2],
           "up_x": up[0], "up_y": up[1], "up_z": up[2],
           "hither": cam_ob.data.clip_start, "yon": cam_ob.data.clip_end}
    if cam_ob.data.type == "ORTHO":
        cam["model"] = "orthographic"
        cam["ortho_width"] = corners[:, 0].max() - corners[:, 0].min()
    else:
        angle_x, angle_y = cv.camera_angles(corners)
        cam["angle_x"], cam["angle_y"] = angle_x, angle_y
    shift_x, shift_y = cv.camera_shift(corners, scene.render.resolution_x >= scene.render.resolution_y)
    if shift_x or shift_y:
        cam["shift_x"], cam["shift_y"] = shift_x, shift_y
    return {k: (f"{v:.9g}" if isinstance(v, float) or isinstance(v, np.floating) else v)
            for k, v in cam.items()}

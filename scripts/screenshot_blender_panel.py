# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""A picture of the BDE panel in Render Properties, from Blender's real interface under an
X server (Blender draws no interface in background mode):

    BLENDER_USER_SCRIPTS=build/blender_scripts xvfb-run -a -s "-screen 0 1600x1000x24" \\
        blender --factory-startup --addons bde_blender --python \\
        scripts/screenshot_blender_panel.py -- OUT.png
"""

import os
import sys

import bpy

OUT = os.path.abspath(sys.argv[sys.argv.index("--") + 1])
bpy.context.scene.render.engine = "BDE"


def properties_area(window):
    return [a for a in window.screen.areas if a.type == "PROPERTIES"][0]


def show_render_tab():
    area = properties_area(bpy.context.window_manager.windows[0])
    for space in area.spaces:
        if space.type == "PROPERTIES":
            space.context = "RENDER"


def shoot():
    window = bpy.context.window_manager.windows[0]
    with bpy.context.temp_override(window=window, area=properties_area(window)):
        bpy.ops.screen.screenshot_area(filepath=OUT)
    print(f"screenshot_blender_panel: wrote {OUT}")
    bpy.ops.wm.quit_blender()


# The interface exists only once Blender's event loop runs: act from timers.
bpy.app.timers.register(show_render_tab, first_interval=1.0)
bpy.app.timers.register(shoot, first_interval=3.0)

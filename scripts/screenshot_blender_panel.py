# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""A picture of the BDE panel in Render Properties, from Blender's real interface under an
X server (Blender draws no interface in background mode):

    BLENDER_USER_SCRIPTS=build/blender_scripts xvfb-run -a -s "-screen 0 1600x1000x24" \\
        blender --factory-startup --addons bde_blender --python \\
        scripts/screenshot_blender_panel.py -- OUT.png

On a busy machine the interface may take many seconds to come up, and a screenshot taken
on a fixed timer showed the Object tab. So the shot waits until the Properties editor is
on the Render tab and the BDE panel itself has been drawn there twice (once to lay it
out, once more to be sure the frame on screen holds it), with the render engine BDE.
"""

import os
import sys
import time

import bpy

OUT = os.path.abspath(sys.argv[sys.argv.index("--") + 1])
TIMEOUT = 120.0  # seconds before giving up with an error
bpy.context.scene.render.engine = "BDE"
bpy.context.preferences.view.show_splash = False

panel = bpy.types.RENDER_PT_bde
_draw = panel.draw
drawn = {"count": 0}


def counting_draw(self, context):
    _draw(self, context)
    if context.space_data.context == "RENDER":
        drawn["count"] += 1


panel.draw = counting_draw
started = time.monotonic()


WIDTH = 420  # pixels: the panel's labels whole, whatever size the window came up at


def properties_space(window):
    """The Properties editor to shoot: a strip WIDTH pixels wide split off the window's
    largest area (the 3D viewport of the default layout) and made one; the default
    layout's own sidebar is as narrow as the window is small, and cuts the labels."""
    for area in window.screen.areas:
        if area.type == "PROPERTIES" and abs(area.width - WIDTH) <= 2:
            return area, area.spaces.active
    largest = max(window.screen.areas, key=lambda a: a.width * a.height)
    with bpy.context.temp_override(window=window, area=largest):
        bpy.ops.screen.area_split(direction="VERTICAL", factor=WIDTH / largest.width)
    strip = min((a for a in window.screen.areas if a.type == largest.type),
                key=lambda a: a.x)
    strip.type = "PROPERTIES"
    return None, None  # its space exists from the next tick


def step():
    """Runs from a timer until the shot is taken: shows the Render tab, waits for the BDE
    panel to be drawn on it, then takes the shot."""
    window = bpy.context.window_manager.windows[0]
    area, space = properties_space(window)
    if time.monotonic() - started > TIMEOUT:
        print(f"screenshot_blender_panel: error: the BDE panel was not drawn within {TIMEOUT:.0f} s")
        os._exit(1)
    if space is None:
        return 0.5
    if space.context != "RENDER":
        space.context = "RENDER"
        drawn["count"] = 0
    if drawn["count"] < 2 or bpy.context.scene.render.engine != "BDE":
        area.tag_redraw()
        return 0.5
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.screen.screenshot_area(filepath=OUT)
    print(f"screenshot_blender_panel: wrote {OUT} (the Render tab, the BDE panel drawn "
          f"{drawn['count']} times, after {time.monotonic() - started:.1f} s)")
    bpy.ops.wm.quit_blender()
    return None


# The interface exists only once Blender's event loop runs: act from a timer.
bpy.app.timers.register(step, first_interval=0.5)

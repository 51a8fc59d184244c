# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Speed of the Blender add-on (docs/performance.md), in headless Blender:

    BLENDER_USER_SCRIPTS=build/blender_scripts blender -b --factory-startup \
        --addons bde_blender --python scripts/bench_blender.py -- TOOLS_DIR DATA_DIR

1. the export of a 1M-face mesh (a 1000 x 1000 grid) to about a million surfels;
2. the whole F12 of the demo's Cornell-like room rebuilt in Blender (blender_cornell.py).
"""

import os
import sys
import tempfile
import time

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_cornell  # noqa: E402
from bde_blender import export  # noqa: E402

TOOLS, DATA = sys.argv[sys.argv.index("--") + 1:][:2]


def bench_export():
    blender_cornell.clear()
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=1001, y_subdivisions=1001, size=2)
    grid = bpy.context.object
    faces = len(grid.data.polygons)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    bpy.context.scene.collection.objects.link(cam)
    cam.location = (0, 0, 3)
    bpy.context.scene.camera = cam
    bpy.context.scene.bde.density = 250000  # about 1M surfels on the 4 m^2
    depsgraph = bpy.context.evaluated_depsgraph_get()
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        cpu = time.process_time()
        result = export.export_scene(depsgraph, folder)
        wall, python = time.perf_counter() - start, time.process_time() - cpu
    print(f"BENCH export: {faces} faces -> {result.surfels} surfels in {wall:.2f} s "
          f"({python:.2f} s CPU)")


blender_cornell.use_tools(os.path.abspath(TOOLS))
bench_export()
blender_cornell.cornell(DATA, os.path.join(tempfile.gettempdir(), "bde_cornell.png"))
sys.exit(0)

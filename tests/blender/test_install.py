# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The packaged add-on installs and enables as a user does it (Preferences > Add-ons >
Install...):  blender -b --factory-startup --python-exit-code 1 --python test_install.py
-- ZIP SCRATCH_DIR   (BLENDER_USER_SCRIPTS=SCRATCH_DIR, so the user's own stays untouched)."""

import sys
import tomllib
import zipfile

import addon_utils
import bpy

zip_path = sys.argv[sys.argv.index("--") + 1]
# Blender 4.2 and later install it as an extension from its manifest: there, and saying
# what bl_info says (3.x reads that).
with zipfile.ZipFile(zip_path) as z:
    manifest = tomllib.loads(z.read("bde_blender/blender_manifest.toml").decode())
bpy.ops.preferences.addon_install(filepath=zip_path)
addon_utils.enable("bde_blender", default_set=True)
import bde_blender  # noqa: E402
info = bde_blender.bl_info
if (manifest["id"], manifest["name"]) != ("bde_blender", info["name"]) or \
        manifest["version"] != ".".join(map(str, info["version"])) or \
        manifest["type"] != "add-on" or not manifest["blender_version_min"].startswith("4.2"):
    raise AssertionError(f"the manifest {manifest} disagrees with bl_info {info}")
engines = {e.bl_idname for e in bpy.types.RenderEngine.__subclasses__()}
if "BDE" not in engines:
    raise AssertionError(f"the BDE engine is not registered: {engines}")
if not hasattr(bpy.types, "RENDER_PT_bde"):
    raise AssertionError("the BDE panel is not registered")
if "bde_cloud" not in dir(bpy.ops.import_scene):
    raise AssertionError("File > Import > BDE point cloud is missing")
print("install: the zip installs, and registers the engine, the panel and the importer")
sys.exit(0)

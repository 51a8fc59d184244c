#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Packs the Blender add-on (blender/bde_blender) as a zip that Blender installs with
# Edit > Preferences > Add-ons > Install...:  scripts/package_blender_addon.sh [OUT.zip]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/bde_blender.zip}
mkdir -p "$(dirname "$out")"
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
rm -f "$out"
(cd blender && python3 - "$out" <<'PY'
import pathlib, sys, zipfile
out = pathlib.Path(sys.argv[1])
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    # The code, and the manifest Blender 4.2 and later install it as an extension by.
    for f in sorted(pathlib.Path("bde_blender").rglob("*.py")) + [pathlib.Path("bde_blender/blender_manifest.toml")]:
        z.write(f)
print(f"package_blender_addon: wrote {out}", file=sys.stderr)
PY
)

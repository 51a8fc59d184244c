#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The tile pipeline handed to GNU parallel, as docs/distributed.md tells users to: a
# stereo scan (bundled, with invalid points) split into tiles with the halo its 16-NN
# normals need, bde-normals on every tile as parallel jobs (2 at a time), the cores merged:
# byte for byte the normals of bde-normals on the whole cloud.
#   tile_parallel_test.sh BUILD_DIR SOURCE_DIR
set -eu
bin=$1/tools
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "tile_parallel test: $*" >&2; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel is not installed (./setup.sh installs it)"
in=$src/data/table_scene_mug_stereo_textured.pcd

"$bin/bde-tile" split "$in" "$work/tiles" --size 0.2 --knn 16 -q
ls "$work"/tiles/*.bde | parallel -j 2 --halt now,fail=1 "$bin/bde-normals" -q -k 16 --threads 1 {} {}
"$bin/bde-tile" merge "$work/tiles" "$work/merged.pcd" -q
"$bin/bde-normals" -q -k 16 "$in" "$work/whole.pcd"
cmp "$work/whole.pcd" "$work/merged.pcd" || fail "the merged normals differ from the whole cloud's"
echo "tile_parallel test: $(ls "$work"/tiles/*.bde | wc -l) tiles through GNU parallel equal the whole cloud"

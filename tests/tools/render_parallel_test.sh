#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# A render handed to GNU parallel, as docs/distributed.md tells users to: the room with
# the bunny split into 5 tile jobs (scripts/render_parallel.sh, 2 at a time) equals the
# whole render byte for byte, as PNG and as EXR with passes, denoised, through the BVH and
# through one shared k-d tree (KD_TREE=1); and the frames of a
# camera path rendered as parallel jobs equal the same frames rendered one after another.
#   render_parallel_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "render_parallel test: $*" >&2; exit 1; }
command -v parallel >/dev/null || fail "GNU parallel is not installed (./setup.sh installs it)"
export BDE_BIN="$build/tools"

cameras='<camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="37"/>'
scene() {  # $1: the camera element(s)
  cat <<XML
<scene>
  $1
  <render width="64" height="48" illumination="montecarlo" samples="4" max_depth="3"
          AA="true" sample_emitters="true" denoise="true" blend="true"/>
  <object path="$src/data/room.bde"/>
  <object path="$src/data/bun_zipper_res3.ply">
    <transform translate="0.55 -0.1 0.45" rotate="0 0.4 0" scale="3 3 3"/>
  </object>
</scene>
XML
}
scene "$cameras" >"$work/room.xml"

"$BDE_BIN/bde-render" -q "$work/room.xml" -o "$work/whole.png"
"$src/scripts/render_parallel.sh" "$work/room.xml" 5 "$work/tiles.png" -j 2
cmp "$work/whole.png" "$work/tiles.png" || fail "the merged PNG differs from the whole render"

# The k-d tree, built once and shared by every job, gives its own whole render too.
sed 's/<render /<render accelerator="kdtree" /' "$work/room.xml" >"$work/room_kd.xml"
"$BDE_BIN/bde-render" -q "$work/room_kd.xml" -o "$work/whole_kd.png"
KD_TREE=1 "$src/scripts/render_parallel.sh" "$work/room_kd.xml" 4 "$work/tiles_kd.png" -j 2
cmp "$work/whole_kd.png" "$work/tiles_kd.png" || fail "the merged k-d tree PNG differs from its whole render"

"$BDE_BIN/bde-render" -q "$work/room.xml" --passes albedo,noisy,depth -o "$work/whole.exr"
RENDER_OPTIONS="--passes albedo,noisy,depth" \
  "$src/scripts/render_parallel.sh" "$work/room.xml" 3 "$work/tiles.exr" -j 2
cmp "$work/whole.exr" "$work/tiles.exr" || fail "the merged EXR differs from the whole render"

scene '<camera frame="0" p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="37"/>
  <camera frame="2" p_x="0.2" p_z="2.0" d_x="0.55"/>' >"$work/path.xml"
seq 0 2 | parallel -j 2 --halt now,fail=1 \
  "$BDE_BIN/bde-render" -q --threads 1 "$work/path.xml" --frame {} -o "$work/parallel_##.png"
for f in 0 1 2; do
  "$BDE_BIN/bde-render" -q "$work/path.xml" --frame $f -o "$work/serial_##.png"
  cmp "$work/serial_0$f.png" "$work/parallel_0$f.png" || fail "frame $f differs"
done
cmp -s "$work/serial_00.png" "$work/serial_01.png" && fail "the camera did not move"
echo "render_parallel test: tiles and frames through GNU parallel equal the whole renders"

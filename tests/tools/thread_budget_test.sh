#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Every tool holds to --threads for its whole run (docs/architecture.md, "One thread
# budget per process"): with --threads 1 no more than one thread is ever alive in the
# process, counted from inside it by the preloaded census (tests/support/thread_census.c);
# with --threads 2 the phases that are parallel do use two (so the census sees threads at
# all); and both write the same bytes.
#   thread_budget_test.sh BUILD_DIR SOURCE_DIR CENSUS_LIBRARY VIEW(0|1) [PRELOAD...]
# PRELOAD: libraries that must come before the census (the sanitizer runtimes).
set -eu
bin=$1/tools
src=$2
census=$3
view=$4
shift 4
preload=""
for library in "$@"; do preload="$preload$library:"; done
preload="$preload$census"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "thread_budget test: $*" >&2; exit 1; }
checked=0

# peak COMMAND...: runs it under the census and prints the most threads alive at once.
# With inner=1 the command puts the census on its own child.
inner=0
peak() {
    rm -f "$work/census"
    if [ "$inner" -eq 1 ]; then
        "$@" >"$work/stdout" 2>"$work/stderr" || { cat "$work/stderr" >&2; fail "failed: $*"; }
    else
        BDE_THREAD_CENSUS=$work/census LD_PRELOAD=$preload ASAN_OPTIONS=detect_leaks=0 \
            "$@" >"$work/stdout" 2>"$work/stderr" || { cat "$work/stderr" >&2; fail "failed: $*"; }
    fi
    [ -s "$work/census" ] || fail "the census reported nothing for: $*"
    tail -n 1 "$work/census"
}

# budget NAME OUTPUT PARALLEL COMMAND...: the command (whose arguments end with --threads,
# given by this function) writes OUTPUT. PARALLEL is 1 when its work is parallel.
budget() {
    name=$1 output=$2 parallel=$3
    rm -f "$work/one"
    shift 3
    one=$(peak "$@" 1)
    [ "$one" -eq 1 ] || fail "$name --threads 1: $one threads alive at once"
    [ -e "$output" ] && mv "$output" "$work/one"
    two=$(peak "$@" 2)
    if [ "$parallel" -eq 1 ] && [ "$two" -ne 2 ]; then
        fail "$name --threads 2: $two threads alive at once, expected 2"
    fi
    if [ -e "$work/one" ]; then
        cmp "$work/one" "$output" || fail "$name: --threads 1 and --threads 2 wrote different bytes"
    fi
    checked=$((checked + 1))
}

cloud=$src/data/table_scene_mug_stereo_textured.pcd
cat >"$work/scene.xml" <<EOF
<scene>
  <camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1"
          up_z="0" angle_y="37"/>
  <render width="48" height="48" illumination="montecarlo" samples="4" max_depth="2"
          sample_emitters="true" denoise="true"/>
  <object path="$src/data/room.bde"/>
  <object path="$src/data/bun_zipper_res3.ply">
    <transform translate="0.55 -0.1 0.45" scale="3 3 3"/>
  </object>
</scene>
EOF
sed 's|<render |<render accelerator="kdtree" |' "$work/scene.xml" >"$work/kd.xml"

cd "$work"
budget bde-convert out.ply 0 "$bin/bde-convert" -q "$cloud" out.ply --threads
budget bde-info none 0 "$bin/bde-info" "$cloud" --threads
budget "bde-normals --orient mst" out.pcd 1 \
    "$bin/bde-normals" -q -k 16 --orient mst "$cloud" out.pcd --threads
budget "bde-normals --backend flann" out.pcd 1 \
    "$bin/bde-normals" -q -k 16 --backend flann "$cloud" out.pcd --threads
budget "bde-kdbuild (SAH surfel tree)" out.kdt 1 "$bin/bde-kdbuild" -q "$cloud" out.kdt --threads
budget "bde-kdbuild --points" out.kdt 0 "$bin/bde-kdbuild" -q --points "$cloud" out.kdt --threads
# Normals, auto radii, the BVH, the pixels and the denoiser of one render.
budget "bde-render (BVH)" out.exr 1 "$bin/bde-render" -q scene.xml -o out.exr \
    --passes albedo,normal,depth,variance --threads
budget "bde-render (k-d tree)" out.png 1 "$bin/bde-render" -q kd.xml -o out.png --threads
"$bin/bde-render" -q scene.xml --tile 0/2 -o part0.exr
"$bin/bde-render" -q scene.xml --tile 1/2 -o part1.exr
budget "bde-render --merge" out.png 1 "$bin/bde-render" -q --merge part0.exr part1.exr \
    -o out.png --threads
# Its halo's k-NN is parallel; the index names every tile and its point count.
budget "bde-tile split" tiles/tiles.txt 1 "$bin/bde-tile" -q split "$cloud" tiles --size 0.2 \
    --knn 16 --threads
budget "bde-tile merge" out.pcd 0 "$bin/bde-tile" -q merge tiles out.pcd --threads
if [ "$view" -eq 1 ]; then
    # The census goes inside xvfb-run: it counts bde-view's threads, not the X server's.
    inner=1
    budget "bde-view (Mesa, VTK)" out.png 0 xvfb-run -a env LD_PRELOAD="$preload" \
        ASAN_OPTIONS=detect_leaks=0 BDE_THREAD_CENSUS="$work/census" "$bin/bde-view" \
        "$cloud" --screenshot out.png --size 160x120 --threads
    inner=0
fi
echo "thread_budget test: $checked runs held to --threads 1 and wrote what --threads 2 wrote"

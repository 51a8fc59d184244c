#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Renders a scene as N independent jobs that GNU parallel runs, then assembles them:
#   scripts/render_parallel.sh SCENE N OUT [GNU parallel options...]
# For example, on this machine's cores, or over ssh on machines that share the folder:
#   scripts/render_parallel.sh scenes/cornell_mc.xml 8 out/room.png -j 2
#   scripts/render_parallel.sh shot.xml 64 shot.exr --sshlogin 8/node1,8/node2 --workdir "$PWD"
# Each job renders part I of N (bde-render --tile I/N), building the scene's BVH itself
# (a fraction of a second at 500k surfels), and bde-render --merge writes OUT: byte for
# byte what `bde-render SCENE -o OUT` writes (denoised after the merge when the scene asks
# for it). A scene with accelerator="kdtree", whose tree takes seconds to build, can have
# it built once (bde-kdbuild) and shared (--tree): set KD_TREE=1.
# Environment: BDE_BIN, the folder of the bde-* tools (default: found on PATH);
# THREADS, threads per job (default 1: run as many jobs as cores); RENDER_OPTIONS, more
# bde-render options for every job (--samples 64 --seed 3, say); KD_TREE, as above.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '3,6p' "$0" >&2; exit 1; }
scene=$1 parts=$2 out=$3
shift 3
bin=${BDE_BIN:+$BDE_BIN/}
command -v parallel >/dev/null || { echo "render_parallel.sh: GNU parallel is not installed" >&2; exit 1; }

# Parts and the tree in a folder beside OUT (so that machines sharing OUT's folder see them).
work=$(mktemp -d "$(dirname "$out")/.render-parts.XXXXXX")
trap 'rm -rf "$work"' EXIT
tree=()
if [ -n "${KD_TREE:-}" ]; then
  "${bin}bde-kdbuild" -q "$scene" "$work/scene.kdt"
  tree=(--tree "$work/scene.kdt")
fi
# The scene comes first: an option of several values (--passes a,b) would take it.
# shellcheck disable=SC2086  # RENDER_OPTIONS is a list of options
seq 0 $((parts - 1)) | parallel --halt now,fail=1 "$@" \
  "${bin}bde-render" "$scene" -q --threads "${THREADS:-1}" "${tree[@]}" \
  --tile "{}/$parts" -o "$work/part{}.exr" ${RENDER_OPTIONS:-}
"${bin}bde-render" -q --merge "$work"/part*.exr -o "$out"

#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs BDE's libFuzzer targets (fuzz/) under AddressSanitizer and UBSan:
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]   one target
#   scripts/fuzz.sh all SECONDS [libFuzzer options...]      every target, one after another
#   scripts/fuzz.sh regressions                             every kept input once, no fuzzing
# TARGET: bde pcd ply xyz las stream scene_xml light_file surfel_tree surfel_bvh point_tree
#   pfm exr_part.
# Builds build-fuzz/ with clang on first use (FUZZ_BUILD_DIR overrides). The corpus of a
# target grows in build-fuzz/corpus/TARGET, seeded from data/, scenes/ and fuzz/seeds/;
# a finding's input is saved as fuzz/regressions/TARGET/<kind>-<hash>: fix the parser and
# commit the file, which tests/io/fuzz_regressions_test.cpp then reads on every test run.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD=${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}
TARGETS=(bde pcd ply xyz las stream scene_xml light_file surfel_tree surfel_bvh point_tree pfm
  exr_part)

usage() { sed -n '3,6p' "$0" >&2; exit 1; }
[ $# -ge 1 ] || usage

build() {
  if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    mkdir -p "$BUILD"
    CC=clang CXX=clang++ cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DBDE_FUZZ=ON \
      -DBDE_BUILD_TESTS=OFF -DBDE_BUILD_BENCH=OFF -DBDE_BUILD_VIEW=OFF -DBDE_SHARED_LIBS=OFF \
      -DBDE_MAN_PAGES=OFF >"$BUILD/configure.log" 2>&1 ||
      { cat "$BUILD/configure.log"; rm -f "$BUILD/CMakeCache.txt"; exit 1; }
  else
    # A target added since the folder was configured is unknown to make until CMake runs.
    cmake "$BUILD" >"$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
  fi
  cmake --build "$BUILD" -j "$(nproc)" --target "${TARGETS[@]/#/fuzz_}" >/dev/null
}

# Seed files of a target: the bundled data of its format (below 1 MB), scenes, seeds.
seeds() {
  case "$1" in
    bde) find data -maxdepth 1 -name '*.bde' -size -1M ;;
    pcd) find data -maxdepth 1 -name '*.pcd' -size -1M ;;
    stream) find data -maxdepth 1 -size -1M -name '*.[bpx]*' ;;
    ply) find data scenes -name '*.ply' -size -1M ;;
    scene_xml) find scenes -name '*.xml' ;;
  esac
  [ -d "fuzz/seeds/$1" ] && find "fuzz/seeds/$1" -type f
  [ -d "fuzz/regressions/$1" ] && find "fuzz/regressions/$1" -type f
  true
}

run_target() {
  local target=$1 seconds=$2
  shift 2
  local corpus="$BUILD/corpus/$target" found="$ROOT/fuzz/regressions/$target"
  mkdir -p "$corpus" "$found"
  seeds "$target" | while read -r f; do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  echo "fuzz: $target for ${seconds}s" >&2
  # -max_len: clouds and scenes are fuzzed through their headers and first rows. A render
  # part may hold what it claims: 16 kB of ZIP already made merges that peaked at 1.5 GB
  # (its floats, the whole image and passes, the denoiser), near libFuzzer's 2 GB; 4 kB
  # keep a quarter of that.
  local max_len=65536
  [ "$target" = exr_part ] && max_len=4096
  "$BUILD/fuzz/fuzz_$target" "$corpus" -max_total_time="$seconds" -max_len="$max_len" \
    -artifact_prefix="$found/" -print_final_stats=1 "$@" 2>&1 | grep -E "^(stat::|#[0-9]+ +DONE|==|SUMMARY)" || true
  # libFuzzer exits non-zero on a finding; the artifact is in fuzz/regressions.
  if ls "$found" | grep -qE '^(crash|leak|timeout|oom)-'; then
    echo "fuzz: $target: findings in $found" >&2
    return 1
  fi
}

build
case "$1" in
  all)
    [ $# -ge 2 ] || usage
    status=0
    seconds=$2
    shift 2
    for t in "${TARGETS[@]}"; do run_target "$t" "$seconds" "$@" || status=1; done
    exit $status ;;
  regressions)
    status=0
    for t in "${TARGETS[@]}"; do
      files=$(seeds "$t")
      [ -n "$files" ] || continue
      # shellcheck disable=SC2086
      "$BUILD/fuzz/fuzz_$t" $files >/dev/null 2>&1 || { echo "fuzz: $t fails on a kept input" >&2; status=1; }
    done
    exit $status ;;
  *)
    [ $# -ge 2 ] || usage
    printf '%s\n' "${TARGETS[@]}" | grep -qx "$1" || { echo "fuzz: unknown target '$1'" >&2; usage; }
    run_target "$@" ;;
esac

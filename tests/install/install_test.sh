#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Installs the build into a fresh prefix and checks what a user of the installed BDE gets:
# the tools (running from the prefix) and their man pages, exactly the public headers
# (none of them reaching a PCL or VTK header), and examples/ built against the installed
# CMake package only, and one example through pkg-config, each run on bundled data; then
# the Python package, imported from the prefix alone, running examples/python_tour.py.
#   install_test.sh BUILD_DIR SOURCE_DIR [COMPILER_FLAGS [PYTHON]]
# PYTHON: the interpreter command the module was built for (with the sanitizer runtimes
# preloaded in the sanitizer build); empty when the build has no Python module.
set -eu
build=$1
src=$2
flags=${3:-}
python=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }

# The tools and their man pages (bde-view where the build has the viewer).
tools="bde-convert bde-info bde-kdbuild bde-normals bde-render bde-tile"
grep -q '^BDE_BUILD_VIEW:BOOL=ON$' "$build/CMakeCache.txt" && tools="$tools bde-view"
for tool in $tools; do
  [ -x "$prefix/bin/$tool" ] || fail "$tool not installed"
  page="$prefix/share/man/man1/$tool.1"
  [ -s "$page" ] || fail "no man page for $tool"
  grep -q '^\.SH OPTIONS\|^\.SS\|^\.TP' "$page" || fail "the man page of $tool lists no options"
done
"$prefix/bin/bde-convert" "$src/data/bunny.pcd" "$work/bunny.ply" -q || fail "the installed bde-convert does not run"
# bde-normals loads its PCL plug-in (lib/bde/bde-normals-pcl.so) for --compare-pcl.
"$prefix/bin/bde-normals" "$src/data/bunny.pcd" "$work/normals.pcd" --compare-pcl >"$work/normals.log" 2>&1 ||
  { cat "$work/normals.log"; fail "the installed bde-normals --compare-pcl does not run"; }
grep -q "against PCL NormalEstimationOMP: 397 points compared" "$work/normals.log" ||
  { cat "$work/normals.log"; fail "the installed bde-normals did not compare with PCL"; }

# Exactly the public headers of the seven modules, and none includes PCL or VTK.
(cd "$src/modules" && for m in core io geometry kdtree normals render pcl; do (cd "$m/include" && find bde -name '*.h'); done; echo bde/version.h) | sort >"$work/expected"
(cd "$prefix/include" && find . -type f | sed 's|^\./||') | sort >"$work/installed"
diff "$work/expected" "$work/installed" || fail "installed headers differ from the public ones (above)"
# PCL only in the bridge (bde/pcl), which exists to meet it.
if grep -rlE '#include <(pcl|vtk|flann|tinyxml2|png)' "$prefix/include" | grep -v "/bde/pcl/"; then
  fail "a public header includes a private dependency (above)"
fi

# examples/ against the installed package only.
cmake -S "$src/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "configuring examples/ against the prefix failed"; }
grep -q "$prefix/lib/cmake/BDE" "$work/examples/CMakeCache.txt" || fail "BDE was not found in the prefix"
cmake --build "$work/examples" -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building examples/ failed"; }
ex=$work/examples
ldd "$ex/read_cloud" | grep -q "$prefix/lib/libbde_io" || fail "read_cloud does not load the installed libbde_io"

out=$("$ex/read_cloud" "$src/data/bunny.pcd")
echo "$out" | grep -qx "points: 397 (0 invalid dropped)" || fail "read_cloud: $out"
out=$("$ex/estimate_normals" "$src/data/bun_zipper_res3.ply" "$work/normals.ply" 16)
echo "$out" | grep -q "^1889 normals (0 left NaN), oriented in [0-9]* connected parts; queries [0-9.]* s, fit [0-9.]* s$" || fail "estimate_normals: $out"
"$ex/read_cloud" "$work/normals.ply" | grep -qx "fields: x y z nx ny nz curvature intensity confidence" || fail "estimate_normals wrote no normals"
out=$("$ex/query_tree" "$src/data/bunny.pcd" 4)
echo "$out" | grep -q "^4 nearest of point 0: 0 (0) " || fail "query_tree: $out"
echo "$out" | grep -q "points within" || fail "query_tree: $out"
cat >"$work/scene.xml" <<XML
<scene>
  <render width="64" height="48" illumination="unlit"/>
  <object path="$src/data/bun_zipper_res3.ply"><material diffuse="0.8 0.7 0.6"/></object>
</scene>
XML
out=$("$ex/render_scene" "$work/scene.xml" "$work/bunny.png")
echo "$out" | grep -q "^1889 surfels, 64x48 pixels" || fail "render_scene: $out"
[ -s "$work/bunny.png" ] || fail "render_scene wrote no image"
out=$("$ex/pcl_normals" "$src/data/bunny.pcd")
echo "$out" | grep -q "^397 normals from bde::pcl::NormalEstimation, within 0.01 degrees of PCL's at 397$" || fail "pcl_normals: $out"

# pkg-config: one example compiled by hand.
PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --exists bde || fail "pkg-config does not find bde"
# shellcheck disable=SC2046
# shellcheck disable=SC2086
g++ -std=c++17 -O1 $flags -o "$work/read_cloud_pc" "$src/examples/read_cloud.cpp" \
  $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs bde) || fail "compiling with pkg-config failed"
"$work/read_cloud_pc" "$src/data/bunny.pcd" | grep -qx "points: 397 (0 invalid dropped)" || fail "the pkg-config build does not run"

# The Python package: from the prefix only (not build/python), on the installed libraries.
if [ -z "$python" ]; then
  echo "install test: built without the Python module (BDE_BUILD_PYTHON=OFF): not checked"
else
  site=$(ls -d "$prefix"/lib/python3*/dist-packages) || fail "the Python package bde is not installed"
  loaded=$(ldd "$site"/bde/_bde*.so | awk '/libbde_io/ {print $3}')
  [ "$(readlink -f "$loaded")" = "$(readlink -f "$prefix"/lib/libbde_io.so.*.*.*)" ] ||
    fail "bde/_bde loads $loaded, not the installed libbde_io"
  # shellcheck disable=SC2086
  out=$(cd "$work" && PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 $python "$src/examples/python_tour.py" \
    "$src/data/bun_zipper_res3.ply" "$work/tour") || fail "python_tour.py failed: $out"
  echo "$out" | grep -q "^normals of 1889 points in .* 1 connected part(s)" || fail "python_tour.py: $out"
  [ -s "$work/tour/tour.png" ] || fail "python_tour.py wrote no image"
fi
echo "install test: prefix, tools, man pages, headers, 5 examples (CMake) and 1 (pkg-config), the Python package: ok"

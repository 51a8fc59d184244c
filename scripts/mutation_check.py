#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""A small mutation check: plants plausible bugs one at a time into a copy of the tree,
builds it, runs the test suites that should notice, and reports the mutants that every
test let through (survivors). Run before resolving a test issue:

    scripts/mutation_check.py [--build-dir DIR] [--keep]
    scripts/mutation_check.py --check-patterns    # every mutant still plants (the suite runs it)

The copy is the working tree (without build/, out/, .git) under a temporary folder (or
--build-dir), built once; each mutant then costs one incremental build. A refactor that
moves the code a mutant plants into disarms it silently; --check-patterns (a CTest case)
fails then, naming the mutant to update.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

# (name, file, pattern, replacement, test executables that must catch it)
MUTANTS = [
    ("weight exponent ignored", "modules/normals/src/normal_estimation.cpp",
     r"const double r = o\.weightExponent;", "const double r = 0;", ["bde_normals_tests"]),
    ("point centring ignored (centroid used)", "modules/normals/src/normal_estimation.cpp",
     r"o\.centering == Centering::Centroid \?", "true ?", ["bde_normals_tests"]),
    ("min_dist ignored", "modules/normals/src/normal_estimation.cpp",
     r"if \(d2 < minD2\) return false;", "", ["bde_normals_tests"]),
    ("Phong lobe normalised as (phong + 2) / 2 pi", "modules/render/src/shading.h",
     r"\(m\.phong \+ 8\) / \(8 \* kPi\)", "(m.phong + 2) / (2 * kPi)",
     ["bde_render_tests"]),
    ("roulette survivors not divided by q", "modules/render/src/integrator.h",
     r"beta /= q;", "", ["bde_render_tests"]),
    ("the emitter's own cosine dropped", "modules/render/src/integrator.h",
     r"cosY = std::abs\(nj\.dot\(wi\)\)", "cosY = 1.0f", ["bde_render_tests"]),
    ("sRGB decoded as a 2.2 gamma", "modules/core/include/bde/core/color.h",
     r"return v <= 0\.04045f \? v / 12\.92f : std::pow\(\(v \+ 0\.055f\) / 1\.055f, 2\.4f\);",
     "return std::pow(v, 2.2f);", ["bde_render_tests"]),
    ("exposure ignored in Monte Carlo and hard shading", "modules/render/src/renderer.cpp",
     r"\(rs\.exposure / float\(count\)\) \* sum", "(1.0f / float(count)) * sum",
     ["bde_render_tests"]),
    ("bounces uniform over the hemisphere but weighted as cosine", "modules/render/src/shading.h",
     r"(?s)const float r = std::sqrt\(u1\), phi = 2 \* kPi \* u2;(.*?)"
     r"std::sqrt\(std::max\(0\.0f, 1 - u1\)\) \* n;",
     r"const float r = std::sqrt(1 - u1 * u1), phi = 2 * kPi * u2;\1u1 * n;",
     ["bde_render_tests"]),
    ("overlapping emitters not divided by their cover", "modules/render/src/integrator.h",
     r"const float cover = float\(emitterCover\(s, e, y\)\);", "const float cover = 1.0f;",
     ["bde_render_tests"]),
    ("AA's 2 x 2 grid collapsed to the pixel centre", "modules/render/src/renderer.cpp",
     r"dx = 0\.25f \+ 0\.5f \* float\(i % 2\)", "dx = 0.5f", ["bde_render_tests"]),
    ("sphere surfels shaded with an unnormalised normal", "modules/render/src/integrator.h",
     r"f\.n = \(f\.p - Eigen::Map<const Vec>\(&s\.positions\(\)\[3 \* i\]\)\)\.normalized\(\);",
     "f.n = (f.p - Eigen::Map<const Vec>(&s.positions()[3 * i])) * 1.5f;", ["bde_render_tests"]),
    ("the deterministic sampler off its grid", "modules/render/src/sampler.h",
     r"if \(d == 0\) return \(float\(index_ % side\) \+ 0\.5f\)",
     "if (d == 0) return (float(index_ % side) + 0.25f)", ["bde_render_tests"]),
    ("yon along each ray instead of the view direction", "modules/render/src/camera.cpp",
     r"tMax = desc_\.yon / c;", "tMax = desc_.yon;", ["bde_render_tests"]),
    ("normals transformed as points (no inverse transpose)", "modules/render/src/render_scene.cpp",
     r"world\.linear\(\)\.inverse\(\)\.transpose\(\) \*", "world.linear() *",
     ["bde_render_tests"]),
    ("auto radii over the whole cloud, not per object", "modules/render/src/render_scene.cpp",
     r"if \(!cloud\.hasObjectIndex\(\) \|\| cloud\.objects\.size\(\) <= 1\) \{",
     "if (true) {", ["bde_render_tests"]),
    ("bde-render's min_dist not passed to the estimation", "modules/render/src/render_scene.cpp",
     r"no\.minDistance = rs\.minDistance;", "", ["bde_render_tests"]),
    ("bde-normals --weight-exponent not passed on", "tools/bde-normals/main.cpp",
     r"n\.weightExponent = o\.weightExponent;", "", ["bde_tools_tests"]),
    ("bde-normals --centre not passed on", "tools/bde-normals/main.cpp",
     r'o\.centre == "point" \?', 'false ?', ["bde_tools_tests"]),
    ("PCL's padding field read as a value", "modules/io/src/pcd.cpp",
     r'f\.count == 1 \|\| f\.name == "_" \? f\.name', 'f.count == 1 ? f.name',
     ["bde_io_tests"]),
    ("shadow rays to a point light run past it", "modules/render/src/integrator.h",
     r"leaveEpsilon\(f\) / d, 1\.0f - kShortOfLight\)", "leaveEpsilon(f) / d, 1e30f)",
     ["bde_render_tests"]),
    ("big-endian PLY list counts read unswapped", "modules/io/src/ply.cpp",
     r"\+ pos, p\.countType, bigEndian\);", "+ pos, p.countType, false);", ["bde_io_tests"]),
    ("the seed attribute ignored", "modules/io/src/scene_xml.cpp",
     r"r\.seed = std::uint64_t\(p\.integer\(e, a, 0, \(1LL << 62\)\)\);",
     "p.integer(e, a, 0, (1LL << 62));", ["bde_render_tests"]),
]


def unplanted(root):
    """The mutants whose pattern does not match their file exactly once, with the count."""
    out = []
    for name, path, pattern, _, _ in MUTANTS:
        with open(os.path.join(root, path)) as f:
            count = len(re.findall(pattern, f.read()))
        if count != 1:
            out.append((name, path, count))
    return out


def run(cmd, cwd, quiet=True):
    return subprocess.run(cmd, cwd=cwd, shell=True, capture_output=quiet, text=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default="")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--check-patterns", action="store_true",
                    help="only check that every mutant's pattern matches its file once")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if args.check_patterns:
        missing = unplanted(root)
        for name, path, count in missing:
            print(f"mutation_check: '{name}': its pattern matches {path} {count} times, "
                  "expected once (update the mutant)")
        print(f"mutation_check: {len(MUTANTS) - len(missing)} of {len(MUTANTS)} mutants plant")
        sys.exit(1 if missing else 0)
    work = args.build_dir or tempfile.mkdtemp(prefix="bde-mutants-")
    src = os.path.join(work, "src")
    if not os.path.exists(src):
        shutil.copytree(root, src, ignore=shutil.ignore_patterns("build", "out", ".git"))
    build = os.path.join(work, "build")
    if run(f"cmake -S {src} -B {build} -DCMAKE_BUILD_TYPE=Release -DBDE_BUILD_BENCH=OFF",
           work).returncode != 0:
        sys.exit("mutation_check: configure failed")
    targets = sorted({t for m in MUTANTS for t in m[4]} |
                     {"bde-render", "bde-normals", "bde-kdbuild", "bde-convert", "bde-info"})
    print(f"mutation_check: building the unmutated copy in {build}", file=sys.stderr)
    if run(f"cmake --build {build} -j2 --target {' '.join(targets)}", work).returncode != 0:
        sys.exit("mutation_check: the unmutated copy does not build")
    survivors = []
    for name, path, pattern, replacement, tests in MUTANTS:
        file = os.path.join(src, path)
        original = open(file).read()
        mutated, count = re.subn(pattern, replacement, original, count=1)
        if count != 1:
            print(f"  {name}: pattern not found in {path} (update the mutant)")
            survivors.append(name + " (not planted)")
            continue
        open(file, "w").write(mutated)
        try:
            built = run(f"cmake --build {build} -j2 --target {' '.join(targets)}", work)
            if built.returncode != 0:
                print(f"  {name}: does not compile (update the mutant)")
                survivors.append(name + " (not compiled)")
                continue
            failed = [t for t in tests
                      if run(f"{build}/tests/{t} --gtest_brief=1 --gtest_fail_fast", work).returncode != 0]
            print(f"  {name}: {'caught by ' + ', '.join(failed) if failed else 'SURVIVED'}")
            if not failed:
                survivors.append(name)
        finally:
            open(file, "w").write(original)
    run(f"cmake --build {build} -j2 --target {' '.join(targets)}", work)
    print(f"mutation_check: {len(MUTANTS) - len(survivors)} of {len(MUTANTS)} mutants caught"
          + (f"; survivors: {'; '.join(survivors)}" if survivors else ""))
    if not args.keep and not args.build_dir:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if survivors else 0)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""BDE's Python module against the libraries a Python user would reach for instead, in
one run, interleaved, medians of --repeat runs; ratio = peer time / ours (above 1: BDE
is faster). Cases, on a scan-ordered real cloud (the bundled bunny scan tiled into a grid
of copies, about 1.15M points, in the scanner's order):

  read      bde.read against open3d.io.read_point_cloud (binary PCD with normals)
  normals   bde.estimate_normals against Open3D's estimate_normals (k = 16), and how
            many normals agree within 0.01 degrees (sign ignored: Open3D orients its own)
  knn       PointTree.knn against scipy.spatial.cKDTree.query (k = 16, every point a query)
  radius    PointTree.radius against cKDTree.query_ball_point (every 10th point)

No ray-casting case: Debian's python3-open3d 0.16 RaycastingScene returns no hit at all,
even for one ray straight at one triangle (checked), and no other Python ray caster is
packaged; bde-bench rays compares the surfel tree with Embree 3 in C++.

Threads: every case at --threads (default: all cores) for both sides; Open3D and scipy
take OMP_NUM_THREADS / workers. Needs python3-open3d and python3-scipy (setup.sh installs
them). Usage: bench_python.py DATA_DIR [--copies N] [--repeat R] [--threads T]"""

import argparse
import os
import statistics
import sys
import tempfile
import time

import numpy as np


def parse():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="BDE's data/ folder (bun_zipper.ply)")
    p.add_argument("--copies", type=int, default=32, help="tiled copies of the scan (32: 1.15M points)")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--threads", type=int, default=os.cpu_count())
    return p.parse_args()


def median_times(cases, repeat):
    """Runs each (name, function) `repeat` times, interleaved; returns name -> median s."""
    times = {name: [] for name, _ in cases}
    results = {}
    for _ in range(repeat):
        for name, run in cases:
            start = time.perf_counter()
            results[name] = run()
            times[name].append(time.perf_counter() - start)
    return {name: statistics.median(t) for name, t in times.items()}, results


def tiled_scan(bde, data, copies):
    """The bunny scan tiled side by side, each copy in the scanner's order."""
    points = bde.read(os.path.join(data, "bun_zipper.ply")).positions
    size = points.max(axis=0) - points.min(axis=0)
    side = int(np.ceil(np.sqrt(copies)))
    offsets = [np.float32([(i % side) * size[0] * 1.1, (i // side) * size[1] * 1.1, 0]) for i in range(copies)]
    return np.concatenate([points + o for o in offsets])


def row(name, ours, theirs, peer, note=""):
    print(f"{name:<10} {ours:9.3f} s  {peer:<34} {theirs:9.3f} s  {theirs / ours:6.2f}x  {note}")


def main():
    args = parse()
    os.environ["OMP_NUM_THREADS"] = str(args.threads)  # before Open3D loads its OpenMP
    import bde
    import open3d as o3d
    from scipy.spatial import cKDTree

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    points = tiled_scan(bde, args.data, args.copies)
    n, t = len(points), args.threads
    print(f"bench_python: {n} scan-ordered points ({args.copies} copies of bun_zipper), {t} thread(s), "
          f"median of {args.repeat}; ratio = peer / BDE")
    print(f"{'case':<10} {'BDE':>11}  {'peer':<34} {'time':>11}  ratio")

    normals, _ = bde.estimate_normals(points, k=16, threads=t)
    with tempfile.TemporaryDirectory() as tmp:
        pcd = os.path.join(tmp, "scan.pcd")
        bde.write(bde.Cloud(points, normals=normals), pcd)
        times, _ = median_times([("bde", lambda: bde.read(pcd)),
                                 ("o3d", lambda: o3d.io.read_point_cloud(pcd))], args.repeat)
        row("read", times["bde"], times["o3d"], "open3d.io.read_point_cloud")

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points.astype(np.float64)))

    def open3d_normals():
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
        return np.asarray(cloud.normals)

    times, results = median_times([("bde", lambda: bde.estimate_normals(points, k=16, threads=t)[0]),
                                   ("o3d", open3d_normals)], args.repeat)
    cosine = np.abs((results["bde"].astype(np.float64) * results["o3d"]).sum(axis=1))
    agree = [100 * np.mean(cosine >= np.cos(np.radians(a))) for a in (0.01, 1)]
    row("normals", times["bde"], times["o3d"], "Open3D estimate_normals (KNN 16)",
        f"{agree[0]:.1f}% within 0.01 deg, {agree[1]:.1f}% within 1 deg")

    tree_bde, tree_scipy = bde.PointTree(points), cKDTree(points)
    times, results = median_times([("bde", lambda: tree_bde.knn(points, k=16, threads=t)),
                                   ("scipy", lambda: tree_scipy.query(points, k=16, workers=t))], args.repeat)
    same = np.mean(np.all(results["bde"][0] == results["scipy"][1], axis=1))
    row("knn", times["bde"], times["scipy"], "scipy cKDTree.query (k 16)", f"{100 * same:.2f}% identical rows")

    queries = points[::10]
    radius = 0.002
    times, results = median_times([("bde", lambda: tree_bde.radius(queries, radius, threads=t)),
                                   ("scipy", lambda: tree_scipy.query_ball_point(queries, radius, workers=t))],
                                  args.repeat)
    counts_equal = np.mean([len(a) == len(b) for a, b in zip(results["bde"][0], results["scipy"])])
    row("radius", times["bde"], times["scipy"], f"scipy query_ball_point (r {radius})",
        f"{100 * counts_equal:.2f}% equal counts")


if __name__ == "__main__":
    sys.exit(main())

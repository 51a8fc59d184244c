# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""What the Python tests share: the paths CTest passes, running BDE's tools, temporary
folders, and a random cloud with every attribute."""

import os
import subprocess
import tempfile
import unittest

import numpy as np

DATA = os.environ.get("BDE_TEST_DATA_DIR", "")
TOOLS = os.environ.get("BDE_TEST_TOOLS_DIR", "")
if not DATA or not TOOLS:
    raise SystemExit("run through ctest: BDE_TEST_DATA_DIR and BDE_TEST_TOOLS_DIR are not set")


def data(name):
    return os.path.join(DATA, name)


def tool(name, *args):
    """Runs a BDE tool; fails the test with its stderr unless it exits 0."""
    done = subprocess.run([os.path.join(TOOLS, name), *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"{name} {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self._dir = tempfile.TemporaryDirectory(prefix="bde-python-")
        self.dir = self._dir.name

    def tearDown(self):
        self._dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)


def random_cloud(bde, n=500, seed=3):
    """A cloud with every attribute BDE files hold (two objects, float and double extras)."""
    rng = np.random.default_rng(seed)
    normals = rng.normal(size=(n, 3)).astype(np.float32)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    cloud = bde.Cloud(
        rng.uniform(-1, 1, size=(n, 3)),
        normals=normals,
        colors=rng.integers(0, 256, size=(n, 3)),
        radii=rng.uniform(0.01, 0.02, size=n),
        curvature=rng.uniform(0, 0.3, size=n),
        intensity=rng.uniform(0, 1000, size=n),
        object_index=(np.arange(n) >= n // 2),  # sorted: BDE files group points by object
    )
    cloud.extras["confidence"] = rng.uniform(0, 1, size=n).astype(np.float32)
    cloud.extras["gps_time"] = 1.3e9 + rng.uniform(0, 100, size=n)  # float64: stays double
    cloud.objects = [bde.CloudObject("left"), bde.CloudObject("right", material=bde.Material(diffuse=(1, 0, 0)))]
    return cloud


def brute_force_knn(points, query, k):
    d = ((points.astype(np.float64) - query) ** 2).sum(axis=1)
    order = np.argsort(d, kind="stable")[:k]
    return order, d[order]

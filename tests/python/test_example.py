# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""examples/python_tour.py runs end to end and writes what it says."""

import os
import subprocess
import sys
import unittest

import numpy as np

import bde
from support import TempDirTest, data

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python_tour.py")


class Tour(TempDirTest):
    def test_the_tour_writes_oriented_normals_and_two_images(self):
        done = subprocess.run([sys.executable, EXAMPLE, data("bun_zipper.ply"), self.dir],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("1 connected part(s)", done.stdout)
        cloud = bde.read(self.path("bunny_normals.ply"))
        self.assertEqual(len(cloud), 35947)
        normals, _ = bde.estimate_normals(cloud.positions, k=16)
        bde.orient_mst(cloud.positions, normals)
        np.testing.assert_array_equal(cloud.normals, normals)
        self.assertEqual(bde.read_image(self.path("tour.png")).shape, (240, 320, 3))
        depth = bde.read_image(self.path("tour_depth.png"))
        self.assertEqual(depth.shape, (120, 160, 3))
        self.assertGreater(np.count_nonzero(depth[..., 0]), 0.2 * depth[..., 0].size)


if __name__ == "__main__":
    unittest.main()

# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The GIL is released while BDE works: another Python thread runs during a long call."""

import sys
import threading
import time
import unittest

import numpy as np

import bde


class GilReleased(unittest.TestCase):
    def ticks_during(self, work):
        """Times at which a second Python thread ran while `work` ran in this one."""
        ticks, stop = [], threading.Event()

        def ticker():
            while not stop.is_set():
                ticks.append(time.monotonic())
                time.sleep(0.001)

        thread = threading.Thread(target=ticker)
        thread.start()
        time.sleep(0.05)
        start = time.monotonic()
        work()
        end = time.monotonic()
        stop.set()
        thread.join()
        self.assertGreater(end - start, 0.1, "the work must be long enough to tell")
        # With the GIL held the ticker could only run at the call's ends.
        margin = 0.02
        return [t for t in ticks if start + margin < t < end - margin]

    def test_normals_queries_and_rays_let_python_threads_run(self):
        sys.setswitchinterval(0.001)
        rng = np.random.default_rng(0)
        points = rng.uniform(-1, 1, (400_000, 3)).astype(np.float32)
        tree = bde.PointTree(points)
        normals = rng.normal(size=(20000, 3)).astype(np.float32)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        surfels = bde.SurfelTree(points[:20000], normals, 0.05)
        directions = rng.normal(size=(1_000_000, 3)).astype(np.float32)
        for name, work in [
            ("estimate_normals", lambda: bde.estimate_normals(points, k=16, threads=1)),
            ("PointTree.knn", lambda: tree.knn(points, k=16, threads=1)),
            ("SurfelTree.intersect", lambda: surfels.intersect(np.zeros(3, np.float32), directions, threads=1)),
        ]:
            with self.subTest(call=name):
                self.assertGreater(len(self.ticks_during(work)), 5)


if __name__ == "__main__":
    unittest.main()

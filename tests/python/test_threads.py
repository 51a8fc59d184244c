# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The GIL is released while BDE works: another Python thread runs during a long call.
And every call holds to its thread budget (docs/architecture.md): with threads=1, or
bde.set_threads(1), no more than one thread is ever alive in the process, counted from
inside it by the preloaded census (tests/support/thread_census.c)."""

import os
import subprocess
import sys
import tempfile
import textwrap
import threading
import time
import unittest

import numpy as np

import bde
from support import data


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


# Each snippet runs alone in a fresh interpreter (the census counts a whole process).
SETUP = """
import numpy as np, bde
rng = np.random.default_rng(0)
points = rng.uniform(-1, 1, (60000, 3)).astype(np.float32)
normals = np.tile(np.float32([0, 0, 1]), (60000, 1))
directions = rng.normal(size=(20000, 3)).astype(np.float32)
"""
CALLS = {
    "estimate_normals": "bde.estimate_normals(points, k=16, threads={n})",
    "estimate_normals_at": "bde.estimate_normals_at(points[:9000], points, k=16, threads={n})",
    "orient_mst": "bde.set_threads({n}); bde.orient_mst(points, normals.copy())",
    "PointTree": "bde.set_threads({n}); bde.PointTree(points).knn(points, k=8, threads={n})",
    "PointTree.radius": "bde.PointTree(points).radius(points[:5000], 0.05, threads={n})",
    "SurfelBvh": "bde.set_threads({n}); t = bde.SurfelBvh(points, normals, 0.01); "
                 "t.intersect(np.zeros(3, np.float32), directions, threads={n}); "
                 "t.occluded(np.zeros(3, np.float32), directions, threads={n})",
    "SurfelTree": "bde.set_threads({n}); bde.SurfelTree(points, normals, 0.01)",
    "surfel_radii": "bde.set_threads({n}); bde.surfel_radii(points)",
    "render": "s = bde.Scene.read({scene!r}); s.render.threads = {n}; bde.render(s)",
    "denoise": "s = bde.Scene.read({scene!r}); s.render.threads = 1; r = bde.render(s); "
               "bde.set_threads({n}); bde.denoise(r.passes['noisy'], {{k: r.passes[k] for k "
               "in ['albedo', 'normal', 'depth', 'variance']}})",
}
SCENE = """<scene>
  <camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1"
          up_z="0" angle_y="37"/>
  <render width="40" height="40" illumination="montecarlo" samples="4" max_depth="2"
          sample_emitters="true" denoise="true" passes="albedo normal depth variance noisy"/>
  <object path="{room}"/>
  <object path="{bunny}"><transform translate="0.55 -0.1 0.45" scale="3 3 3"/></object>
</scene>"""


class ThreadBudget(unittest.TestCase):
    def peak(self, code):
        """The most threads alive at once in a fresh interpreter running SETUP and code."""
        census = os.environ["BDE_TEST_THREAD_CENSUS"]
        preload = ":".join(p for p in [os.environ.get("BDE_TEST_PRELOAD", ""), census] if p)
        with tempfile.TemporaryDirectory(prefix="bde-census-") as folder:
            out = os.path.join(folder, "census")
            env = dict(os.environ, LD_PRELOAD=preload, BDE_THREAD_CENSUS=out,
                       OPENBLAS_NUM_THREADS="1", ASAN_OPTIONS="detect_leaks=0")
            done = subprocess.run([sys.executable, "-c", SETUP + textwrap.dedent(code)], env=env,
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(out) as f:
                return int(f.read().split()[-1])

    def test_every_call_holds_to_one_thread_and_uses_two_when_given_them(self):
        with tempfile.TemporaryDirectory(prefix="bde-census-") as folder:
            scene = os.path.join(folder, "scene.xml")
            with open(scene, "w") as f:
                f.write(SCENE.format(room=data("room.bde"), bunny=data("bun_zipper_res3.ply")))
            for name, call in CALLS.items():
                with self.subTest(call=name):
                    self.assertEqual(self.peak(call.format(n=1, scene=scene)), 1)
                    self.assertEqual(self.peak(call.format(n=2, scene=scene)), 2)

    def test_set_threads_is_the_budget_a_call_without_threads_runs_on(self):
        before = bde.threads()
        try:
            bde.set_threads(1)
            self.assertEqual(bde.threads(), 1)
            bde.set_threads(0)  # leaves it
            self.assertEqual(bde.threads(), 1)
        finally:
            bde.set_threads(before)
        with self.assertRaisesRegex(ValueError, "threads: expected 0"):
            bde.set_threads(-1)


if __name__ == "__main__":
    unittest.main()

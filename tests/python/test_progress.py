# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""progress= callbacks: rising fractions from 0 to 1 per phase, on the calling thread;
an exception the callback raises comes out of the call, the work itself complete."""

import threading
import unittest

import numpy as np

import bde
from support import TempDirTest, data


class Reports:
    def __init__(self):
        self.calls, self.threads = [], set()

    def __call__(self, fraction, phase):
        self.calls.append((phase, fraction))
        self.threads.add(threading.get_ident())

    def phases(self):
        return list(dict.fromkeys(phase for phase, _ in self.calls))

    def fractions(self, phase):
        return [f for p, f in self.calls if p == phase]


class Progress(TempDirTest):
    def assertRisesToOne(self, fractions):
        self.assertGreaterEqual(len(fractions), 2)
        self.assertEqual(fractions[0], 0.0)
        self.assertEqual(fractions[-1], 1.0)
        self.assertTrue(all(a <= b for a, b in zip(fractions, fractions[1:])))

    def test_each_long_call_reports_its_phases_on_the_calling_thread(self):
        reports = Reports()
        cloud = bde.read(data("bun_zipper.ply"), progress=reports)
        normals, _ = bde.estimate_normals(cloud.positions, progress=reports)
        bde.orient_mst(cloud.positions, normals, progress=reports)
        cloud.normals = normals
        bde.write(cloud, self.path("bunny.ply"), progress=reports)
        self.assertEqual(reports.phases(), ["reading", "normals", "orienting", "writing"])
        for phase in reports.phases():
            self.assertRisesToOne(reports.fractions(phase))
        self.assertEqual(reports.threads, {threading.get_ident()})

    def test_a_render_reports_the_phases_that_happen(self):
        scene = bde.Scene()
        scene.render.width, scene.render.height = 32, 24
        scene.add_object(bde.read(data("bun_zipper_res3.ply")))  # no normals, radius auto
        reports = Reports()
        bde.render(scene, progress=reports)
        self.assertEqual(reports.phases(), ["normals", "radii", "tree", "rendering"])
        self.assertRisesToOne(reports.fractions("rendering"))

    def test_an_exception_in_the_callback_is_raised_after_the_work(self):
        calls = []

        def fail(fraction, phase):
            calls.append(fraction)
            raise KeyboardInterrupt("stop")

        points = bde.read(data("bun_zipper.ply")).positions
        with self.assertRaises(KeyboardInterrupt):
            bde.estimate_normals(points, progress=fail)
        self.assertEqual(calls, [0.0])  # no report after the first failure
        normals, _ = bde.estimate_normals(points)  # and nothing is left broken
        self.assertFalse(np.isnan(normals).all())


if __name__ == "__main__":
    unittest.main()

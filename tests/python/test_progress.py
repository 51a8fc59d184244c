# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""progress= callbacks: rising fractions from 0 to 1 per phase, on the calling thread;
an exception the callback raises stops the work and comes out of the call, and so does
Ctrl-C (SIGINT), with or without a callback."""

import signal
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

    def test_an_exception_in_the_callback_stops_the_work_at_once(self):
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

    def interrupted_midway(self, call):
        """Runs call(progress) with a progress that sends SIGINT to this (the main) thread at
        its first report strictly inside a phase, as Ctrl-C would; asserts that the call
        raised KeyboardInterrupt and returns (the reports, the interrupted one). (To the
        thread, not the process: the kernel could hand a process's signal to an OpenMP
        thread, whose handler might run late.)"""
        reports, sent = Reports(), []

        def interrupt(fraction, phase):
            reports(fraction, phase)
            if 0 < fraction < 1 and not sent:
                sent.append((phase, fraction))
                signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)

        with self.assertRaises(KeyboardInterrupt):
            call(interrupt)
        self.assertTrue(sent, "no report inside a phase to interrupt at")
        return reports, sent[0]

    def test_ctrl_c_stops_a_long_call_before_it_ends(self):
        rng = np.random.default_rng(1)
        points = rng.uniform(-1, 1, (400_000, 3)).astype(np.float32)
        normals = np.tile(np.float32([0, 0, 1]), (len(points), 1))
        scene = bde.Scene()
        scene.render.width, scene.render.height = 256, 256
        scene.add_object(bde.read(data("bun_zipper_res3.ply")))
        for name, call in [
            ("estimate_normals", lambda p: bde.estimate_normals(points, progress=p)),
            ("orient_mst", lambda p: bde.orient_mst(points, normals.copy(), progress=p)),
            ("render", lambda p: bde.render(scene, progress=p)),
        ]:
            with self.subTest(call=name):
                reports, interrupted = self.interrupted_midway(call)
                # Stopped there: no report after it, not even the end of its phase.
                self.assertEqual(reports.calls[-1], interrupted)
        normals, _ = bde.estimate_normals(points[:1000])  # and nothing is left broken
        self.assertFalse(np.isnan(normals).all())

    def test_ctrl_c_stops_a_long_batch_of_queries(self):
        # No progress here: the queries run in blocks, and the signal handlers between them.
        rng = np.random.default_rng(2)
        points = rng.uniform(-1, 1, (200_000, 3)).astype(np.float32)
        tree = bde.PointTree(points)
        queries = rng.uniform(-1, 1, (4_000_000, 3)).astype(np.float32)
        timer = threading.Timer(0.05, signal.pthread_kill, (threading.main_thread().ident, signal.SIGINT))
        got = None
        timer.start()
        try:
            got = tree.knn(queries, k=32)
        except KeyboardInterrupt:
            pass
        timer.join()
        # Raised by the call itself: its result was never assigned.
        self.assertIsNone(got)


if __name__ == "__main__":
    unittest.main()

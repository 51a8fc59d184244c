# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""bde.PointTree against brute force; bde.SurfelTree and bde.SurfelBvh against rays worked out in closed
form and by brute force over every disc."""

import unittest

import numpy as np

import bde
from support import TempDirTest, brute_force_knn, data, tool


class PointTreeQueries(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(7)
        self.points = rng.uniform(-1, 1, size=(5000, 3)).astype(np.float32)
        self.queries = rng.uniform(-1.2, 1.2, size=(300, 3)).astype(np.float32)
        self.tree = bde.PointTree(self.points)

    def test_knn_is_brute_force(self):
        indices, sq = self.tree.knn(self.queries, k=10)
        self.assertEqual(indices.shape, (300, 10))
        self.assertEqual(indices.dtype, np.int64)
        for q, row, dist in zip(self.queries, indices, sq):
            expected, expected_sq = brute_force_knn(self.points, q, 10)
            np.testing.assert_array_equal(row, expected)
            np.testing.assert_allclose(dist, expected_sq, rtol=1e-5, atol=1e-7)

    def test_one_query_gives_one_row_and_missing_neighbours_are_marked(self):
        indices, sq = self.tree.knn(self.points[42], k=3)
        self.assertEqual(indices.shape, (3,))
        self.assertEqual(indices[0], 42)
        self.assertEqual(sq[0], 0)
        small = bde.PointTree(self.points[:2])
        indices, sq = small.knn(self.points[0], k=4)
        np.testing.assert_array_equal(indices, [0, 1, -1, -1])
        self.assertTrue(np.isinf(sq[2:]).all())

    def test_radius_is_brute_force(self):
        indices, sq = self.tree.radius(self.queries, 0.2)
        self.assertEqual(len(indices), 300)
        for q, found, dist in zip(self.queries, indices, sq):
            d = ((self.points.astype(np.float64) - q) ** 2).sum(axis=1)
            self.assertEqual(set(found.tolist()), set(np.flatnonzero(d < 0.04).tolist()))
            self.assertTrue(np.all(np.diff(dist) >= 0))  # closest first
        one, _ = self.tree.radius(self.points[0], 0.1)
        self.assertEqual(one[0], 0)

    def test_nan_points_are_not_indexed(self):
        points = self.points.copy()
        points[::2] = np.nan
        tree = bde.PointTree(points)
        self.assertEqual(len(tree), 2500)
        indices, _ = tree.knn(self.queries, k=5)
        self.assertTrue(np.all(indices % 2 == 1))

    def test_bad_arguments_are_value_and_type_errors_in_the_tools_words(self):
        with self.assertRaisesRegex(ValueError, "the leaf size must be at least 1"):
            bde.PointTree(self.points, leaf_size=0)
        normals = np.tile(np.float32([0, 0, 1]), (len(self.points), 1))
        with self.assertRaisesRegex(ValueError, "leaf"):
            bde.SurfelTree(self.points, normals, 0.01, leaf_size=0)
        with self.assertRaises(TypeError):  # a negative count is not one
            bde.PointTree(self.points, leaf_size=-1)
        with self.assertRaisesRegex(ValueError, "radius: expected a distance >= 0"):
            self.tree.radius(self.queries, -1)

    def test_threads_do_not_change_answers(self):
        one = self.tree.knn(self.queries, k=7, threads=1)
        two = self.tree.knn(self.queries, k=7, threads=2)
        np.testing.assert_array_equal(one[0], two[0])
        np.testing.assert_array_equal(one[1], two[1])


def disc_hits_brute_force(centers, normals, radius, origins, directions):
    """Nearest t > 0 of each ray over every disc (float64), and the disc; -1 for none."""
    c, n = centers.astype(np.float64), normals.astype(np.float64)
    o, d = origins.astype(np.float64), directions.astype(np.float64)
    denom = d @ n.T  # rays x discs
    with np.errstate(divide="ignore", invalid="ignore"):
        t = ((c[None, :, :] - o[:, None, :]) * n[None, :, :]).sum(axis=2) / denom
    hit = o[:, None, :] + t[:, :, None] * d[:, None, :] - c[None, :, :]
    inside = (hit**2).sum(axis=2) <= radius**2
    t = np.where(inside & (t > 0), t, np.inf)
    best = np.argmin(t, axis=1)
    best_t = t[np.arange(len(t)), best]
    return best_t, np.where(np.isinf(best_t), -1, best), np.sqrt((hit**2).sum(axis=2)), t


class SurfelTreeRays(unittest.TestCase):
    def test_a_plane_of_discs_is_hit_where_the_closed_form_says(self):
        # Discs of radius 0.75 (> sqrt(2) / 2) on a unit grid in z = 0 cover the plane; a ray from (x, y, 2)
        # towards (x', y', 0) meets it at t = 1 for d = target - origin.
        g = np.arange(-5, 6, dtype=np.float32)
        centers = np.array([(x, y, 0) for x in g for y in g], dtype=np.float32)
        normals = np.tile(np.float32([0, 0, 1]), (len(centers), 1))
        for kind in (bde.SurfelTree, bde.SurfelBvh):
            with self.subTest(kind=kind.__name__):
                self.check_the_plane(kind(centers, normals, 0.75), centers)

    def check_the_plane(self, tree, centers):
        rng = np.random.default_rng(1)
        origins = np.column_stack([rng.uniform(-3, 3, (1000, 2)), np.full(1000, 2)]).astype(np.float32)
        targets = np.column_stack([rng.uniform(-4, 4, (1000, 2)), np.zeros(1000)]).astype(np.float32)
        t, surfel = tree.intersect(origins, targets - origins)
        np.testing.assert_allclose(t, 1.0, rtol=1e-5)
        self.assertTrue(np.all(surfel >= 0))
        hit = centers[surfel]
        self.assertTrue(np.all(np.linalg.norm(targets[:, :2] - hit[:, :2], axis=1) <= 0.75 + 1e-5))
        self.assertTrue(np.all(tree.occluded(origins, targets - origins)))
        self.assertFalse(np.any(tree.occluded(origins, targets - origins, t_max=0.99)))
        t, surfel = tree.intersect(origins, origins - targets)  # away from the plane
        self.assertTrue(np.all(np.isinf(t)) and np.all(surfel == -1))

    def test_random_discs_as_brute_force(self):
        rng = np.random.default_rng(5)
        centers = rng.uniform(-1, 1, (400, 3)).astype(np.float32)
        normals = rng.normal(size=(400, 3))
        normals = (normals / np.linalg.norm(normals, axis=1, keepdims=True)).astype(np.float32)
        radius = 0.08
        for kind in (bde.SurfelTree, bde.SurfelBvh):
            with self.subTest(kind=kind.__name__):
                self.check_random_discs(kind(centers, normals, radius), centers, normals, radius)

    def check_random_discs(self, tree, centers, normals, radius):
        rng = np.random.default_rng(6)
        camera = np.float32([0.1, 0.2, 3.0])
        directions = (rng.uniform(-0.5, 0.5, (2000, 3)) + [0, 0, -1]).astype(np.float32)
        t, surfel = tree.intersect(camera, directions)
        origins = np.tile(camera, (2000, 1))
        expected_t, expected, rim, all_t = disc_hits_brute_force(centers, normals, radius, origins, directions)
        # Decided cases only: no disc rim within 1e-4 of a hit, no second disc within 1e-4 in t.
        ordered = np.sort(all_t, axis=1)
        with np.errstate(invalid="ignore"):
            gap = np.where(np.isinf(ordered[:, 0]), np.inf, ordered[:, 1] - ordered[:, 0])
        clear = (np.abs(rim - radius) > 1e-4).all(axis=1) & (gap > 1e-4)
        self.assertGreater(clear.mean(), 0.9)
        np.testing.assert_array_equal(surfel[clear], expected[clear])
        hits = clear & (expected >= 0)
        self.assertGreater(hits.sum(), 300)
        np.testing.assert_allclose(t[hits], expected_t[hits], rtol=1e-5)
        np.testing.assert_array_equal(tree.occluded(camera, directions), surfel >= 0)

    def test_spheres_per_surfel_radii(self):
        centers = np.float32([[0, 0, 0], [0, 0, -5]])
        for kind in (bde.SurfelTree, bde.SurfelBvh):
            with self.subTest(kind=kind.__name__):
                tree = kind(centers, radii=np.float32([1.0, 2.0]), shape="sphere")
                t, surfel = tree.intersect(np.float32([0, 0, 10]), np.float32([[0, 0, -1], [0, 0.5, -5]]))
                self.assertAlmostEqual(float(t[0]), 9.0, places=5)
                self.assertEqual(surfel[0], 0)
                stats = tree.statistics
                self.assertEqual(len(tree), 2)
                self.assertGreaterEqual(stats["leaves"], 1)

    def test_bad_surfels_are_refused(self):
        with self.assertRaisesRegex(bde.UsageError, "discs need"):
            bde.SurfelTree(np.zeros((3, 3), np.float32), radii=0.1)
        with self.assertRaisesRegex(ValueError, r"radii: expected shape \(3,\)"):
            bde.SurfelTree(np.zeros((3, 3), np.float32), np.zeros((3, 3), np.float32), np.ones(4))
        tree = bde.SurfelTree(np.zeros((1, 3), np.float32), np.float32([[0, 0, 1]]), 1.0)
        with self.assertRaisesRegex(ValueError, "origins: expected one origin"):
            tree.intersect(np.zeros((2, 3)), np.zeros((3, 3)))

    def test_surfel_radii_close_a_grid(self):
        g = np.arange(20, dtype=np.float32) * 0.5
        grid = np.array([(x, y, 0) for x in g for y in g], dtype=np.float32)
        radii = bde.surfel_radii(grid)
        # 0.6 x the 6th neighbour at h sqrt(2): 0.85 h inside, more at the borders.
        self.assertAlmostEqual(float(np.median(radii)), 0.6 * 0.5 * np.sqrt(2), places=5)


class SavedTrees(TempDirTest):
    """Tree files of bde-kdbuild load over the cloud they were built over, and refuse others."""

    def setUp(self):
        super().setUp()
        self.cloud_path = self.path("bunny.ply")
        tool("bde-normals", "-q", data("bun_zipper_res3.ply"), self.cloud_path)
        self.cloud = bde.read(self.cloud_path)

    def test_a_saved_point_tree_answers_as_one_built_here(self):
        tool("bde-kdbuild", "-q", "--points", self.cloud_path, self.path("points.kdt"))
        p = self.cloud.positions
        loaded = bde.PointTree.load(self.path("points.kdt"), p)
        for a, b in zip(loaded.knn(p, k=8), bde.PointTree(p).knn(p, k=8)):
            np.testing.assert_array_equal(a, b)
        with self.assertRaisesRegex(bde.InputError, "points.kdt: cloud: built over 1889 points, the cloud has 1888"):
            bde.PointTree.load(self.path("points.kdt"), p[:-1])

    def test_a_saved_surfel_tree_hits_what_a_tree_built_here_hits(self):
        tool("bde-kdbuild", "-q", self.cloud_path, self.path("surfels.kdt"), "--radius", "0.004")
        c = self.cloud
        loaded = bde.SurfelTree.load(self.path("surfels.kdt"), c.positions, c.normals)  # its radius
        self.assertEqual(len(loaded), len(c))
        here = bde.SurfelTree(c.positions, c.normals, 0.004)
        rng = np.random.default_rng(4)
        directions = rng.normal(size=(4000, 3)).astype(np.float32)
        origin = c.positions.mean(axis=0) + np.float32([0, 0, 0.3])
        (t_loaded, s_loaded), (t_here, s_here) = (tree.intersect(origin, directions) for tree in (loaded, here))
        self.assertGreater(np.isfinite(t_loaded).sum(), 50)
        np.testing.assert_array_equal(s_loaded, s_here)
        # The renderer normalises the normals again: the last bits of t may differ.
        np.testing.assert_allclose(t_loaded, t_here, rtol=1e-5)
        for wrong, message in [
            ((c.positions + 1, c.normals), "surfels.kdt: cloud: built over a different cloud"),
            ((c.positions, c.normals, 0.005), "surfels.kdt: cloud: built over a different cloud"),
        ]:
            with self.assertRaisesRegex(bde.InputError, message):
                bde.SurfelTree.load(self.path("surfels.kdt"), *wrong)
        with self.assertRaisesRegex(bde.InputError, "kind: this is a surfel tree"):
            bde.PointTree.load(self.path("surfels.kdt"), c.positions)


if __name__ == "__main__":
    unittest.main()

# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""bde.read / write / encode / decode: every format, bit for bit against bde-convert and
through round trips; numpy views without copies; errors as the tools report them."""

import os
import unittest

import numpy as np

import bde
from support import TempDirTest, data, random_cloud, tool

PER_POINT = ["positions", "normals", "colors", "radii", "curvature", "intensity", "object_index"]


class ReadAndWrite(TempDirTest):
    def assertSameCloud(self, a, b, attributes=PER_POINT, extras=True):
        self.assertEqual(len(a), len(b))
        for name in attributes:
            x, y = getattr(a, name), getattr(b, name)
            self.assertEqual(x is None, y is None, name)
            if x is not None:
                self.assertEqual(x.dtype, y.dtype, name)
                np.testing.assert_array_equal(x, y, err_msg=name)
        if extras:
            self.assertEqual(list(a.extras), list(b.extras))
            for name in a.extras:
                self.assertEqual(a.extras[name].dtype, b.extras[name].dtype, name)
                np.testing.assert_array_equal(a.extras[name], b.extras[name], err_msg=name)

    def test_every_bundled_file_is_written_as_bde_convert_writes_it(self):
        # The same bytes from Python as from the tool, for every bundled cloud and format.
        outputs = [("bde", "ascii"), ("pcd", "binary"), ("pcd", "ascii"), ("pcd", "binary_compressed"),
                   ("ply", "binary"), ("ply", "ascii"), ("xyz", "ascii"), ("las", "binary")]
        for name in sorted(os.listdir(data(""))):
            if not name.endswith((".ply", ".pcd", ".bde")):
                continue
            cloud = bde.read(data(name))
            self.assertEqual(cloud.report.points_read, len(cloud) + cloud.report.invalid_dropped)
            for fmt, encoding in outputs:
                with self.subTest(file=name, format=fmt, encoding=encoding):
                    ours = self.path(f"python.{fmt}")
                    theirs = self.path(f"tool.{fmt}")
                    bde.write(cloud, ours, encoding=encoding)
                    tool("bde-convert", "-q", data(name), theirs, "--encoding", encoding)
                    with open(ours, "rb") as a, open(theirs, "rb") as b:
                        self.assertEqual(a.read(), b.read())

    def test_every_attribute_round_trips_bit_for_bit(self):
        cloud = random_cloud(bde)
        for fmt, encoding in [("bde", "ascii"), ("pcd", "ascii"), ("pcd", "binary"),
                              ("pcd", "binary_compressed"), ("ply", "ascii"), ("ply", "binary")]:
            with self.subTest(format=fmt, encoding=encoding):
                path = self.path(f"cloud.{fmt}")
                bde.write(cloud, path, encoding=encoding)
                back = bde.read(path)
                self.assertSameCloud(cloud, back)
                if fmt == "bde":  # objects live in BDE files only
                    self.assertEqual([o.name for o in back.objects], ["left", "right"])
                    self.assertEqual(back.objects[1].material, cloud.objects[1].material)

    def test_las_keeps_the_attributes_and_its_grid(self):
        cloud = random_cloud(bde)
        path = self.path("cloud.las")
        bde.write(cloud, path)
        back = bde.read(path)
        self.assertIsNotNone(back.grid)
        scale, offset = back.grid
        # Within half a grid step, plus the rounding to float positions the reader notes.
        bound = scale / 2 + np.abs(cloud.points()) * 2.0**-24
        self.assertTrue(np.all(np.abs(back.points() - cloud.points()) <= bound))
        self.assertSameCloud(cloud, back, ["normals", "radii", "curvature", "object_index"], extras=False)
        np.testing.assert_array_equal(back.extras["gps_time"], cloud.extras["gps_time"])
        # Written again, LAS keeps its own integers: the same coordinates come back.
        bde.write(back, self.path("again.las"))
        np.testing.assert_array_equal(bde.read(self.path("again.las")).points(), back.points())

    def test_encode_and_decode_are_write_and_read_in_memory(self):
        cloud = random_cloud(bde)
        for fmt in ["bde", "pcd", "ply", "las"]:
            with self.subTest(format=fmt):
                data_bytes, notes = bde.encode(cloud, fmt)
                path = self.path(f"c.{fmt}")
                self.assertEqual(bde.write(cloud, path), notes)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(), data_bytes)
                self.assertSameCloud(bde.decode(data_bytes), bde.read(path))

    def test_what_a_format_cannot_hold_is_noted(self):
        notes = bde.write(random_cloud(bde), self.path("c.xyz"))
        self.assertTrue(any("normals" in n for n in notes), notes)

    def test_an_organized_scan_keeps_its_layout_with_keep_invalid(self):
        scan = bde.read(data("table_scene_mug_stereo_textured.pcd"), keep_invalid=True)
        self.assertEqual((scan.width, scan.height), (640, 480))
        self.assertTrue(scan.is_organized)
        self.assertEqual(len(scan), 640 * 480)
        self.assertEqual(int(np.isnan(scan.positions[:, 0]).sum()), scan.report.invalid_kept)
        dropped = bde.read(data("table_scene_mug_stereo_textured.pcd"))
        self.assertEqual(len(dropped) + dropped.report.invalid_dropped, 640 * 480)
        self.assertFalse(dropped.is_organized)


class NumpyViews(TempDirTest):
    def test_read_arrays_are_views_of_bdes_buffers_not_copies(self):
        cloud = bde.read(data("bun_zipper_res3.ply"))
        for array in [cloud.positions, cloud.intensity, cloud.extras["confidence"]]:
            self.assertFalse(array.flags.owndata)  # owned by the C++ vector it came from
            self.assertTrue(array.flags.c_contiguous and array.flags.writeable)
        self.assertEqual(cloud.positions.dtype, np.float32)
        self.assertEqual(cloud.positions.shape, (1889, 3))

    def test_edits_through_a_view_are_what_is_written(self):
        cloud = bde.read(data("bun_zipper_res3.ply"))
        cloud.positions[:, 2] += 1.0
        bde.write(cloud, self.path("moved.pcd"))
        np.testing.assert_array_equal(bde.read(self.path("moved.pcd")).positions, cloud.positions)

    def test_an_array_outlives_its_cloud(self):
        positions = bde.read(data("bun_zipper_res3.ply")).positions
        expected = bde.read(data("bun_zipper_res3.ply")).positions.copy()
        np.testing.assert_array_equal(positions, expected)

    def test_other_dtypes_are_converted_and_wrong_shapes_refused(self):
        cloud = bde.Cloud(np.zeros((4, 3), dtype=np.float64))
        self.assertEqual(cloud.positions.dtype, np.float32)
        cloud.colors = [[1, 2, 3]] * 4
        self.assertEqual(cloud.colors.dtype, np.uint8)
        with self.assertRaisesRegex(ValueError, r"normals: expected shape \(4, 3\)"):
            cloud.normals = np.zeros((3, 3))
        with self.assertRaisesRegex(ValueError, r"positions: expected an \(N, 3\) array"):
            bde.Cloud(np.zeros((4, 2)))
        cloud.extras["bad"] = np.zeros(5)
        with self.assertRaisesRegex(ValueError, r"Cloud.extras\['bad'\]: expected shape \(4,\)"):
            bde.write(cloud, self.path("bad.pcd"))
        cloud.extras.clear()
        cloud.object_index = [0, 0, 1, 0]  # no objects
        with self.assertRaisesRegex(ValueError, "object"):
            bde.write(cloud, self.path("bad.bde"))

    def test_positions_of_another_length_never_leave_attributes_behind(self):
        cloud = bde.read(data("table_scene_mug_stereo_textured.pcd"), keep_invalid=True)
        n = len(cloud)
        with self.assertRaisesRegex(ValueError, f"positions: 5 rows for a cloud of {n} points whose colors"):
            cloud.positions = np.zeros((5, 3))
        self.assertEqual(len(cloud), n)  # nothing changed
        cloud.positions = cloud.positions[::-1]  # the same length: taken as it is
        self.assertTrue(cloud.is_organized)
        cloud.colors = None
        cloud.positions = np.zeros((5, 3))
        self.assertEqual((len(cloud), cloud.width, cloud.height), (5, 5, 1))
        self.assertIsNone(cloud.pinhole)
        bde.write(cloud, self.path("five.pcd"))
        self.assertEqual(len(bde.read(self.path("five.pcd"))), 5)
        with self.assertRaisesRegex(ValueError, r"positions: expected an \(N, 3\) array"):
            cloud.positions = np.zeros(6)


class Errors(TempDirTest):
    def test_a_malformed_file_names_the_file_and_the_line(self):
        path = self.path("broken.xyz")
        with open(path, "w") as f:
            f.write("1 2 3\n4 five 6\n")
        with self.assertRaises(bde.InputError) as caught:
            bde.read(path)
        self.assertIsInstance(caught.exception, ValueError)
        self.assertIsInstance(caught.exception, bde.Error)
        self.assertRegex(str(caught.exception), r"broken\.xyz: line 2")
        with self.assertRaisesRegex(bde.InputError, r"^bytes\.xyz: line 2"):
            bde.decode(b"1 2 3\n4 five 6\n", format="xyz", name="bytes.xyz")

    def test_a_missing_file_and_a_bad_format_name(self):
        with self.assertRaisesRegex(bde.InputError, "nowhere.ply: cannot open"):
            bde.read(self.path("nowhere.ply"))
        with self.assertRaises(bde.UsageError) as caught:
            bde.read(data("bunny.pcd"), format="e57")
        self.assertIn("expected bde, pcd, ply, xyz or las", str(caught.exception))
        with self.assertRaisesRegex(bde.UsageError, "binary_compressed"):
            bde.write(random_cloud(bde), self.path("c.ply"), encoding="zip")

    def test_a_failed_write_leaves_the_existing_file_untouched(self):
        path = self.path("keep.ply")
        with open(path, "w") as f:
            f.write("precious\n")
        with self.assertRaisesRegex(bde.UsageError, "compress"):  # PLY has no compression
            bde.write(random_cloud(bde), path, encoding="binary_compressed")
        with open(path) as f:
            self.assertEqual(f.read(), "precious\n")
        self.assertEqual(os.listdir(self.dir), ["keep.ply"])


if __name__ == "__main__":
    unittest.main()

# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""bde.render: the same image, bit for bit, as bde-render, for a scene file and for the
same scene built in Python with a cloud held in memory."""

import os
import unittest

import numpy as np

import bde
from support import TempDirTest, data, tool

SCENE = """<?xml version="1.0"?>
<scene>
  <camera p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="37"/>
  <render width="48" height="40" illumination="{illumination}" samples="4" max_depth="2"
          ambient="0.1 0.1 0.1" AA="true"/>
  <object path="{room}"/>
  <object path="{bunny}">
    <transform translate="0.55 -0.1 0.45" rotate="0 0.4 0" scale="3 3 3"/>
    <material diffuse="0.85 0.6 0.4" specular="0.2 0.2 0.2" phong="30"/>
  </object>
  <light position="0.5 0.95 0.5" intensity="1.2 1.2 1.2"/>
</scene>
"""


class Render(TempDirTest):
    def scene_file(self, illumination):
        path = self.path(f"{illumination}.xml")
        with open(path, "w") as f:
            f.write(SCENE.format(illumination=illumination, room=data("room.bde"),
                                 bunny=data("bun_zipper_res3.ply")))
        return path

    def tool_image(self, scene_path):
        out = self.path("tool.pfm")
        tool("bde-render", "-q", scene_path, "-o", out)
        return bde.read_image(out)

    def test_a_scene_file_renders_as_bde_render_renders_it(self):
        for illumination in ["unlit", "hard", "montecarlo"]:
            with self.subTest(illumination=illumination):
                path = self.scene_file(illumination)
                rendering = bde.render(bde.Scene.read(path))
                self.assertEqual(rendering.image.shape, (40, 48, 3))
                self.assertEqual(rendering.image.dtype, np.float32)
                self.assertGreater(rendering.image.mean(), 0.01)
                np.testing.assert_array_equal(rendering.image, self.tool_image(path))
                self.assertEqual(rendering.build.surfels, 33205 + 1889)  # room + bunny
                self.assertGreaterEqual(rendering.stats.camera_rays, 48 * 40 * 4)  # AA: 4 per pixel

    def test_the_same_scene_built_in_python_gives_the_same_image(self):
        scene = bde.Scene()
        scene.camera.automatic = False
        scene.camera.position = (0.5, 0.5, 2.35)
        scene.camera.look_at = (0.5, 0.5, 0)
        scene.camera.angle_y = 37
        scene.render.width, scene.render.height = 48, 40
        scene.render.illumination = bde.RenderSettings.Illumination.hard
        scene.render.ambient = (0.1, 0.1, 0.1)
        scene.render.antialias = True
        scene.add_object(data("room.bde"))
        bunny = bde.read(data("bun_zipper_res3.ply"))
        scene.add_object(bunny, bde.Transform(translate=(0.55, -0.1, 0.45), rotate=(0, 0.4, 0), scale=(3, 3, 3)),
                         bde.Material(diffuse=(0.85, 0.6, 0.4), specular=(0.2, 0.2, 0.2), phong=30))
        scene.add_light((0.5, 0.95, 0.5), (1.2, 1.2, 1.2))
        self.assertIsNone(scene.clouds[0])
        self.assertIs(scene.clouds[1], bunny)
        image = bde.render(scene).image
        np.testing.assert_array_equal(image, self.tool_image(self.scene_file("hard")))

    def test_an_unlit_plane_shows_its_diffuse_colour_and_the_camera_frames_it(self):
        g = np.linspace(-1, 1, 41, dtype=np.float32)
        plane = bde.Cloud(np.array([(x, y, 0) for x in g for y in g], dtype=np.float32))
        plane.normals = np.tile(np.float32([0, 0, 1]), (len(plane), 1))
        scene = bde.Scene()  # no camera placed: framed automatically, as bde-render does
        scene.render.width, scene.render.height = 32, 32
        scene.render.illumination = bde.RenderSettings.Illumination.unlit
        scene.add_object(plane, material=bde.Material(diffuse=(0.25, 0.5, 0.75)))
        rendering = bde.render(scene)
        np.testing.assert_allclose(rendering.image[16, 16], [0.25, 0.5, 0.75], rtol=1e-6)
        self.assertGreater(rendering.camera.position[2], 1)  # from +z, looking down -z
        np.testing.assert_allclose(rendering.camera.look_at, [0, 0, 0], atol=1e-6)

    def test_a_depth_cameras_scan_is_seen_from_its_camera_read_or_held(self):
        cloud = bde.read(data("table_scene_mug_stereo_textured.pcd"))
        self.assertFalse(cloud.is_organized)  # its holes dropped, its lens kept
        self.assertAlmostEqual(cloud.pinhole.fx, 964.36, places=1)
        self.assertEqual((cloud.pinhole.width, cloud.pinhole.height), (640, 480))
        cameras = []
        for source in [data("table_scene_mug_stereo_textured.pcd"), cloud]:
            scene = bde.Scene()
            scene.render.width, scene.render.height = 64, 48
            scene.render.illumination = bde.RenderSettings.Illumination.unlit
            scene.add_object(source)
            cameras.append(bde.render(scene).camera)
        for camera in cameras:
            np.testing.assert_array_equal(camera.position, [0, 0, 0])
            np.testing.assert_allclose(camera.up, [0, -1, 0], atol=1e-6)
            self.assertGreater(camera.look_at[2], 0)  # along +z, where the table is
            self.assertLess(camera.shift[1], 0)  # its principal point above the centre
        np.testing.assert_array_equal(cameras[0].shift, cameras[1].shift)

    def test_passes_are_bde_renders_and_go_into_exr(self):
        path = self.scene_file("montecarlo")
        scene = bde.Scene.read(path)
        scene.render.passes = ["albedo", "normal", "depth", "samples"]
        rendering = bde.render(scene)
        self.assertEqual(sorted(rendering.passes), ["albedo", "depth", "normal", "samples"])
        self.assertEqual(rendering.passes["albedo"].shape, (40, 48, 3))
        self.assertEqual(rendering.passes["samples"].dtype, np.uint32)
        self.assertTrue(np.all(rendering.passes["samples"] == 4))
        out = self.path("tool.exr")
        tool("bde-render", "-q", path, "-o", out, "--passes", "albedo,normal,depth,samples")
        theirs = bde.read_image(out)
        np.testing.assert_array_equal(np.stack([theirs[c] for c in "RGB"], axis=-1), rendering.image)
        np.testing.assert_array_equal(theirs["Z"], rendering.passes["depth"])
        np.testing.assert_array_equal(np.stack([theirs["normal." + c] for c in "XYZ"], axis=-1),
                                      rendering.passes["normal"])
        bde.write_image(rendering.image, self.path("ours.exr"), passes=rendering.passes)
        ours = bde.read_image(self.path("ours.exr"))
        self.assertEqual(sorted(ours), sorted(theirs))
        for name in ours:
            np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)
        with self.assertRaisesRegex(bde.UsageError, "need an .exr path"):
            bde.write_image(rendering.image, self.path("x.png"), passes=rendering.passes)

    def test_denoise_is_the_renderers_denoiser(self):
        scene = bde.Scene.read(self.scene_file("montecarlo"))
        scene.render.denoise = True
        scene.render.passes = ["albedo", "normal", "depth", "variance", "emission", "noisy"]
        rendering = bde.render(scene)
        passes = rendering.passes
        self.assertEqual(passes["emission"].shape, (40, 48, 3))
        self.assertGreater(passes["emission"].max(), 1)  # the room's lamp
        guides = {name: passes[name] for name in ["albedo", "normal", "depth", "variance", "emission"]}
        np.testing.assert_array_equal(bde.denoise(passes["noisy"], guides), rendering.image)
        self.assertGreater(np.abs(rendering.image - passes["noisy"]).max(), 0)
        # Without the emission pass none is set aside: the lamp is filtered too.
        del guides["emission"]
        self.assertFalse(np.array_equal(bde.denoise(passes["noisy"], guides), rendering.image))
        # No levels: demodulated and modulated back, nothing else.
        np.testing.assert_allclose(bde.denoise(passes["noisy"], guides, iterations=0), passes["noisy"],
                                   rtol=1e-5, atol=1e-6)
        del guides["variance"]
        with self.assertRaisesRegex(bde.UsageError, "albedo, normal, depth and variance"):
            bde.denoise(passes["noisy"], guides)

    def test_images_are_written_and_read_back(self):
        image = np.random.default_rng(2).uniform(0, 2, (5, 7, 3)).astype(np.float32)
        bde.write_image(image, self.path("i.pfm"))
        np.testing.assert_array_equal(bde.read_image(self.path("i.pfm")), image)
        bde.write_image(image, self.path("i.png"))
        png = bde.read_image(self.path("i.png"))
        self.assertEqual((png.shape, png.dtype), ((5, 7, 3), np.uint8))
        self.assertTrue(np.all(png[image >= 1] == 255))

    def test_scene_values_print_as_the_python_that_makes_them(self):
        material = bde.Material(diffuse=(0.8, 0.7, 0.6), specular=(0.2, 0.2, 0.2), phong=30)
        self.assertEqual(repr(material), "bde.Material(diffuse=(0.8, 0.7, 0.6), specular=(0.2, 0.2, 0.2), "
                                         "phong=30, ambient=(0, 0, 0), emission=(0, 0, 0))")
        self.assertEqual(eval(repr(material), {"bde": bde}), material)
        transform = eval(repr(bde.Transform(rotate=(0, 0.4, 0))), {"bde": bde})
        np.testing.assert_array_equal(transform.rotate, np.float32([0, 0.4, 0]))

    def test_a_camera_paths_frame_renders_as_bde_render_frame_does(self):
        still = SCENE.format(illumination="hard", room=data("room.bde"),
                             bunny=data("bun_zipper_res3.ply"))
        keys = ('<camera frame="0" p_x="0.5" p_y="0.5" p_z="2.35" d_x="0.5" d_y="0.5" d_z="0" '
                'up_x="0" up_y="1" up_z="0" angle_y="37"/>\n'
                '  <camera frame="4" p_x="0.25" p_z="2.0"/>')
        path = self.path("path.xml")
        with open(path, "w") as f:
            f.write(still.replace(still[still.index("<camera"):still.index("/>") + 2], keys))
        scene = bde.Scene.read(path)
        self.assertEqual(scene.frames, [0, 4])
        scene.set_frame(2)
        np.testing.assert_allclose(scene.camera.position, [0.375, 0.5, 2.175], rtol=1e-6)
        out = self.path("frame.pfm")
        tool("bde-render", "-q", path, "--frame", "2", "-o", out)
        np.testing.assert_array_equal(bde.render(scene).image, bde.read_image(out))
        with self.assertRaisesRegex(bde.UsageError, "runs from frame 0 to 4"):
            scene.set_frame(5)
        with self.assertRaisesRegex(bde.UsageError, "no camera path"):
            bde.Scene().set_frame(0)
        self.assertEqual(bde.Scene().frames, [])

    def test_errors(self):
        with self.assertRaisesRegex(bde.UsageError, "no objects"):
            bde.render(bde.Scene())
        path = self.path("bad.xml")
        with open(path, "w") as f:
            f.write('<scene><render width="-4"/></scene>')
        with self.assertRaisesRegex(bde.InputError, r"bad\.xml: line 1"):
            bde.Scene.read(path)
        scene = bde.Scene()
        scene.add_object(self.path("missing.ply"))
        with self.assertRaisesRegex(bde.InputError, "missing.ply"):
            bde.render(scene)


if __name__ == "__main__":
    unittest.main()

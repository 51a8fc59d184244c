// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The scene file: every attribute of the contract read, and every mistake an error that
// names the XML file, the line and the attribute.
#include "bde/io/scene_xml.h"

#include <limits>

#include "bde/core/color.h"
#include "bde/core/error.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_clouds.h"

#include "test_support.h"

namespace bde::io {
namespace {

using test::TempDir;

// The contract's example (docs/scene-xml.md), with its files made up.
const char* kExample = R"(<?xml version="1.0"?>
<scene>
  <camera p_x="0" p_y="1" p_z="4"  d_x="0" d_y="1" d_z="0"  up_x="0" up_y="1" up_z="0"
          hither="0.01" yon="100" angle_x="60" angle_y="40" model="perspective"/>
  <render width="640" height="360" surfel="disc" surfel_radius="auto" AA="true"
          normal_est="false" est_accel="true" r_func="0" max_dist="0.05" min_dist="0"
          kd_accel="true" kd_nodes="10"
          illumination="montecarlo" samples="64" sampler="qmc" max_depth="4" seed="1"
          ambient="0 0 0" exposure="1" threads="0" output="out.png"/>
  <data d_path="room.ply" l_path="lights.txt"/>
  <material diffuse="0.8 0.8 0.8"/>
  <light position="0 1.9 0" intensity="5 5 5"/>
  <object path="bunny.pcd">
    <transform translate="0 0 0" rotate="0 1.57 0" scale="1 1 1"/>
    <material diffuse="0.7 0.2 0.2" specular="0.1 0.1 0.1" phong="40"/>
  </object>
  <object path="lamp.ply">
    <material diffuse="0 0 0" emission="10 10 10"/>
  </object>
</scene>
)";

void makeExampleFiles(const TempDir& tmp) {
    for (const char* f : {"room.ply", "bunny.pcd", "lamp.ply"}) test::writeText(tmp.file(f), "x");
    test::writeText(tmp.file("lights.txt"), "# two lights\n1 2 3\n4 5 6 0.5 0.5 0.5\n");
}

std::string errorOf(const std::string& xml, TempDir& tmp) {
    test::writeText(tmp.file("s.xml"), xml);
    try {
        readScene(tmp.file("s.xml"));
    } catch (const InputError& e) {
        std::string m = e.what();
        auto at = m.find("s.xml");
        return at == std::string::npos ? m : m.substr(at);
    }
    return "";
}

TEST(SceneXml, ReadsEveryAttributeOfTheContractsExample) {
    TempDir tmp;
    makeExampleFiles(tmp);
    test::writeText(tmp.file("scene.xml"), kExample);
    SceneDesc s = readScene(tmp.file("scene.xml"));
    EXPECT_EQ(s.camera.position, Eigen::Vector3f(0, 1, 4));
    EXPECT_EQ(s.camera.lookAt, Eigen::Vector3f(0, 1, 0));
    EXPECT_EQ(*s.camera.angleX, 60.0f);
    EXPECT_EQ(*s.camera.angleY, 40.0f);
    EXPECT_EQ(s.render.width, 640);
    EXPECT_EQ(s.render.height, 360);
    EXPECT_FALSE(s.render.surfelRadius.has_value());
    EXPECT_TRUE(s.render.antialias);
    EXPECT_EQ(s.render.maxDistance, 0.05f);
    EXPECT_EQ(s.render.illumination, RenderSettings::Illumination::MonteCarlo);
    EXPECT_EQ(s.render.samples, 64);
    EXPECT_EQ(s.render.sampler, RenderSettings::Sampler::Qmc);
    EXPECT_EQ(s.render.maxDepth, 4);
    EXPECT_EQ(s.render.output, tmp.file("out.png"));
    ASSERT_EQ(s.objects.size(), 3u);  // d_path first
    EXPECT_EQ(s.objects[0].path, tmp.file("room.ply"));
    EXPECT_FALSE(s.objects[0].material.has_value());
    EXPECT_FLOAT_EQ(s.objects[1].transform.rotate.y(), 1.57f);
    EXPECT_EQ(s.objects[1].material->phong, 40.0f);
    EXPECT_TRUE(s.objects[1].diffuseGiven);
    EXPECT_EQ(s.objects[2].material->emission, Eigen::Vector3f(10, 10, 10));
    ASSERT_EQ(s.lights.size(), 3u);  // two from l_path, one <light>
    EXPECT_EQ(s.lights[0].intensity, Eigen::Vector3f(1, 1, 1));
    EXPECT_EQ(s.lights[1].intensity, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
    EXPECT_EQ(s.lights[2].position, Eigen::Vector3f(0, 1.9f, 0));
    EXPECT_TRUE(s.materialDiffuseGiven);
}

TEST(SceneXml, MistakesNameTheLineAndTheAttribute) {
    TempDir tmp;
    makeExampleFiles(tmp);
    const std::string head = "<scene>\n<data d_path=\"room.ply\"/>\n";
    EXPECT_EQ(
        errorOf(head + "<render widht=\"5\"/>\n</scene>", tmp),
        "s.xml: line 3: render widht: unknown attribute, expected width height surfel "
        "surfel_radius AA "
        "normal_est est_accel r_func max_dist min_dist kd_accel accelerator kd_nodes "
        "illumination "
        "samples sampler "
        "max_depth seed ambient exposure threads roulette sample_emitters importance adaptive "
        "noise_threshold min_samples denoise passes exr_half blend output");
    EXPECT_EQ(errorOf(head + "<render width=\"wide\"/>\n</scene>", tmp),
              "s.xml: line 3: render width: expected an integer in [1, 16384], found 'wide'");
    EXPECT_EQ(errorOf(head + "<camera p_x=\"1e\"/>\n</scene>", tmp),
              "s.xml: line 3: camera p_x: expected a number, found '1e'");
    EXPECT_EQ(errorOf(head + "<light position=\"0 1\"/>\n</scene>", tmp),
              "s.xml: line 3: light position: expected three numbers, found '0 1'");
    EXPECT_EQ(errorOf(head + "<render illumination=\"global\"/>\n</scene>", tmp),
              "s.xml: line 3: render illumination: expected one of unlit, hard, montecarlo, found "
              "'global'");
    EXPECT_EQ(errorOf(head + "<render accelerator=\"octree\"/>\n</scene>", tmp),
              "s.xml: line 3: render accelerator: expected one of kdtree, bvh, found 'octree'");
    EXPECT_EQ(
        errorOf(head + "<object path=\"gone.ply\"/>\n</scene>", tmp),
        "s.xml: line 3: object path: cannot open '" + tmp.file("gone.ply") + "': no such file");
    EXPECT_EQ(errorOf(head + "<teapot/>\n</scene>", tmp),
              "s.xml: line 3: teapot: unknown element, expected camera, render, data, material, "
              "light or object");
    EXPECT_EQ(errorOf(head + "<material diffuse=\"2 0 0\"/>\n</scene>", tmp),
              "s.xml: line 3: material diffuse: expected values in [0, 1]");
    EXPECT_EQ(errorOf("<scene>\n<render/>\n</scene>", tmp),
              "s.xml: no cloud: expected <data d_path=...> or an <object>");
    EXPECT_EQ(errorOf("<scene>\n<render width=\"1\">\n</scene>", tmp).substr(0, 29),
              "s.xml: line 2: malformed XML:");
    test::writeText(tmp.file("bad_lights.txt"), "1 2 3\n1 2 x\n");
    EXPECT_EQ(
        errorOf("<scene>\n<data d_path=\"room.ply\" l_path=\"bad_lights.txt\"/>\n</scene>", tmp),
        tmp.file("bad_lights.txt") + ": line 2: light 2: expected a number, found 'x'");
}

TEST(SceneXml, TheAcceleratorIsTheBvhUnlessTheSceneAsksForTheKdTree) {
    TempDir tmp;
    makeExampleFiles(tmp);
    const auto accelerator = [&](const std::string& render) {
        test::writeText(tmp.file("a.xml"),
                        "<scene><data d_path=\"room.ply\"/>" + render + "</scene>");
        return readScene(tmp.file("a.xml")).render.accelerator;
    };
    EXPECT_EQ(accelerator("<render/>"), RenderSettings::Accelerator::Bvh);
    EXPECT_EQ(accelerator("<render accelerator=\"bvh\"/>"), RenderSettings::Accelerator::Bvh);
    EXPECT_EQ(accelerator("<render accelerator=\"kdtree\"/>"), RenderSettings::Accelerator::KdTree);
}

TEST(SceneXml, CamerasWithFramesAreTheKeysOfACameraPath) {
    TempDir tmp;
    makeExampleFiles(tmp);
    test::writeText(tmp.file("path.xml"), R"(<scene><data d_path="room.ply"/>
      <camera frame="0" p_x="0" p_y="0" p_z="4" d_x="0" d_y="0" d_z="0" angle_y="40" yon="10"/>
      <camera frame="10" p_x="4" p_z="0"/>
      <camera frame="30" p_x="0" p_z="-4" angle_y="60"/></scene>)");
    const SceneDesc scene = readScene(tmp.file("path.xml"));
    ASSERT_EQ(scene.cameraPath.size(), 3u);
    EXPECT_EQ(scene.cameraPath[1].frame, 10);
    // A key's attributes default to the previous key's.
    EXPECT_EQ(scene.cameraPath[1].camera.position, Eigen::Vector3f(4, 0, 0));
    EXPECT_EQ(scene.cameraPath[1].camera.angleY, 40.0f);
    EXPECT_EQ(scene.cameraPath[2].camera.yon, 10.0f);
    EXPECT_EQ(scene.camera.position, Eigen::Vector3f(0, 0, 4)) << "the still camera: the first key";
    // Keys at their frames, linear in between.
    EXPECT_EQ(cameraAtFrame(scene.cameraPath, 10).position, Eigen::Vector3f(4, 0, 0));
    const CameraDesc between = cameraAtFrame(scene.cameraPath, 5);
    EXPECT_EQ(between.position, Eigen::Vector3f(2, 0, 2));
    EXPECT_EQ(between.angleY, 40.0f);
    const CameraDesc later = cameraAtFrame(scene.cameraPath, 25);
    EXPECT_NEAR(later.position.x(), 1.0f, 1e-6f);
    EXPECT_NEAR(later.position.z(), -3.0f, 1e-6f);
    EXPECT_NEAR(*later.angleY, 55.0f, 1e-5f);
    for (int outside : {-1, 31}) {
        try {
            cameraAtFrame(scene.cameraPath, outside);
            ADD_FAILURE() << outside;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("the camera path runs from frame 0 to 30"),
                      std::string::npos);
        }
    }
    // Between opposite views the camera would look along its up vector.
    std::vector<CameraKey> turn(2);
    turn[1].frame = 2;
    turn[1].camera.up = {0, -1, 0};
    EXPECT_THROW(cameraAtFrame(turn, 1), UsageError);
    EXPECT_EQ(cameraAtFrame(turn, 2).up, Eigen::Vector3f(0, -1, 0));
}

TEST(SceneXml, ACameraPathsMistakesNameTheKey) {
    TempDir tmp;
    makeExampleFiles(tmp);
    const std::string head = "<scene>\n<data d_path=\"room.ply\"/>\n";
    EXPECT_EQ(errorOf(head + "<camera frame=\"0\"/>\n<camera p_x=\"1\"/>\n</scene>", tmp),
              "s.xml: line 4: camera frame: expected frame=\"F\" on every <camera> of a camera "
              "path (or one <camera>)");
    EXPECT_EQ(
        errorOf(head + "<camera frame=\"5\"/>\n<camera frame=\"5\" p_x=\"1\"/>\n</scene>", tmp),
        "s.xml: line 4: camera frame: expected frames in increasing order, after frame 5");
    EXPECT_EQ(errorOf(head + "<camera frame=\"0\" auto=\"true\"/>\n</scene>", tmp),
              "s.xml: line 3: camera auto: a key of a camera path cannot be framed automatically");
    EXPECT_EQ(errorOf(head + "<camera frame=\"0\"/>\n<camera frame=\"1\" model=\"orthographic\"/>"
                             "\n</scene>",
                      tmp),
              "s.xml: line 4: camera model: expected the same model on every key of a camera path");
    EXPECT_EQ(errorOf(head + "<camera frame=\"-1\"/>\n</scene>", tmp),
              "s.xml: line 3: camera frame: expected an integer in [0, 1000000000], found '-1'");
}

TEST(SceneXml, NotStrictTurnsUnknownNamesIntoWarnings) {
    TempDir tmp;
    makeExampleFiles(tmp);
    test::writeText(tmp.file("s.xml"),
                    "<scene strict=\"false\">\n<data d_path=\"room.ply\"/>\n<render colour=\"red\" "
                    "width=\"8\"/>\n<teapot/>\n</scene>");
    SceneDesc s = readScene(tmp.file("s.xml"));
    EXPECT_EQ(s.render.width, 8);
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_NE(s.warnings[0].find("line 3: render colour: unknown attribute"), std::string::npos)
        << s.warnings[0];
    EXPECT_NE(s.warnings[1].find("line 4: teapot: unknown element"), std::string::npos);
}

TEST(Images, PfmRoundTripsBitForBitAndPngIsWritten) {
    TempDir tmp;
    Image img(3, 2);
    for (std::size_t i = 0; i < img.rgb.size(); ++i)
        img.rgb[i] = 0.1f * float(i) - 0.3f;  // negatives too
    writeImage(img, tmp.file("a.pfm"));
    Image back = readPfm(tmp.file("a.pfm"));
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_TRUE(test::sameBits(back.rgb, img.rgb, "pixels"));
    writeImage(img, tmp.file("a.png"));
    std::string png = test::readText(tmp.file("a.png"));
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_THROW(writeImage(img, tmp.file("a.jpg")), UsageError);
    EXPECT_FLOAT_EQ(linearToSrgb(1.0f), 1.0f);
    EXPECT_NEAR(srgbToLinear(linearToSrgb(0.2f)), 0.2f, 1e-6f);
}

TEST(SceneXml, ADirectoryAsACloudIsSaidToBeOne) {
    test::TempDir tmp;
    test::writeText(tmp.file("d.xml"), R"(<scene><data d_path="."/></scene>)");
    try {
        readScene(tmp.file("d.xml"));
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  tmp.file("d.xml") + ": line 1: data d_path: '" +
                      std::filesystem::path(tmp.file("")).lexically_normal().string() +
                      "' is a directory, expected a cloud file");
    }
}

// A scene's clouds, read one way for bde-render, bde-kdbuild and Python: each object's
// file, or the cloud given in its place, invalid points dropped from both and counted.
TEST(SceneClouds, EachObjectsFileOrItsGivenCloudWithInvalidPointsDropped) {
    TempDir tmp;
    test::writeText(tmp.file("a.xyz"), "0 0 0\n1 nan 0\n2 0 0\n");
    SceneDesc scene;
    scene.objects.push_back({tmp.file("a.xyz"), {}, std::nullopt, false, 0});
    scene.objects.push_back({tmp.file("missing.xyz"), {}, std::nullopt, false, 0});
    PointCloud given;
    given.positions = {5, 5, 5, std::numeric_limits<float>::infinity(), 0, 0};
    given.width = 2;
    std::size_t dropped = 0;
    const std::vector<PointCloud> clouds = readSceneClouds(scene, {std::nullopt, given}, &dropped);
    ASSERT_EQ(clouds.size(), 2u);
    EXPECT_EQ(clouds[0].size(), 2u);
    EXPECT_EQ(clouds[1].positions, std::vector<float>({5, 5, 5}));
    EXPECT_EQ(dropped, 2u);
    // Without the given cloud, the missing file is read, and its error is readCloud's.
    EXPECT_THROW(readSceneClouds(scene), InputError);
}

}  // namespace
}  // namespace bde::io

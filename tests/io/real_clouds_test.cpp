// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The real clouds of data/: counts, fields, first values (as printed in the files), the
// organized NaN layout of a stereo capture, and conversions between formats of them.
#include "bde/io/cloud_io.h"

#include "encodings.h"
#include "test_support.h"

namespace bde::io {
namespace {

using test::dataPath;

TEST(RealClouds, AsciiPcdWithNormalsAndCurvature) {
    ReadReport report;
    PointCloud c = readCloud(dataPath("bun0.pcd"), {}, &report);
    EXPECT_EQ(report.format, Format::Pcd);
    EXPECT_EQ(report.encoding, "ascii");
    ASSERT_EQ(c.size(), 397u);
    EXPECT_EQ(c.fieldNames(),
              (std::vector<std::string>{"x", "y", "z", "nx", "ny", "nz", "curvature"}));
    EXPECT_EQ(c.positions[0], 0.0054215998f);
    EXPECT_EQ(c.normals[2], -0.87609947f);
    EXPECT_EQ(c.curvature[0], 0.0030943851f);
}

TEST(RealClouds, OldVersion5PcdHeader) {
    PointCloud c = readCloud(dataPath("bunny.pcd"));
    ASSERT_EQ(c.size(), 397u);
    EXPECT_EQ(c.positions[1], 0.11349f);
    EXPECT_TRUE(c.viewpoint.isDefault());
}

TEST(RealClouds, CompressedPcdWithRgba) {
    ReadReport report;
    PointCloud c = readCloud(dataPath("milk_color.pcd"), {}, &report);
    EXPECT_EQ(report.encoding, "binary_compressed");
    EXPECT_EQ(c.size(), 13704u);
    EXPECT_TRUE(c.hasColors());
    ASSERT_EQ(report.notes.size(), 1u);
    EXPECT_EQ(report.notes[0], "the alpha of field 'rgba' is not kept");
}

TEST(RealClouds, OrganizedStereoCaptureDropsOrKeepsItsNaNs) {
    ReadReport report;
    PointCloud dropped = readCloud(dataPath("table_scene_mug_stereo_textured.pcd"), {}, &report);
    EXPECT_EQ(report.pointsRead, 307200u);
    EXPECT_EQ(report.invalidDropped, 97920u);
    EXPECT_EQ(dropped.size(), 209280u);
    EXPECT_FALSE(dropped.isOrganized());
    EXPECT_EQ(countInvalid(dropped), 0u);

    PointCloud kept =
        readCloud(dataPath("table_scene_mug_stereo_textured.pcd"), {std::nullopt, true}, &report);
    EXPECT_EQ(kept.size(), 307200u);
    EXPECT_EQ(kept.width, 640u);
    EXPECT_EQ(kept.height, 480u);
    EXPECT_EQ(report.invalidKept, 97920u);
    EXPECT_EQ(kept.viewpoint.orientation.coeffs(), Eigen::Quaternionf(0, 1, 0, 0).coeffs());
}

TEST(RealClouds, PlyWithFacesAndScannerFields) {
    ReadReport report;
    PointCloud c = readCloud(dataPath("bun_zipper_res3.ply"), {}, &report);
    EXPECT_EQ(report.format, Format::Ply);
    ASSERT_EQ(c.size(), 1889u);
    EXPECT_TRUE(c.hasIntensity());
    ASSERT_EQ(c.extras.size(), 1u);
    EXPECT_EQ(c.extras[0].name, "confidence");
    ASSERT_EQ(report.notes.size(), 1u);
    EXPECT_EQ(report.notes[0], "skipped PLY element 'face' (3851 entries)");
}

TEST(RealClouds, EveryCloudSurvivesEveryFormatBitForBit) {
    for (const char* name : {"bun0.pcd", "lamppost.pcd", "milk_color.pcd",
                             "noisy_slice_displaced.pcd", "bun_zipper_res3.ply"}) {
        SCOPED_TRACE(name);
        PointCloud original = readCloud(dataPath(name));
        for (const auto& fe : test::allEncodings()) {
            const Format f = fe.format;
            const Encoding e = fe.encoding;
            SCOPED_TRACE(fe.name());
            PointCloud back = readCloudFromMemory(encodeCloud(original, f, e), "again");
            test::expectSamePoints(original, back);
        }
    }
}

// data/example_v1.bde and example_v2.bde are the examples printed in docs/formats.md.
TEST(FormatExamples, Version1ExampleOfTheDocsReads) {
    PointCloud c = readCloud(test::dataPath("example_v1.bde"));
    ASSERT_EQ(c.size(), 2u);
    EXPECT_TRUE(c.hasNormals());
    ASSERT_EQ(c.objects.size(), 1u);
    EXPECT_EQ(c.objects[0].transform.rotate.y(), 1.5708f);
    EXPECT_EQ(c.objects[0].material.phong, 40.0f);
}

TEST(FormatExamples, Version2ExampleOfTheDocsReads) {
    PointCloud c = readCloud(test::dataPath("example_v2.bde"));
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c.width, 2u);
    EXPECT_EQ(c.height, 2u);
    ASSERT_EQ(c.objects.size(), 2u);
    EXPECT_EQ(c.objects[1].name, "lamp");
    EXPECT_EQ(c.objects[1].material.emission, Eigen::Vector3f(10, 10, 10));
    EXPECT_EQ(c.objects[1].material.diffuse, Eigen::Vector3f::Constant(0.8f));
    EXPECT_EQ(c.objectIndex, (std::vector<std::uint32_t>{0, 0, 0, 1}));
    EXPECT_EQ(c.colors[0], 255);
    EXPECT_EQ(c.colors[1], 128);
    ASSERT_EQ(c.extras.size(), 1u);
    EXPECT_EQ(c.extras[0].values[2], 0.7f);
}

}  // namespace
}  // namespace bde::io

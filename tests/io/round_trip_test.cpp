// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Every writer read back by its reader gives the same cloud, bit for bit: binary formats
// copy the bytes, and the text formats print the shortest decimal that reads back to the
// same float.
#include <cmath>
#include <limits>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "encodings.h"
#include "test_support.h"

namespace bde::io {
namespace {

using test::expectSamePoints;
using test::randomCloud;

PointCloud roundTrip(const PointCloud& cloud, Format format, Encoding encoding,
                     bool keepInvalid = true) {
    std::string bytes = encodeCloud(cloud, format, encoding);
    ReadOptions options;
    options.keepInvalid = keepInvalid;
    return readCloudFromMemory(bytes, "round-trip", options);  // format sniffed
}

struct Case {
    Format format;
    Encoding encoding;
    const char* name;
};

class EveryEncoding : public ::testing::TestWithParam<Case> {};

TEST_P(EveryEncoding, KeepsEveryAttributeItHoldsBitForBit) {
    const Case& c = GetParam();
    for (unsigned seed = 0; seed < 3; ++seed) {
        PointCloud cloud = randomCloud(200 + seed, seed);
        if (c.format == Format::Xyz) {
            // XYZ text reads coordinates of 1024 and more as georeferenced doubles (kept
            // relative to an origin, see georeferenced_test.cpp): keep these ones small.
            for (float& v : cloud.positions)
                if (std::abs(v) >= 1024) v = std::fmod(v, 1000.0f);
            cloud.colors.clear();
            cloud.radii.clear();
            cloud.curvature.clear();
            cloud.intensity.clear();
            cloud.extras.clear();
        }
        PointCloud back = roundTrip(cloud, c.format, c.encoding);
        expectSamePoints(cloud, back);
        EXPECT_EQ(back.size(), cloud.size());
    }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, EveryEncoding,
                         ::testing::Values(Case{Format::Bde, Encoding::Ascii, "bde"},
                                           Case{Format::Pcd, Encoding::Ascii, "pcd_ascii"},
                                           Case{Format::Pcd, Encoding::Binary, "pcd_binary"},
                                           Case{Format::Pcd, Encoding::BinaryCompressed,
                                                "pcd_binary_compressed"},
                                           Case{Format::Ply, Encoding::Ascii, "ply_ascii"},
                                           Case{Format::Ply, Encoding::Binary, "ply_binary"},
                                           Case{Format::Xyz, Encoding::Ascii, "xyz"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RoundTrip, EmptyCloudInEveryFormat) {
    PointCloud empty;
    for (const auto& fe : test::allEncodings()) {
        const Format f = fe.format;
        const Encoding e = fe.encoding;
        SCOPED_TRACE(fe.name());
        std::string bytes = encodeCloud(empty, f, e);
        PointCloud back = readCloudFromMemory(bytes, "empty", {f, true});
        EXPECT_EQ(back.size(), 0u);
    }
}

TEST(RoundTrip, BdeKeepsObjectsMaterialsViewpointAndLayout) {
    PointCloud cloud = randomCloud(12, 7);
    cloud.objects = {CloudObject{"bunny", {}, {}}, CloudObject{"floor tiles", {}, {}}};
    cloud.objects[0].transform.translate = {1, 2, 3};
    cloud.objects[0].transform.rotate = {0.1f, 0.2f, 0.3f};
    cloud.objects[0].transform.scale = {2, 2, 2};
    cloud.objects[1].material.diffuse = {0.5f, 0.25f, 0.125f};
    cloud.objects[1].material.emission = {10, 10, 10};
    cloud.objects[1].material.phong = 40;
    cloud.objectIndex = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
    cloud.viewpoint.position = {0.5f, -1, 2};
    cloud.viewpoint.orientation = Eigen::Quaternionf(0, 1, 0, 0);
    cloud.width = 4;
    cloud.height = 3;
    PointCloud back = roundTrip(cloud, Format::Bde, Encoding::Ascii);
    expectSamePoints(cloud, back);
    ASSERT_EQ(back.objects.size(), 2u);
    EXPECT_EQ(back.objects[1].name, "floor tiles");
    EXPECT_EQ(back.objects[0].transform.translate, cloud.objects[0].transform.translate);
    EXPECT_EQ(back.objects[0].transform.rotate, cloud.objects[0].transform.rotate);
    EXPECT_EQ(back.objects[0].transform.scale, cloud.objects[0].transform.scale);
    EXPECT_TRUE(back.objects[1].material == cloud.objects[1].material);
    EXPECT_EQ(back.objectIndex, cloud.objectIndex);
    EXPECT_EQ(back.viewpoint.position, cloud.viewpoint.position);
    EXPECT_EQ(back.viewpoint.orientation.coeffs(), cloud.viewpoint.orientation.coeffs());
    EXPECT_EQ(back.width, 4u);
    EXPECT_EQ(back.height, 3u);
}

TEST(RoundTrip, PcdKeepsViewpointOrganizedLayoutAndObjectIndex) {
    PointCloud cloud = randomCloud(6, 3);
    cloud.positions[3] = std::numeric_limits<float>::quiet_NaN();  // a hole in the range image
    cloud.width = 3;
    cloud.height = 2;
    cloud.viewpoint.position = {1, 2, 3};
    cloud.viewpoint.orientation = Eigen::Quaternionf(0, 1, 0, 0);
    cloud.objectIndex = {0, 1, 1, 0, 2, 2};
    cloud.objects.resize(3);
    for (Encoding e : {Encoding::Ascii, Encoding::Binary, Encoding::BinaryCompressed}) {
        PointCloud back = roundTrip(cloud, Format::Pcd, e);
        expectSamePoints(cloud, back);
        EXPECT_EQ(back.width, 3u);
        EXPECT_EQ(back.height, 2u);
        EXPECT_EQ(back.viewpoint.position, cloud.viewpoint.position);
        EXPECT_EQ(back.viewpoint.orientation.coeffs(), cloud.viewpoint.orientation.coeffs());
        EXPECT_EQ(back.objectIndex, cloud.objectIndex);
        EXPECT_EQ(back.objects.size(), 3u);
    }
}

TEST(RoundTrip, InvalidPointsAreDroppedUnlessKept) {
    PointCloud cloud = randomCloud(5, 1);
    cloud.positions[7] = std::numeric_limits<float>::quiet_NaN();
    std::string bytes = encodeCloud(cloud, Format::Pcd, Encoding::Binary);
    ReadReport report;
    PointCloud dropped = readCloudFromMemory(bytes, "t.pcd", {}, &report);
    EXPECT_EQ(dropped.size(), 4u);
    EXPECT_EQ(report.pointsRead, 5u);
    EXPECT_EQ(report.invalidDropped, 1u);
    PointCloud kept = readCloudFromMemory(bytes, "t.pcd", {std::nullopt, true}, &report);
    EXPECT_EQ(kept.size(), 5u);
    EXPECT_EQ(report.invalidKept, 1u);
    EXPECT_EQ(report.invalidDropped, 0u);
}

TEST(RoundTrip, XyzNotesWhatItCannotHold) {
    PointCloud cloud = randomCloud(3, 2);
    std::vector<std::string> notes;
    encodeCloud(cloud, Format::Xyz, Encoding::Ascii, &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("red green blue radius curvature intensity confidence"),
              std::string::npos)
        << notes[0];
}

TEST(RoundTrip, BinaryEncodingOfTextFormatsIsAUsageError) {
    PointCloud cloud = randomCloud(3, 2);
    EXPECT_THROW(encodeCloud(cloud, Format::Bde, Encoding::Binary), UsageError);
    EXPECT_THROW(encodeCloud(cloud, Format::Ply, Encoding::BinaryCompressed), UsageError);
}

TEST(BdeVersion1, ReadsTheThesisLayout) {
    const float packed = packRgbFloat(255, 128, 0);
    std::string packedText;
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.9g", packed);
        packedText = buf;
    }
    std::string text =
        "1\n1 2 3\n0 0.5 0\n2 2 2\n0.1 0.1 0.1\n0.7 0.2 0.2\n0.3 0.3 0.3\n"
        "40 5\n2\n0 0 0 0 0 1 " +
        packedText + "\n1 0 0 0 1 0 " + packedText + "\n";
    ReadReport report;
    PointCloud c = readCloudFromMemory(text, "old.bde", {}, &report);
    EXPECT_EQ(report.format, Format::Bde);
    EXPECT_EQ(report.encoding, "ascii v1");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.normals, (std::vector<float>{0, 0, 1, 0, 1, 0}));
    EXPECT_EQ(c.colors, (std::vector<std::uint8_t>{255, 128, 0, 255, 128, 0}));
    ASSERT_EQ(c.objects.size(), 1u);
    const CloudObject& o = c.objects[0];
    EXPECT_EQ(o.transform.translate, Eigen::Vector3f(1, 2, 3));
    EXPECT_EQ(o.transform.rotate, Eigen::Vector3f(0, 0.5f, 0));
    EXPECT_EQ(o.transform.scale, Eigen::Vector3f(2, 2, 2));
    EXPECT_EQ(o.material.diffuse, Eigen::Vector3f(0.7f, 0.2f, 0.2f));
    EXPECT_EQ(o.material.phong, 40.0f);
    EXPECT_EQ(o.material.emission, Eigen::Vector3f(5, 5, 5));
}

TEST(BdeVersion1, AcceptsPositionsOnlyAndRgbEmission) {
    std::string text =
        "1\n0 0 0\n0 0 0\n1 1 1\n0 0 0\n0.8 0.8 0.8\n0 0 0\n1 0.5 1 2\n3\n"
        "0 0 0\n1 1 1\n2 2 2\n";
    PointCloud c = readCloudFromMemory(text, "old.bde", {});
    EXPECT_EQ(c.size(), 3u);
    EXPECT_FALSE(c.hasNormals());
    EXPECT_EQ(c.objects[0].material.emission, Eigen::Vector3f(0.5f, 1, 2));
}

TEST(BdeVersion1, ConvertsToVersion2WithEverything) {
    std::string text =
        "1\n1 2 3\n0 0 0\n1 1 1\n0 0 0\n0.5 0.5 0.5\n0 0 0\n10 0\n1\n0.25 0.5 1 0 0 1\n";
    PointCloud c = readCloudFromMemory(text, "old.bde", {});
    PointCloud back = roundTrip(c, Format::Bde, Encoding::Ascii);
    expectSamePoints(c, back);
    ASSERT_EQ(back.objects.size(), 1u);
    EXPECT_EQ(back.objects[0].transform.translate, Eigen::Vector3f(1, 2, 3));
    EXPECT_EQ(back.objects[0].material.diffuse, Eigen::Vector3f(0.5f, 0.5f, 0.5f));
}

}  // namespace
}  // namespace bde::io

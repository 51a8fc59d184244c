// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/point_cloud.h"

#include <limits>

#include <gtest/gtest.h>

#include "bde/core/error.h"

namespace bde {
namespace {

PointCloud threePoints() {
    PointCloud c;
    c.positions = {0, 0, 0, 1, 2, 3, 4, 5, 6};
    c.intensity = {10, 20, 30};
    c.width = 3;
    return c;
}

TEST(PointCloud, ReportsItsFields) {
    PointCloud c = threePoints();
    EXPECT_EQ(c.size(), 3u);
    EXPECT_FALSE(c.hasNormals());
    EXPECT_TRUE(c.hasIntensity());
    EXPECT_EQ(c.fieldNames(), (std::vector<std::string>{"x", "y", "z", "intensity"}));
    EXPECT_EQ(c.position(1), Eigen::Vector3f(1, 2, 3));
    EXPECT_EQ(c.positionMatrix().cols(), 3);
}

TEST(PointCloud, ValidateRejectsShortArrays) {
    PointCloud c = threePoints();
    EXPECT_NO_THROW(c.validate());
    c.intensity.pop_back();
    EXPECT_THROW(c.validate(), InternalError);
}

TEST(PointCloud, ValidateRejectsObjectIndexOutOfRange) {
    PointCloud c = threePoints();
    c.objectIndex = {0, 0, 1};
    c.objects.resize(1);
    EXPECT_THROW(c.validate(), InternalError);
    c.objects.resize(2);
    EXPECT_NO_THROW(c.validate());
}

TEST(PointCloud, BoundsIgnoreInvalidPoints) {
    PointCloud c = threePoints();
    c.positions[3] = std::numeric_limits<float>::quiet_NaN();
    auto box = c.bounds();
    EXPECT_EQ(box.min(), Eigen::Vector3f(0, 0, 0));
    EXPECT_EQ(box.max(), Eigen::Vector3f(4, 5, 6));
}

TEST(PointCloud, RemoveInvalidPointsKeepsOrderAndEveryAttribute) {
    PointCloud c = threePoints();
    c.width = 3;
    c.height = 1;
    c.positions[4] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(countInvalid(c), 1u);
    EXPECT_EQ(removeInvalidPoints(c), 1u);
    EXPECT_EQ(c.positions, (std::vector<float>{0, 0, 0, 4, 5, 6}));
    EXPECT_EQ(c.intensity, (std::vector<float>{10, 30}));
    EXPECT_EQ(c.width, 2u);
    EXPECT_NO_THROW(c.validate());
}

TEST(PointCloud, RemovingFromAnOrganizedCloudMakesItUnorganized) {
    PointCloud c;
    c.positions = {0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 1, 1, 1, 2, 2, 2};
    c.width = 2;
    c.height = 2;
    EXPECT_NO_THROW(c.validate());
    EXPECT_EQ(removeInvalidPoints(c), 1u);
    EXPECT_EQ(c.height, 1u);
    EXPECT_EQ(c.width, 3u);
}

TEST(PackedRgb, RoundTripsAndMatchesPclLayout) {
    float f = packRgbFloat(0x12, 0x34, 0x56);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    EXPECT_EQ(bits, 0x00123456u);
    std::uint8_t r, g, b;
    unpackRgbFloat(f, r, g, b);
    EXPECT_EQ(r, 0x12);
    EXPECT_EQ(g, 0x34);
    EXPECT_EQ(b, 0x56);
}

TEST(InputError, NamesFileLineAndField) {
    InputError e(ErrorLocation{"scan.ply", 14, -1, "vertex 3: y"},
                 "expected a number, found 'abc'");
    EXPECT_STREQ(e.what(), "scan.ply: line 14: vertex 3: y: expected a number, found 'abc'");
    InputError b(ErrorLocation{"t.pcd", -1, 1024, "binary"}, "truncated");
    EXPECT_STREQ(b.what(), "t.pcd: byte 1024: binary: truncated");
}

}  // namespace
}  // namespace bde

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

// Three points with every kind of attribute, point i's values all derived from i.
PointCloud everyAttribute() {
    PointCloud c = threePoints();
    c.normals = {0, 0, 1, 0, 1, 0, 1, 0, 0};
    c.colors = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    c.radii = {0.1f, 0.2f, 0.3f};
    c.curvature = {0.01f, 0.02f, 0.03f};
    c.objectIndex = {0, 1, 1};
    c.objects.resize(2);
    c.extras.push_back({"confidence", {0.5f, 0.6f, 0.7f}});
    c.extras.push_back({"gps_time", {}, {1e9 + 0.125, 1e9 + 0.25, 1e9 + 0.375}, true});
    c.origin = {500000, 5000000, 100};
    c.viewpoint.position = {1, 2, 3};
    return c;
}

TEST(PointCloud, SelectedPointsKeepEveryAttributeAndTheMetadata) {
    const PointCloud c = everyAttribute();
    const PointCloud s = selectPoints(c, {2, 0, 2});
    EXPECT_NO_THROW(s.validate());
    EXPECT_EQ(s.fieldNames(), c.fieldNames());
    EXPECT_EQ(s.positions, (std::vector<float>{4, 5, 6, 0, 0, 0, 4, 5, 6}));
    EXPECT_EQ(s.colors, (std::vector<std::uint8_t>{7, 8, 9, 1, 2, 3, 7, 8, 9}));
    EXPECT_EQ(s.objectIndex, (std::vector<std::uint32_t>{1, 0, 1}));
    EXPECT_EQ(s.extras[0].values, (std::vector<float>{0.7f, 0.5f, 0.7f}));
    EXPECT_EQ(s.extras[1].doubles, (std::vector<double>{1e9 + 0.375, 1e9 + 0.125, 1e9 + 0.375}));
    EXPECT_EQ(s.origin, c.origin);
    EXPECT_EQ(s.viewpoint.position, c.viewpoint.position);
    EXPECT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.width, 3u);
}

TEST(PointCloud, CopyingAPointCopiesEveryAttribute) {
    const PointCloud c = everyAttribute();
    PointCloud to = selectPoints(c, {0, 0});
    copyPoint(c, 2, to, 1);
    EXPECT_EQ(to.positions, (std::vector<float>{0, 0, 0, 4, 5, 6}));
    EXPECT_EQ(to.normals, (std::vector<float>{0, 0, 1, 1, 0, 0}));
    EXPECT_EQ(to.radii, (std::vector<float>{0.1f, 0.3f}));
    EXPECT_EQ(to.curvature, (std::vector<float>{0.01f, 0.03f}));
    EXPECT_EQ(to.intensity, (std::vector<float>{10, 30}));
    EXPECT_EQ(to.objectIndex, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(to.extras[1].doubles, (std::vector<double>{1e9 + 0.125, 1e9 + 0.375}));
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

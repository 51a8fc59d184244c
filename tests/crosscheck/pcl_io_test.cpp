// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Our readers against PCL's on the real clouds, and PCL's readers on what we write: the
// same numbers, bit for bit, both ways.
#include <algorithm>
#include <cstring>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde::io {
namespace {

using test::dataPath;

template <typename PointT>
void expectSameXyz(const PointCloud& ours, const pcl::PointCloud<PointT>& theirs) {
    ASSERT_EQ(ours.size(), theirs.size());
    std::vector<float> xyz;
    for (const auto& p : theirs.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    EXPECT_TRUE(test::sameBits(ours.positions, xyz, "positions"));
}

TEST(PclReadsTheSame, PcdFilesInEveryEncoding) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    for (const char* name : {"bun0.pcd", "bunny.pcd", "lamppost.pcd", "milk_color.pcd",
                             "noisy_slice_displaced.pcd", "table_scene_mug_stereo_textured.pcd"}) {
        SCOPED_TRACE(name);
        pcl::PointCloud<pcl::PointXYZ> theirs;
        ASSERT_EQ(pcl::io::loadPCDFile(dataPath(name), theirs), 0);
        PointCloud ours = readCloud(dataPath(name), {std::nullopt, true});
        expectSameXyz(ours, theirs);
        EXPECT_EQ(ours.width, theirs.width);
        EXPECT_EQ(ours.height, theirs.height);
    }
}

TEST(PclReadsTheSame, ColoursOfACompressedRgbaCloud) {
    pcl::PointCloud<pcl::PointXYZRGBA> theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(dataPath("milk_color.pcd"), theirs), 0);
    PointCloud ours = readCloud(dataPath("milk_color.pcd"));
    std::vector<std::uint8_t> rgb;
    for (const auto& p : theirs.points) rgb.insert(rgb.end(), {p.r, p.g, p.b});
    EXPECT_TRUE(test::sameBits(ours.colors, rgb, "colors"));
}

TEST(PclReadsTheSame, PlyFile) {
    pcl::PointCloud<pcl::PointXYZ> theirs;
    pcl::PLYReader reader;
    ASSERT_EQ(reader.read(dataPath("bun_zipper_res3.ply"), theirs), 0);
    expectSameXyz(readCloud(dataPath("bun_zipper_res3.ply")), theirs);
}

// A cloud with positions, normals, colours and curvature: the attributes of PCL's
// PointXYZRGBNormal.
PointCloud pclShapedCloud() {
    PointCloud c = test::randomCloud(500, 11);
    c.radii.clear();
    c.intensity.clear();
    c.extras.clear();
    return c;
}

void expectSameAsPcl(const PointCloud& c, const pcl::PointCloud<pcl::PointXYZRGBNormal>& theirs) {
    ASSERT_EQ(theirs.size(), c.size());
    std::vector<float> xyz, normals, curvature;
    std::vector<std::uint8_t> rgb;
    for (const auto& p : theirs.points) {
        xyz.insert(xyz.end(), {p.x, p.y, p.z});
        normals.insert(normals.end(), {p.normal_x, p.normal_y, p.normal_z});
        rgb.insert(rgb.end(), {p.r, p.g, p.b});
        curvature.push_back(p.curvature);
    }
    EXPECT_TRUE(test::sameBits(c.positions, xyz, "positions"));
    EXPECT_TRUE(test::sameBits(c.normals, normals, "normals"));
    EXPECT_TRUE(test::sameBits(c.colors, rgb, "colors"));
    EXPECT_TRUE(test::sameBits(c.curvature, curvature, "curvature"));
}

TEST(PclReadsWhatWeWrite, PcdInEveryEncoding) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    PointCloud c = pclShapedCloud();
    test::TempDir tmp;
    for (auto [e, name] : {std::pair{Encoding::Ascii, "a.pcd"},
                           {Encoding::Binary, "b.pcd"},
                           {Encoding::BinaryCompressed, "c.pcd"}}) {
        SCOPED_TRACE(name);
        writeCloud(c, tmp.file(name), {Format::Pcd, e});
        pcl::PointCloud<pcl::PointXYZRGBNormal> theirs;
        ASSERT_EQ(pcl::io::loadPCDFile(tmp.file(name), theirs), 0);
        expectSameAsPcl(c, theirs);
    }
}

TEST(PclReadsWhatWeWrite, PlyAsciiAndBinary) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    PointCloud c = pclShapedCloud();
    c.curvature.clear();  // PCL's PLY reader has no curvature mapping; compare the rest
    test::TempDir tmp;
    for (auto [e, name] : {std::pair{Encoding::Ascii, "a.ply"}, {Encoding::Binary, "b.ply"}}) {
        SCOPED_TRACE(name);
        writeCloud(c, tmp.file(name), {Format::Ply, e});
        pcl::PointCloud<pcl::PointXYZRGBNormal> theirs;
        pcl::PLYReader reader;
        ASSERT_EQ(reader.read(tmp.file(name), theirs), 0);
        ASSERT_EQ(theirs.size(), c.size());
        std::vector<float> xyz, normals;
        std::vector<std::uint8_t> rgb;
        for (const auto& p : theirs.points) {
            xyz.insert(xyz.end(), {p.x, p.y, p.z});
            normals.insert(normals.end(), {p.normal_x, p.normal_y, p.normal_z});
            rgb.insert(rgb.end(), {p.r, p.g, p.b});
        }
        EXPECT_TRUE(test::sameBits(c.positions, xyz, "positions"));
        EXPECT_TRUE(test::sameBits(c.normals, normals, "normals"));
        EXPECT_TRUE(test::sameBits(c.colors, rgb, "colors"));
    }
}

// A double extra field (a scanner's time stamp) is a FLOAT64 field to PCL, with our bits.
TEST(PclReadsWhatWeWrite, DoubleFieldsAsFloat64) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    const PointCloud c = test::randomCloud(50, 3);
    const ExtraField& stamps = c.extras[1];
    ASSERT_TRUE(stamps.isDouble);
    test::TempDir tmp;
    for (auto e : {Encoding::Ascii, Encoding::Binary, Encoding::BinaryCompressed}) {
        SCOPED_TRACE(int(e));
        writeCloud(c, tmp.file("t.pcd"), {Format::Pcd, e});
        pcl::PCLPointCloud2 theirs;
        ASSERT_EQ(pcl::io::loadPCDFile(tmp.file("t.pcd"), theirs), 0);
        const auto f =
            std::find_if(theirs.fields.begin(), theirs.fields.end(),
                         [&](const pcl::PCLPointField& p) { return p.name == stamps.name; });
        ASSERT_NE(f, theirs.fields.end());
        EXPECT_EQ(f->datatype, pcl::PCLPointField::FLOAT64);
        std::vector<double> values(c.size());
        for (std::size_t i = 0; i < c.size(); ++i)
            std::memcpy(&values[i], &theirs.data[i * theirs.point_step + f->offset], 8);
        EXPECT_TRUE(test::sameBits(values, stamps.doubles, "gps_time"));
    }
}

}  // namespace
}  // namespace bde::io

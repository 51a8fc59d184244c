// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// What a field's name means: the alternate spellings PCL, PLY writers and the thesis use
// for one attribute, PCL's padding field, fields with COUNT > 1, and what BDE v2 refuses.
#include <cstring>
#include <sstream>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde::io {
namespace {

PointCloud read(const std::string& bytes, const std::string& name) {
    return readCloudFromMemory(bytes, name);
}

std::string pcd(const std::string& fields, const std::string& size, const std::string& type,
                const std::string& count, const std::string& row) {
    return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " +
           count + "\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n" + row + "\n";
}

std::string ply(const std::string& properties, const std::string& row) {
    return "ply\nformat ascii 1.0\nelement vertex 1\n" + properties + "end_header\n" + row + "\n";
}

TEST(FieldNames, EverySpellingOfANormalIsANormal) {
    const std::vector<float> normal = {0.6f, 0, 0.8f};
    EXPECT_EQ(read(pcd("x y z normal_x normal_y normal_z", "4 4 4 4 4 4", "F F F F F F",
                       "1 1 1 1 1 1", "1 2 3 0.6 0 0.8"),
                   "a.pcd")
                  .normals,
              normal);
    EXPECT_EQ(read(ply("property float x\nproperty float y\nproperty float z\n"
                       "property float nx\nproperty float ny\nproperty float nz\n",
                       "1 2 3 0.6 0 0.8"),
                   "a.ply")
                  .normals,
              normal);
}

TEST(FieldNames, EverySpellingOfAColourIsAColour) {
    const std::vector<std::uint8_t> colour = {200, 100, 7};
    const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
    for (const char* names :
         {"red green blue", "r g b", "diffuse_red diffuse_green diffuse_blue"}) {
        SCOPED_TRACE(names);
        std::istringstream split(names);
        std::string properties = xyz;
        for (std::string name; split >> name;) properties += "property uchar " + name + "\n";
        EXPECT_EQ(read(ply(properties, "1 2 3 200 100 7"), "c.ply").colors, colour);
    }
    // PCL's packed rgb: a float whose bits are 0x00RRGGBB (here 0x00C86407).
    float packed;
    const std::uint32_t bits = 0x00C86407u;
    std::memcpy(&packed, &bits, 4);
    char row[64];
    std::snprintf(row, sizeof row, "1 2 3 %.9g", packed);
    EXPECT_EQ(read(pcd("x y z rgb", "4 4 4 4", "F F F F", "1 1 1 1", row), "c.pcd").colors, colour);
    // A colour channel stored as float is not an 8-bit colour: it stays an extra field.
    const PointCloud floats =
        read(ply(xyz + "property float red\nproperty float green\nproperty float blue\n",
                 "1 2 3 0.5 0.25 1"),
             "f.ply");
    EXPECT_FALSE(floats.hasColors());
    ASSERT_EQ(floats.extras.size(), 3u);
    EXPECT_EQ(floats.extras[0].name, "red");
    EXPECT_EQ(floats.extras[0].values, std::vector<float>{0.5f});
}

TEST(FieldNames, PclsPaddingFieldIsSkippedAndCountsAboveOneAreNumbered) {
    // x y z, a 3-wide descriptor "h", PCL's padding "_" (COUNT 2), then intensity.
    const PointCloud c = read(pcd("x y z h _ intensity", "4 4 4 4 1 4", "F F F F U F",
                                  "1 1 1 3 2 1", "1 2 3 0.1 0.2 0.3 9 9 42"),
                              "h.pcd");
    EXPECT_EQ(c.positions, (std::vector<float>{1, 2, 3}));
    EXPECT_EQ(c.intensity, std::vector<float>{42});
    ASSERT_EQ(c.extras.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(c.extras[k].name, "h_" + std::to_string(k));
        EXPECT_EQ(c.extras[k].values, std::vector<float>{0.1f * float(k + 1)});
    }
}

std::string bdeError(const std::string& body) {
    try {
        read("2\n" + body, "v2.bde");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(FieldNames, BdeVersion2RefusesWhatItCannotMeanNamingLineAndKeyword) {
    const std::string one = "fields x y z\npoints 1\n1 2 3\n";
    EXPECT_EQ(bdeError("fields x y z\n" + one),
              "v2.bde: line 3: fields: the fields line appears twice");
    EXPECT_EQ(bdeError("fields x y z object\npoints 1\n1 2 3 0\n"),
              "v2.bde: line 2: fields: field 'object' is not allowed in version 2 (objects are "
              "blocks)");
    EXPECT_EQ(bdeError("fields x y z x\npoints 1\n1 2 3 4\n"),
              "v2.bde: line 2: fields: field 'x' repeats an attribute given before");
    EXPECT_EQ(bdeError("fields x y\npoints 1\n1 2\n"),
              "v2.bde: line 2: fields: expected fields x, y and z");
    EXPECT_EQ(bdeError("material diffuse 1 1 1\n" + one),
              "v2.bde: line 2: material: expected an object line before material");
    EXPECT_EQ(bdeError("organized 0 3\n" + one),
              "v2.bde: line 2: organized: expected width and height >= 1");
    EXPECT_EQ(bdeError("origin 1 nan 3\n" + one),
              "v2.bde: line 2: origin: expected three finite numbers");
    EXPECT_EQ(bdeError("teapot 1\n" + one),
              "v2.bde: line 2: teapot: unknown keyword, expected fields, viewpoint, origin, "
              "grid, organized, object, transform, material or points");
    EXPECT_EQ(bdeError("points 1\n1 2 3\n"),
              "v2.bde: line 2: points: expected a fields line before points");
    EXPECT_EQ(bdeError("fields x y z\npoints 2\n1 2 3\n"),
              "v2.bde: line 3: points: declares 2 points, the file ends after 1");
}

}  // namespace
}  // namespace bde::io

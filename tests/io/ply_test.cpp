// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// PLY specifics: big-endian bodies, elements before the vertex element, other scalar
// types, and the note when doubles are rounded to float.
#include <algorithm>
#include <cstring>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde::io {
namespace {

template <typename T>
void putBigEndian(std::string& out, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
}

TEST(Ply, ReadsBigEndianBodiesAfterAFaceElementWithLists) {
    std::string ply =
        "ply\nformat binary_big_endian 1.0\ncomment faces first, to be skipped\n"
        "element face 2\nproperty list uchar int vertex_indices\n"
        "element vertex 2\nproperty double x\nproperty float y\nproperty float z\n"
        "property short intensity\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "end_header\n";
    // Two faces: a triangle and a quad.
    ply += char(3);
    for (int v : {0, 1, 0}) putBigEndian<std::int32_t>(ply, v);
    ply += char(4);
    for (int v : {0, 1, 1, 0}) putBigEndian<std::int32_t>(ply, v);
    // Two vertices.
    putBigEndian<double>(ply, 0.5);
    putBigEndian<float>(ply, -1.25f);
    putBigEndian<float>(ply, 3.0f);
    putBigEndian<std::int16_t>(ply, -7);
    ply += "\x01\x02\x03";
    putBigEndian<double>(ply, 0.1);  // not exactly a float: rounded, with a note
    putBigEndian<float>(ply, 2.0f);
    putBigEndian<float>(ply, 4.0f);
    putBigEndian<std::int16_t>(ply, 300);
    ply += std::string("\xff\x80\x00", 3);
    ReadReport report;
    PointCloud c = readCloudFromMemory(ply, "be.ply", {}, &report);
    EXPECT_EQ(report.encoding, "binary_big_endian");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.positions, (std::vector<float>{0.5f, -1.25f, 3.0f, 0.1f, 2.0f, 4.0f}));
    EXPECT_EQ(c.intensity, (std::vector<float>{-7, 300}));
    EXPECT_EQ(c.colors, (std::vector<std::uint8_t>{1, 2, 3, 255, 128, 0}));
    ASSERT_EQ(report.notes.size(), 2u);
    EXPECT_EQ(report.notes[0], "skipped PLY element 'face' (2 entries)");
    EXPECT_EQ(report.notes[1],
              "coordinates: 1 values rounded to float relative to the origin (BDE stores positions "
              "as float)");
}

TEST(Ply, TruncatedListElementBeforeTheVertices) {
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement face 1\n"
        "property list uchar int vertex_indices\nelement vertex 1\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n";
    ply += char(100);  // claims 100 indices, has none
    try {
        readCloudFromMemory(ply, "t.ply");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "t.ply: byte 170: element face: file ends inside element 'face' "
                     "(expected 1 records)");
    }
}

TEST(Ply, AsciiWithCrLfLineEndsAndTabs) {
    std::string ply =
        "ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\n"
        "property float y\r\nproperty float z\r\nend_header\r\n1\t2\t3\r\n4 5 6\r\n";
    PointCloud c = readCloudFromMemory(ply, "crlf.ply");
    EXPECT_EQ(c.positions, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}

TEST(Ply, VertexListPropertiesAreRefusedByName) {
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nproperty list uchar float weights\nend_header\n0 0 0 1 1\n";
    try {
        readCloudFromMemory(ply, "l.ply");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "l.ply: line 3: property weights: list properties in the vertex "
                     "element are not supported");
    }
}

}  // namespace
}  // namespace bde::io

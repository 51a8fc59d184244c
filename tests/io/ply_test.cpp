// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// PLY specifics: big-endian bodies, elements before the vertex element, other scalar
// types, and the note when doubles are rounded to float.
#include <algorithm>
#include <cstdio>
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

// A PLY holding every scalar type as a vertex property and list elements with every
// integer count type before and after the vertices, written in each of the three
// encodings: what a reader must get the same from all three.
struct EveryTypePly {
    enum class Encoding { Ascii, Little, Big };
    static constexpr int kVertices = 3;

    template <typename T>
    static void put(std::string& out, T value, Encoding e) {
        if (e == Encoding::Ascii) {
            out += std::to_string(value) + ' ';
            return;
        }
        char b[sizeof(T)];
        std::memcpy(b, &value, sizeof(T));
        if (e == Encoding::Big) std::reverse(b, b + sizeof(T));
        out.append(b, sizeof(T));
    }
    static void endRecord(std::string& out, Encoding e) {
        if (e == Encoding::Ascii) out += '\n';
    }

    // A list element of `records` lists of 3 and then 4 indices, counts of type Count.
    template <typename Count>
    static void list(std::string& out, int records, Encoding e) {
        for (int r = 0; r < records; ++r) {
            const int n = 3 + r % 2;
            put<Count>(out, Count(n), e);
            for (int k = 0; k < n; ++k) put<std::int32_t>(out, k % kVertices, e);
            endRecord(out, e);
        }
    }

    static std::string write(Encoding e) {
        const char* format[] = {"ascii", "binary_little_endian", "binary_big_endian"};
        std::string ply = std::string("ply\nformat ") + format[int(e)] + " 1.0\n" +
                          "element face 2\nproperty list ushort int vertex_indices\n"
                          "element strip 3\nproperty list uint int vertex_indices\n"
                          "property short flag\n"
                          "element vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nproperty char c8\nproperty uchar u8\n"
                          "property short s16\nproperty ushort u16\nproperty int s32\n"
                          "property uint u32\nproperty double f64\n"
                          "element edge 2\nproperty list int int vertex_indices\n"
                          "property list char uchar tags\nend_header\n";
        list<std::uint16_t>(ply, 2, e);
        for (int r = 0; r < 3; ++r) {
            const int n = 3 + r % 2;
            put<std::uint32_t>(ply, n, e);
            for (int k = 0; k < n; ++k) put<std::int32_t>(ply, k, e);
            put<std::int16_t>(ply, std::int16_t(-300 * (r + 1)), e);
            endRecord(ply, e);
        }
        for (int v = 0; v < kVertices; ++v) {
            const float x = 0.5f * v - 1, y = 2.25f * v, z = -0.125f * v;
            if (e == Encoding::Ascii) {
                char text[64];
                std::snprintf(text, sizeof text, "%.9g %.9g %.9g ", x, y, z);
                ply += text;
            } else {
                put(ply, x, e), put(ply, y, e), put(ply, z, e);
            }
            put<std::int8_t>(ply, std::int8_t(-100 + v), e);
            put<std::uint8_t>(ply, std::uint8_t(200 + v), e);
            put<std::int16_t>(ply, std::int16_t(-30000 + v), e);
            put<std::uint16_t>(ply, std::uint16_t(60000 + v), e);
            put<std::int32_t>(ply, -2000000000 + 256 * v, e);
            put<std::uint32_t>(ply, 4000000000u + 256u * v, e);
            if (e == Encoding::Ascii)
                ply += "0.25\n";  // exactly a float
            else
                put<double>(ply, 0.25, e);
        }
        for (int r = 0; r < 2; ++r) {
            put<std::int32_t>(ply, 2, e);
            put<std::int32_t>(ply, 0, e);
            put<std::int32_t>(ply, 1, e);
            put<std::int8_t>(ply, 1, e);
            put<std::uint8_t>(ply, 7, e);
            endRecord(ply, e);
        }
        return ply;
    }
};

TEST(Ply, EveryPropertyTypeAndListCountReadsTheSameInEveryByteOrder) {
    using E = EveryTypePly::Encoding;
    const std::vector<std::pair<std::string, std::vector<double>>> expected = {
        {"c8", {-100, -99, -98}},
        {"u8", {200, 201, 202}},
        {"s16", {-30000, -29999, -29998}},
        {"u16", {60000, 60001, 60002}},
        {"s32", {-2000000000.0, -2000000000.0 + 256, -2000000000.0 + 512}},
        {"u32", {4000000000.0, 4000000256.0, 4000000512.0}},
        {"f64", {0.25, 0.25, 0.25}}};
    for (E e : {E::Ascii, E::Little, E::Big}) {
        SCOPED_TRACE("encoding " + std::to_string(int(e)));
        ReadReport report;
        const PointCloud c = readCloudFromMemory(EveryTypePly::write(e), "all.ply", {}, &report);
        ASSERT_EQ(c.size(), 3u);
        EXPECT_EQ(c.positions,
                  (std::vector<float>{-1, 0, 0, -0.5f, 2.25f, -0.125f, 0, 4.5f, -0.25f}));
        ASSERT_EQ(c.extras.size(), expected.size());
        for (std::size_t f = 0; f < expected.size(); ++f) {
            EXPECT_EQ(c.extras[f].name, expected[f].first);
            for (std::size_t i = 0; i < 3; ++i)
                EXPECT_EQ(c.extras[f].value(i), expected[f].second[i])
                    << expected[f].first << " of vertex " << i;
        }
    }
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

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Colour channels wider than a byte (PLY ushort/uint/short/int, PCD U 2 .. I 4) are read
// by LAS's rule: the high 8 bits of the type's range, or the values as they are when none
// exceeds 255; in ASCII and binary alike, whole or streamed. Negative colours and object
// indices are refused naming the point and the field.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"

#include "test_support.h"

namespace bde::io {
namespace {

struct Row {
    float x;
    long long r, g, b;
};

// A PLY of rows with red green blue of PLY type `type` (ushort, short, uint, int, char).
std::string plyWith(const std::string& type, const std::vector<Row>& rows, bool binary) {
    std::string out = "ply\nformat " + std::string(binary ? "binary_little_endian" : "ascii") +
                      " 1.0\nelement vertex " + std::to_string(rows.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\n";
    for (const char* c : {"red", "green", "blue"}) out += "property " + type + " " + c + "\n";
    out += "end_header\n";
    const std::size_t size = type == "char" ? 1 : type == "ushort" || type == "short" ? 2 : 4;
    for (const Row& row : rows) {
        if (!binary) {
            out += std::to_string(row.x) + " 0 0 " + std::to_string(row.r) + " " +
                   std::to_string(row.g) + " " + std::to_string(row.b) + "\n";
            continue;
        }
        const float xyz[3] = {row.x, 0, 0};
        out.append(reinterpret_cast<const char*>(xyz), 12);
        for (long long v : {row.r, row.g, row.b}) {
            const std::uint32_t bits = static_cast<std::uint32_t>(v);  // two's complement
            out.append(reinterpret_cast<const char*>(&bits), size);
        }
    }
    return out;
}

// The message of reading `path` ("" when it reads), which must name the file.
std::string errorOf(const std::string& path) {
    try {
        readCloud(path);
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
        return e.what();
    }
    return "";
}

std::vector<std::uint8_t> coloursOf(const std::string& text, const test::TempDir& tmp,
                                    ReadReport* report = nullptr) {
    const std::string path = tmp.file("colours.ply");
    test::writeText(path, text);
    return readCloud(path, {}, report).colors;
}

TEST(ColourDepth, WideChannelsKeepTheHighByteOfTheirTypeInAsciiAndBinary) {
    test::TempDir tmp;
    for (bool binary : {false, true}) {
        SCOPED_TRACE(binary ? "binary" : "ascii");
        ReadReport report;
        // ushort 300 once became 44 (wrapped) while 65535 became 255.
        EXPECT_EQ(
            coloursOf(plyWith("ushort", {{0, 300, 65535, 0}, {1, 0x8000, 257, 65280}}, binary), tmp,
                      &report),
            (std::vector<std::uint8_t>{1, 255, 0, 128, 1, 255}));
        EXPECT_EQ(report.notes.back(),
                  "red green blue: 16-bit colours reduced to their high 8 bits (BDE keeps 8-bit "
                  "sRGB)");
        EXPECT_EQ(coloursOf(plyWith("uint", {{0, 4000000000LL, 65535, 0xffffffffLL}}, binary), tmp),
                  (std::vector<std::uint8_t>{238, 0, 255}));
        EXPECT_EQ(coloursOf(plyWith("short", {{0, 32767, 256, 0}}, binary), tmp),
                  (std::vector<std::uint8_t>{255, 2, 0}));
        EXPECT_EQ(coloursOf(plyWith("int", {{0, 2147483647LL, 1 << 23, 0}}, binary), tmp),
                  (std::vector<std::uint8_t>{255, 1, 0}));
    }
}

TEST(ColourDepth, PcdChannelsOfTwoBytesFollowTheSameRule) {
    test::TempDir tmp;
    const std::string path = tmp.file("u2.pcd");
    test::writeText(path,
                    "# .PCD v0.7\nFIELDS x y z r g b\nSIZE 4 4 4 2 2 2\nTYPE F F F U U U\n"
                    "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0 0 300 65535 0\n");
    EXPECT_EQ(readCloud(path).colors, (std::vector<std::uint8_t>{1, 255, 0}));
}

TEST(ColourDepth, WideChannelsThatNeverExceed255AreTakenAsBytesWithANote) {
    test::TempDir tmp;
    for (bool binary : {false, true}) {
        ReadReport report;
        EXPECT_EQ(
            coloursOf(plyWith("ushort", {{0, 200, 255, 0}, {1, 0, 0, 7}}, binary), tmp, &report),
            (std::vector<std::uint8_t>{200, 255, 0, 0, 0, 7}));
        EXPECT_EQ(report.notes.back(),
                  "red green blue: no value exceeds 255, so the colours were taken as 8-bit");
    }
}

TEST(ColourDepth, WhatBdeWritesWideReadsBackWithoutANote) {
    // c x 257 is what BDE's LAS writer makes of a byte: nothing lost, nothing to say.
    test::TempDir tmp;
    ReadReport report;
    EXPECT_EQ(coloursOf(plyWith("ushort", {{0, 255 * 257, 1 * 257, 0}}, true), tmp, &report),
              (std::vector<std::uint8_t>{255, 1, 0}));
    for (const std::string& note : report.notes) EXPECT_EQ(note.find("colours"), std::string::npos);
}

TEST(ColourDepth, NegativeColoursAndObjectIndicesAreRefusedNamingThePointAndField) {
    test::TempDir tmp;
    for (bool binary : {false, true}) {
        SCOPED_TRACE(binary ? "binary" : "ascii");
        for (const std::string type : {"char", "short", "int"}) {
            const std::string path = tmp.file(type + ".ply");
            test::writeText(path, plyWith(type, {{0, 1, 2, 3}, {1, 5, -1, 0}}, binary));
            EXPECT_NE(errorOf(path).find(
                          "point 2: green: expected a colour value of 0 or more, found -1"),
                      std::string::npos)
                << type;
        }
        const std::string path = tmp.file("object.ply");
        std::string ply = "ply\nformat " + std::string(binary ? "binary_little_endian" : "ascii") +
                          " 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nproperty int object\nend_header\n";
        if (binary) {
            const float xyz[3] = {0, 0, 0};
            const std::int32_t object = -1;
            ply.append(reinterpret_cast<const char*>(xyz), 12);
            ply.append(reinterpret_cast<const char*>(&object), 4);
        } else {
            ply += "0 0 0 -1\n";
        }
        test::writeText(path, ply);
        EXPECT_NE(
            errorOf(path).find("point 1: object: expected a non-negative object index, found -1"),
            std::string::npos);
    }
}

TEST(ColourDepth, ALaterChunkAbove255StartsAStreamedReadOverAsWide) {
    // The first ten rows are bytes, the rest 16-bit: the whole read takes them all as
    // 16-bit, so a stream that handed out bytes first starts over.
    test::TempDir tmp;
    std::vector<Row> rows;
    for (int i = 0; i < 30; ++i)
        rows.push_back({float(i), i < 10 ? i : 1000 * i, 7, i < 10 ? 0 : 65535});
    for (bool binary : {false, true}) {
        const std::string path = tmp.file("late.ply");
        test::writeText(path, plyWith("ushort", rows, binary));
        const PointCloud whole = readCloud(path);
        ASSERT_EQ(whole.colors[3 * 29], (1000 * 29) >> 8);
        ASSERT_EQ(whole.colors[3 * 9], 0);  // 9 >> 8
        for (std::size_t chunk : {std::size_t(1), std::size_t(7)}) {
            struct Collect : ChunkConsumer {
                void begin(const StreamInfo&) override { cloud = PointCloud{}, ++begins; }
                void chunk(const PointCloud& c) override {
                    cloud.colors.insert(cloud.colors.end(), c.colors.begin(), c.colors.end());
                }
                PointCloud cloud;
                int begins = 0;
            } got;
            streamCloud(path, {}, got, chunk);
            EXPECT_EQ(got.cloud.colors, whole.colors);
            EXPECT_EQ(got.begins, 2);
        }
    }
}

}  // namespace
}  // namespace bde::io

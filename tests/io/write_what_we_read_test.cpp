// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// What BDE writes, BDE reads back with the same meaning: extra fields whose names are
// attributes elsewhere (a double "rgb" from PCD, float colour channels or a float
// "object"), and object indices of many objects; what a format cannot hold is refused at
// write time with the reason, never written and then refused on reading.
#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "formats.h"  // modules/io/src: the row writers, for sizes no test can allocate
#include "test_support.h"

namespace bde::io {
namespace {

// Writes `cloud` as `format` and reads it back, returning the notes of the write.
PointCloud roundTrip(const PointCloud& cloud, Format format, std::vector<std::string>& notes) {
    const std::string bytes = encodeCloud(cloud, format, Encoding::Ascii, &notes);
    return readCloudFromMemory(bytes, "back." + formatName(format), {format, true});
}

const ExtraField* extra(const PointCloud& c, const std::string& name) {
    for (const ExtraField& e : c.extras)
        if (e.name == name) return &e;
    return nullptr;
}

TEST(WhatBdeWritesItReads, FieldsNamedLikeAttributesKeepTheirValues) {
    // PCD's rgb as F 8 (not a packed colour), PLY's red green blue and object as float.
    const PointCloud pcd = readCloudFromMemory(
        "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\n"
        "HEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 0.25\n4 5 6 1e6\n",
        "a.pcd");
    const PointCloud ply = readCloudFromMemory(
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
        "property float object\nend_header\n1 2 3 0.5 0.25 1 2.5\n4 5 6 0 1 0.75 7\n",
        "a.ply");
    ASSERT_FALSE(pcd.hasColors());
    ASSERT_FALSE(ply.hasColors());
    ASSERT_FALSE(ply.hasObjectIndex());
    for (const PointCloud* cloud : {&pcd, &ply})
        for (Format format : {Format::Bde, Format::Pcd, Format::Ply}) {
            SCOPED_TRACE(formatName(format));
            std::vector<std::string> notes;
            const PointCloud back = roundTrip(*cloud, format, notes);
            EXPECT_EQ(back.hasColors(), false);
            EXPECT_EQ(back.hasObjectIndex(), false);
            ASSERT_EQ(back.extras.size(), cloud->extras.size());
            for (const ExtraField& e : cloud->extras) {
                // Its own name where the format's reader keeps it an extra field, else
                // "<name>_value", said in a note.
                const ExtraField* same = extra(back, e.name);
                const ExtraField* renamed = extra(back, e.name + "_value");
                ASSERT_TRUE(same || renamed) << e.name;
                EXPECT_EQ((same ? same : renamed)->values, e.values) << e.name;
                if (renamed) {
                    const std::string note =
                        "extra field '" + e.name + "' written as '" + e.name + "_value'";
                    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [&](auto& n) {
                        return n.rfind(note, 0) == 0;
                    })) << note;
                }
            }
        }
}

TEST(WhatBdeWritesItReads, ObjectIndicesUpToThePointCountRoundTrip) {
    // 70,000 points, each its own object: PCD and PLY keep the index (their objects are
    // named by number on reading), up to the point count.
    PointCloud many = test::randomCloud(70000, 3);
    many.extras.clear();
    many.objects.resize(70000);
    many.objectIndex.resize(70000);
    for (std::uint32_t i = 0; i < 70000; ++i) many.objectIndex[i] = i;
    for (Format format : {Format::Pcd, Format::Ply, Format::Bde}) {
        SCOPED_TRACE(formatName(format));
        std::vector<std::string> notes;
        const PointCloud back = roundTrip(many, format, notes);
        ASSERT_EQ(back.objects.size(), 70000u);
        EXPECT_TRUE(test::sameBits(back.objectIndex, many.objectIndex, "object index"));
    }
    // Ten points in objects 0 and 69,999 (the others empty): BDE keeps every object; PCD
    // and PLY, which could not read the index back, refuse to write it and say why.
    PointCloud sparse = test::randomCloud(10, 4);
    sparse.extras.clear();
    sparse.objects.resize(70000);
    sparse.objectIndex.assign(10, 0);
    sparse.objectIndex[9] = 69999;
    std::vector<std::string> notes;
    EXPECT_EQ(roundTrip(sparse, Format::Bde, notes).objects.size(), 70000u);
    for (Format format : {Format::Pcd, Format::Ply}) {
        try {
            encodeCloud(sparse, format, Encoding::Ascii, &notes);
            ADD_FAILURE() << formatName(format) << " wrote an index it cannot read back";
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("this cloud uses index 69999: write BDE"),
                      std::string::npos)
                << e.what();
        }
    }
}

// What the PCD reader refuses (a WIDTH beyond 32 bits, a binary body of 4 GiB), the
// writer refuses before it writes a byte: never a file BDE then cannot read.
TEST(WhatBdeWritesItReads, APcdTheReaderWouldRefuseIsNeverWritten) {
    PointCloud prototype = test::randomCloud(1, 1);  // x y z and more: well over 4 bytes a point
    prototype.extras.clear();
    detail::CloudSummary huge;
    huge.points = std::size_t(1) << 32;
    huge.width = 0;
    std::vector<std::string> notes;
    for (bool binary : {false, true}) {
        try {
            detail::pcdRowWriter(binary)->header(prototype, huge, notes);
            ADD_FAILURE() << "no error";
        } catch (const UsageError& e) {
            EXPECT_EQ(std::string(e.what()),
                      "4294967296 points: a PCD holds at most 4294967295 (its WIDTH is 32-bit); "
                      "write PLY or BDE");
        }
    }
    detail::CloudSummary big;  // fits WIDTH, not a binary body
    big.points = std::size_t(1) << 30;
    EXPECT_NO_THROW(detail::pcdRowWriter(false)->header(prototype, big, notes));
    try {
        detail::pcdRowWriter(true)->header(prototype, big, notes);
        ADD_FAILURE() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("a binary PCD body is under 4 GiB"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace bde::io

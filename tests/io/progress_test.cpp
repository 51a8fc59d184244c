// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing report how far they are (ReadOptions/WriteOptions::progress) in
// every format and encoding, and reporting changes nothing that is read or written.
#include <gtest/gtest.h>

#include "bde/io/cloud_io.h"

#include "encodings.h"
#include "progress_record.h"
#include "test_support.h"

namespace bde::io {
namespace {

class ProgressOfFormats : public ::testing::TestWithParam<test::FormatEncoding> {};

TEST_P(ProgressOfFormats, WritingAndReadingReportAndChangeNothing) {
    const test::FormatEncoding l = GetParam();
    const std::string name = test::testNameOf(l);
    PointCloud cloud = test::randomCloud(20000, 3);
    if (l.format == Format::Xyz) {  // XYZ holds positions and normals only
        PointCloud xyz;
        xyz.positions = cloud.positions;
        xyz.normals = cloud.normals;
        xyz.width = cloud.width;
        cloud = xyz;
    }
    test::TempDir tmp;
    const std::string quiet = tmp.file("quiet"), reported = tmp.file("reported");
    writeCloud(cloud, quiet, {l.format, l.encoding});
    test::ProgressRecord writing, reading;
    WriteOptions w{l.format, l.encoding};
    w.progress = test::recordInto(writing);
    writeCloud(cloud, reported, w);
    test::expectProgressContract(writing, "writing " + name);
    EXPECT_EQ(test::readText(reported), test::readText(quiet)) << "reporting changed the bytes";

    ReadOptions r{l.format};
    r.progress = test::recordInto(reading);
    const PointCloud back = readCloud(reported, r);
    test::expectProgressContract(reading, "reading " + name);
    test::expectSamePoints(back, readCloud(quiet, {l.format}));
    if (l.encoding != Encoding::BinaryCompressed) {  // one block: only start and end
        EXPECT_TRUE(test::reportsMidway(writing)) << name;
    }
    EXPECT_TRUE(test::reportsMidway(reading)) << name;
}

INSTANTIATE_TEST_SUITE_P(Io, ProgressOfFormats, ::testing::ValuesIn(test::allEncodings(true)),
                         [](const auto& info) { return test::testNameOf(info.param); });

}  // namespace
}  // namespace bde::io

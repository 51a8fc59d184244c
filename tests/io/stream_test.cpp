// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Streamed reads and conversions (cloud_stream.h) give what the whole-cloud functions give:
// the same points bit for bit, the same report, the same bytes written, whatever the chunk
// size, including files whose later chunks change what the first ones were read with.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "bde/core/error.h"
#include "bde/io/cloud_stream.h"

#include "encodings.h"
#include "progress_record.h"
#include "test_support.h"

namespace bde::io {
namespace {

// The chunks of a streamed read, one after another.
class Collect : public ChunkConsumer {
  public:
    void begin(const StreamInfo& info) override {
        info_ = info;
        cloud = PointCloud{};
        chunks = 0;
        ++begins;
    }
    void chunk(const PointCloud& c) override {
        EXPECT_EQ(c.height, 1u);
        EXPECT_EQ(c.origin, chunks ? cloud.origin : c.origin);
        if (chunks++ == 0)
            cloud = c;
        else
            appendPoints(cloud, c);  // bde/core/point_cloud.h
    }
    PointCloud cloud;
    StreamInfo info_;
    int chunks = 0, begins = 0;
};

void expectSameReport(const ReadReport& a, const ReadReport& b) {
    EXPECT_EQ(a.format, b.format);
    EXPECT_EQ(a.encoding, b.encoding);
    EXPECT_EQ(a.pointsRead, b.pointsRead);
    EXPECT_EQ(a.invalidDropped, b.invalidDropped);
    EXPECT_EQ(a.invalidKept, b.invalidKept);
    EXPECT_EQ(a.notes, b.notes);
}

// streamCloud in chunks of 1, 7 and kChunkPoints equals readCloud, bit for bit.
void expectStreamedReadIsWhole(const std::string& path, bool keepInvalid, int expectedBegins = -1,
                               bool oneBlock = true) {
    ReadOptions options;
    options.keepInvalid = keepInvalid;
    ReadReport wholeReport;
    const PointCloud whole = readCloud(path, options, &wholeReport);
    for (std::size_t chunk : {std::size_t(1), std::size_t(7), kChunkPoints}) {
        SCOPED_TRACE("chunks of " + std::to_string(chunk));
        Collect got;
        const ReadReport report = streamCloud(path, options, got, chunk);
        expectSameReport(report, wholeReport);
        test::expectSamePoints(got.cloud, whole);
        EXPECT_TRUE(test::sameBits(got.cloud.objectIndex, whole.objectIndex, "objects"));
        EXPECT_EQ(got.cloud.origin, whole.origin);
        EXPECT_EQ(got.cloud.grid.scale, whole.grid.scale);
        EXPECT_EQ(got.cloud.grid.offset, whole.grid.offset);
        EXPECT_EQ(got.cloud.viewpoint.position, whole.viewpoint.position);
        EXPECT_EQ(got.cloud.objects.size(), whole.objects.size());
        if (oneBlock) {
            EXPECT_EQ(got.info_.declared, wholeReport.pointsRead);
        }
        if (expectedBegins > 0 && chunk == 7) {
            EXPECT_EQ(got.begins, expectedBegins);
        }
    }
}

// convertCloud in chunks of 7 writes what writeCloud(readCloud()) writes, with the same
// notes, to a file and through a descriptor (a counting pass, no patching).
void expectConversionIsWhole(const std::string& in, const test::FormatEncoding& to,
                             bool keepInvalid, const test::TempDir& tmp) {
    SCOPED_TRACE("to " + to.name() + (keepInvalid ? ", invalid kept" : ""));
    ReadOptions read;
    read.keepInvalid = keepInvalid;
    WriteOptions write;
    write.format = to.format;
    write.encoding = to.encoding;
    ReadReport report;
    const PointCloud cloud = readCloud(in, read, &report);
    std::vector<std::string> wholeNotes = report.notes;
    writeCloud(cloud, tmp.file("whole.out"), write, &wholeNotes);
    const std::string expected = test::readText(tmp.file("whole.out"));

    std::vector<std::string> notes;
    const ConvertReport converted =
        convertCloud(in, tmp.file("streamed.out"), read, write, &notes, {}, 7);
    EXPECT_EQ(test::readText(tmp.file("streamed.out")), expected);
    EXPECT_EQ(notes, wholeNotes);
    EXPECT_EQ(converted.written, cloud.size());
    EXPECT_EQ(converted.fields, cloud.fieldNames());
    EXPECT_EQ(converted.height, cloud.height);
    expectSameReport(converted.read, report);

    const int fd = ::open(tmp.file("through.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    std::vector<std::string> throughNotes;
    convertCloud(in, "/dev/fd/" + std::to_string(fd), read, write, &throughNotes, {}, 7);
    ::close(fd);
    EXPECT_EQ(test::readText(tmp.file("through.out")), expected);
    EXPECT_EQ(throughNotes, wholeNotes);
}

std::vector<test::FormatEncoding> everyOutput() {
    std::vector<test::FormatEncoding> all = test::allEncodings(true);
    all.push_back({Format::Las, Encoding::Binary});
    return all;
}

// 40 points with every attribute, two of them invalid, laid out 8 x 5.
PointCloud organizedWithInvalid() {
    PointCloud c = test::randomCloud(40, 7);
    c.positions[3 * 3] = std::numeric_limits<float>::quiet_NaN();
    c.positions[3 * 17 + 2] = std::numeric_limits<float>::infinity();
    c.width = 8;
    c.height = 5;
    c.viewpoint.position = {1, 2, 3};
    return c;
}

TEST(Stream, EveryFormatReadInChunksIsTheWholeRead) {
    test::TempDir tmp;
    for (const auto& fe : everyOutput()) {
        SCOPED_TRACE(fe.name());
        PointCloud c = organizedWithInvalid();
        if (fe.format == Format::Las) c = test::randomCloud(40, 7);  // LAS has no NaN
        WriteOptions w;
        w.format = fe.format;
        w.encoding = fe.encoding;
        const std::string path = tmp.file("in." + test::testNameOf(fe));
        writeCloud(c, path, w);
        expectStreamedReadIsWhole(path, false);
        expectStreamedReadIsWhole(path, true);
    }
}

TEST(Stream, EveryConversionInChunksWritesTheWholeConversionsBytes) {
    test::TempDir tmp;
    for (const auto& from : everyOutput()) {
        SCOPED_TRACE("from " + from.name());
        PointCloud c = organizedWithInvalid();
        if (from.format == Format::Las) c = test::randomCloud(40, 7);
        WriteOptions w;
        w.format = from.format;
        w.encoding = from.encoding;
        const std::string path = tmp.file("in." + test::testNameOf(from));
        writeCloud(c, path, w);
        for (const auto& to : everyOutput()) {
            expectConversionIsWhole(path, to, false, tmp);
            if (to.format != Format::Las) expectConversionIsWhole(path, to, true, tmp);
        }
    }
}

// Double coordinates whose first large value comes after the first chunk: the points
// before it were handed out with a zero origin, so the read starts over with the origin.
std::string lateLargeCoordinates(const std::string& format) {
    std::string rows;
    for (int i = 0; i < 20; ++i) {
        const double base = i < 10 ? 0.5 : 500000.0;
        rows += std::to_string(base + 0.125 * i) + " " + std::to_string(2.25 + i) + " " +
                std::to_string(-3.0 - 0.01 * i) + "\n";
    }
    if (format == "xyz") return "# x y z\n" + rows;
    if (format == "pcd")
        return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n"
               "WIDTH 20\nHEIGHT 1\nPOINTS 20\nDATA ascii\n" +
               rows;
    return "ply\nformat ascii 1.0\nelement vertex 20\nproperty double x\nproperty double y\n"
           "property double z\nend_header\n" +
           rows;
}

TEST(Stream, ALateLargeCoordinateRestartsTheReadWithTheWholeReadsOrigin) {
    test::TempDir tmp;
    for (const char* format : {"xyz", "pcd", "ply"}) {
        SCOPED_TRACE(format);
        const std::string path = tmp.file(std::string("late.") + format);
        test::writeText(path, lateLargeCoordinates(format));
        EXPECT_EQ(readCloud(path).origin, Eigen::Vector3d(0, 2, -3));  // the first point, floored
        expectStreamedReadIsWhole(path, false, 2);
        for (const auto& to : everyOutput()) expectConversionIsWhole(path, to, false, tmp);
    }
}

// The whole read of `path` fails with a message holding `part`; streamed in chunks of
// `chunk`, it fails with the same message.
void expectTheWholeReadsError(const std::string& path, std::size_t chunk, const char* part) {
    std::string wholeError, streamError;
    try {
        readCloud(path);
    } catch (const InputError& e) {
        wholeError = e.what();
    }
    Collect got;
    try {
        streamCloud(path, {}, got, chunk);
    } catch (const InputError& e) {
        streamError = e.what();
    }
    EXPECT_NE(wholeError.find(part), std::string::npos) << wholeError;
    EXPECT_EQ(streamError, wholeError);
}

// A coordinate beyond float range beside an infinite one (no finite point yet): the origin
// comes from the first finite point, later, and the error names it as the whole read does.
TEST(Stream, ACoordinateBeyondFloatBeforeTheFirstFinitePointFailsAsTheWholeRead) {
    test::TempDir tmp;
    for (const char* second : {"0.5 0.5 0.5", "5000.5 1.5 1"}) {
        SCOPED_TRACE(second);
        const std::string path = tmp.file("beyond.ply");
        test::writeText(path,
                        "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\n"
                        "property double y\nproperty double z\nend_header\ninf 1e300 0\n" +
                            std::string(second) + "\n");
        expectTheWholeReadsError(path, 1, "beyond float range");
    }
}

// The whole read parses every row before it converts coordinates: a bad row late in the
// file is its error, not an early coordinate beyond float range. So is the stream's.
TEST(Stream, ABadRowAfterACoordinateBeyondFloatIsTheErrorAsInTheWholeRead) {
    test::TempDir tmp;
    std::string rows = "1e200 0 0\n0.5 0 0\n";
    for (int i = 0; i < 10; ++i) rows += "0.25 0.5 0.75\n";
    const std::string path = tmp.file("late_bad_row.pcd");
    test::writeText(path,
                    "# .PCD v0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 13\nHEIGHT 1\n"
                    "POINTS 13\nDATA ascii\n" +
                        rows + "1 2\n");
    expectTheWholeReadsError(path, 3, "point 13: z: expected a number");
}

// A LAS file whose first ten colours are at most 255 and the others 16-bit: the whole read
// takes them all as 16-bit, so a stream that began with 8-bit starts over.
TEST(Stream, LasColoursThatTurnSixteenBitLaterRestartTheRead) {
    test::TempDir tmp;
    PointCloud c = test::randomCloud(30, 3);
    c.extras.clear();
    const std::string path = tmp.file("late16.las");
    writeCloud(c, path);
    std::string las = test::readText(path);
    std::uint32_t pointOffset;
    std::uint16_t recordLength;
    std::memcpy(&pointOffset, las.data() + 96, 4);
    std::memcpy(&recordLength, las.data() + 105, 2);
    const int format = static_cast<unsigned char>(las[104]);
    ASSERT_EQ(format, 2);  // x y z intensity rgb: rgb at byte 20 of each record
    for (std::size_t i = 0; i < 10; ++i)
        for (int k = 0; k < 3; ++k) {
            const std::uint16_t small = static_cast<std::uint16_t>(i * 20 + k);
            std::memcpy(las.data() + pointOffset + i * recordLength + 20 + 2 * k, &small, 2);
        }
    test::writeText(path, las);
    expectStreamedReadIsWhole(path, false, 2);
    for (const auto& to : everyOutput()) expectConversionIsWhole(path, to, false, tmp);
}

TEST(Stream, TheBundledCloudsConvertInChunksToTheSameBytes) {
    test::TempDir tmp;
    for (const char* name : {"bun0.pcd", "bun_zipper.ply", "lamppost.pcd", "milk_color.pcd",
                             "table_scene_mug_stereo_textured.pcd", "room.bde", "example_v2.bde"}) {
        SCOPED_TRACE(name);
        const std::string in = test::dataPath(name);
        for (const auto& to : {test::FormatEncoding{Format::Pcd, Encoding::Binary},
                               test::FormatEncoding{Format::Ply, Encoding::Ascii},
                               test::FormatEncoding{Format::Bde, Encoding::Ascii}})
            expectConversionIsWhole(in, to, false, tmp);
        expectStreamedReadIsWhole(in, true);
    }
}

TEST(Stream, AFileWithDroppedPointsGetsItsHeaderPatchedToTheCountWritten) {
    test::TempDir tmp;
    const std::string in = tmp.file("organized.pcd");
    writeCloud(organizedWithInvalid(), in);
    const ConvertReport r = convertCloud(in, tmp.file("out.pcd"), {}, {}, nullptr, {}, 7);
    EXPECT_TRUE(r.streamed);
    EXPECT_EQ(r.written, 38u);
    EXPECT_EQ(r.read.invalidDropped, 2u);
    EXPECT_EQ(r.height, 1u);  // no longer organized
    EXPECT_NE(test::readText(tmp.file("out.pcd")).find("\nWIDTH 38\nHEIGHT 1\n"),
              std::string::npos);
    EXPECT_EQ(readCloud(tmp.file("out.pcd")).size(), 38u);
}

// A conversion's progress keeps the contract (0 first, rising, 1 last) whether or not it
// needs a counting pass, and a counting pass (LAS's statistics; a descriptor, which cannot
// be patched) is the first half of the bar, reported as it goes, not a silent wait.
TEST(Stream, AConversionsProgressRisesThroughItsCountingPass) {
    test::TempDir tmp;
    const std::string in = tmp.file("in.pcd");
    writeCloud(test::randomCloud(20000, 4), in);
    struct Case {
        const char* name;
        Format to;
        bool throughDescriptor, counts;
    };
    for (const Case& c : {Case{"to a PCD file", Format::Pcd, false, false},
                          Case{"to a LAS file", Format::Las, false, true},
                          Case{"to a PCD descriptor", Format::Pcd, true, true}}) {
        SCOPED_TRACE(c.name);
        WriteOptions write;
        write.format = c.to;
        test::ProgressRecord converting;
        std::string out = tmp.file("out");
        const int fd =
            c.throughDescriptor ? ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644) : -1;
        if (c.throughDescriptor) out = "/dev/fd/" + std::to_string(fd);
        const ConvertReport r =
            convertCloud(in, out, {}, write, nullptr, test::recordInto(converting), 500);
        if (fd >= 0) ::close(fd);
        EXPECT_TRUE(r.streamed);
        test::expectProgressContract(converting, c.name);
        const auto between = [&](double lo, double hi) {
            return std::any_of(converting.fractions.begin(), converting.fractions.end(),
                               [&](double f) { return f > lo && f < hi; });
        };
        EXPECT_TRUE(between(0.0, 1.0)) << "no report midway";
        if (c.counts) {
            EXPECT_TRUE(between(0.0, 0.5)) << "the counting pass reported nothing";
            EXPECT_TRUE(between(0.5, 1.0)) << "the writing pass reported nothing";
        }
    }
    // A read that starts over (a late large coordinate) does not run the bar backwards.
    const std::string late = tmp.file("late.pcd");
    test::writeText(late, lateLargeCoordinates("pcd"));
    for (const Format to : {Format::Pcd, Format::Las}) {
        WriteOptions write;
        write.format = to;
        test::ProgressRecord converting;
        convertCloud(late, tmp.file("late.out"), {}, write, nullptr, test::recordInto(converting),
                     7);
        test::expectProgressContract(converting, "the restarted read");
    }
}

TEST(Stream, WhatIsReadWholeSaysSo) {
    test::TempDir tmp;
    const std::string in = tmp.file("in.pcd");
    writeCloud(test::randomCloud(20, 1), in);
    EXPECT_TRUE(convertCloud(in, tmp.file("a.ply"), {}, {}, nullptr, {}, 7).streamed);
    EXPECT_TRUE(convertCloud(in, tmp.file("a.las"), {}, {}, nullptr, {}, 7).streamed);
    WriteOptions compressed;
    compressed.encoding = Encoding::BinaryCompressed;
    EXPECT_FALSE(convertCloud(in, tmp.file("a.pcd"), {}, compressed, nullptr, {}, 7).streamed);
    EXPECT_FALSE(convertCloud(test::dataPath("room.bde"), tmp.file("b.ply"), {}, {}, nullptr, {}, 7)
                     .streamed);
    Collect got;
    streamCloud(test::dataPath("example_v2.bde"), {}, got, 7);
    EXPECT_FALSE(got.info_.streamed);
}

// BDE streams a points block at a time: two blocks stream (the count in the output header
// is patched to their sum); a header line after a block makes the read a whole one.
TEST(Stream, BdeBlocksStreamAndALateHeaderLineFallsBackToAWholeRead) {
    test::TempDir tmp;
    const std::string rows = "points 2\n0 0 0\n1 0 0\npoints 3\n0 1 0\n1 1 0\n2 2 2\n";
    test::writeText(tmp.file("blocks.bde"), "2\nfields x y z\n" + rows);
    test::writeText(tmp.file("late.bde"), "2\nfields x y z\n" + rows + "viewpoint 1 2 3 1 0 0 0\n");
    for (const char* name : {"blocks.bde", "late.bde"}) {
        SCOPED_TRACE(name);
        const std::string in = tmp.file(name);
        expectStreamedReadIsWhole(in, false, -1, false);  // declared: the first block's
        for (const auto& to : everyOutput()) expectConversionIsWhole(in, to, false, tmp);
    }
    EXPECT_TRUE(convertCloud(tmp.file("blocks.bde"), tmp.file("b.pcd"), {}, {}).streamed);
    EXPECT_FALSE(convertCloud(tmp.file("late.bde"), tmp.file("l.pcd"), {}, {}).streamed);
    EXPECT_EQ(readCloud(tmp.file("l.pcd")).viewpoint.position, Eigen::Vector3f(1, 2, 3));
}

// LAS holds no NaN: kept invalid points are refused as the whole path refuses them, after
// the first pass and before anything is written.
TEST(Stream, InvalidPointsKeptForLasAreRefusedAsByTheWholePath) {
    test::TempDir tmp;
    const std::string in = tmp.file("organized.pcd");
    writeCloud(organizedWithInvalid(), in);
    test::writeText(tmp.file("out.las"), "precious");
    ReadOptions keep;
    keep.keepInvalid = true;
    std::string wholeError, streamError;
    try {
        writeCloud(readCloud(in, keep), tmp.file("out.las"));
    } catch (const UsageError& e) {
        wholeError = e.what();
    }
    try {
        convertCloud(in, tmp.file("out.las"), keep, {}, nullptr, {}, 7);
    } catch (const UsageError& e) {
        streamError = e.what();
    }
    EXPECT_NE(wholeError.find("LAS has no NaN or Inf coordinates; 2 points"), std::string::npos)
        << wholeError;
    EXPECT_EQ(streamError, wholeError);
    EXPECT_EQ(test::readText(tmp.file("out.las")), "precious");
}

// A bad row in a later chunk: the same error as the whole read, and whatever was at the
// output path is still there.
TEST(Stream, ABadRowInALaterChunkFailsAsTheWholeReadAndLeavesTheOutputAlone) {
    test::TempDir tmp;
    std::string pcd = encodeCloud(test::randomCloud(30, 2), Format::Pcd, Encoding::Ascii);
    const std::size_t row = pcd.find('\n', pcd.find("DATA ascii") + 11 + 200);
    pcd.insert(row + 1, "1 2 oops\n");
    test::writeText(tmp.file("bad.pcd"), pcd);
    test::writeText(tmp.file("out.ply"), "precious");
    std::string wholeError, streamError;
    try {
        readCloud(tmp.file("bad.pcd"));
    } catch (const InputError& e) {
        wholeError = e.what();
    }
    try {
        convertCloud(tmp.file("bad.pcd"), tmp.file("out.ply"), {}, {}, nullptr, {}, 7);
    } catch (const InputError& e) {
        streamError = e.what();
    }
    EXPECT_FALSE(wholeError.empty());
    EXPECT_EQ(streamError, wholeError);
    EXPECT_EQ(test::readText(tmp.file("out.ply")), "precious");
}

}  // namespace
}  // namespace bde::io

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// LAS against an independent writer and reader (tests/io/las_tool.py, written from the
// ASPRS specification with Python's struct module): every point format 0-10 read field
// by field, BDE's LAS checked by that reader, round trips bit for bit, bad headers.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"

#include "test_support.h"

namespace bde::io {
namespace {

// What las_tool.py says the points hold: its column names and one row of values each.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::size_t column(const std::string& name) const {
        auto it = std::find(columns.begin(), columns.end(), name);
        if (it == columns.end()) throw std::runtime_error("no column " + name);
        return std::size_t(it - columns.begin());
    }
};

Table parseTable(const std::string& text) {
    std::istringstream lines(text);
    Table t;
    std::string line;
    std::getline(lines, line);
    std::istringstream names(line);
    for (std::string n; names >> n;) t.columns.push_back(n);
    while (std::getline(lines, line)) {
        std::istringstream values(line);
        std::vector<double>& row = t.rows.emplace_back();
        for (std::string v; values >> v;) row.push_back(std::strtod(v.c_str(), nullptr));
        EXPECT_EQ(row.size(), t.columns.size()) << line;
    }
    return t;
}

std::string lasTool(const std::string& arguments) {
    const test::CommandResult r =
        test::run("python3 " + std::string(BDE_TEST_IO_DIR) + "/las_tool.py " + arguments);
    EXPECT_EQ(r.exitCode, 0) << arguments << ": " << r.stderrText;
    return r.stdoutText;
}

// Writes a LAS file with las_tool.py; returns what its points hold.
Table writeWithTool(const std::string& las, const std::string& options) {
    const std::string expected = las + ".txt";
    lasTool("write " + las + " " + expected + " " + options);
    return parseTable(test::readText(expected));
}

const ExtraField* extra(const PointCloud& c, const std::string& name) {
    for (const ExtraField& e : c.extras)
        if (e.name == name) return &e;
    return nullptr;
}

// Every column of the table against the cloud: coordinates as the float positions
// relative to the origin (bit for bit), colours as their high byte when 16-bit, the
// rest as fields, exactly (float fields hold the values' float).
void expectCloudHolds(const PointCloud& c, const Table& t, bool sixteenBitColours = true) {
    ASSERT_EQ(c.size(), t.rows.size());
    for (std::size_t col = 0; col < t.columns.size(); ++col) {
        const std::string& name = t.columns[col];
        SCOPED_TRACE(name);
        const ExtraField* e = extra(c, name);
        const int channel = name == "red" ? 0 : name == "green" ? 1 : name == "blue" ? 2 : -1;
        ASSERT_TRUE(name.size() == 1 || name == "intensity" || channel >= 0 || e);
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double v = t.rows[i][col];
            if (name == "x" || name == "y" || name == "z") {
                const int k = name[0] - 'x';
                ASSERT_EQ(float(v - c.origin[k]), c.positions[3 * i + k]) << "point " << i;
            } else if (name == "intensity") {
                ASSERT_EQ(c.intensity[i], float(v)) << "point " << i;
            } else if (channel >= 0) {
                const unsigned expected = sixteenBitColours ? unsigned(v) >> 8 : unsigned(v);
                ASSERT_EQ(c.colors[3 * i + channel], expected) << "point " << i;
            } else if (e->isDouble) {
                ASSERT_EQ(e->doubles[i], v) << "point " << i;
            } else {
                ASSERT_EQ(e->values[i], float(v)) << "point " << i;
            }
        }
    }
}

bool hasNote(const std::vector<std::string>& notes, const std::string& part) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
}

std::string versionOf(int format) { return format >= 6 ? "1.4" : format >= 4 ? "1.3" : "1.2"; }

class EveryPointFormat : public ::testing::TestWithParam<int> {};

TEST_P(EveryPointFormat, ReadsWhatAnIndependentWriterWrote) {
    const int format = GetParam();
    test::TempDir tmp;
    const std::string las = tmp.file("in.las");
    const Table t =
        writeWithTool(las, "--format " + std::to_string(format) + " --version " +
                               versionOf(format) + " --points 300 --extra-bytes --projection");
    ReadReport report;
    const PointCloud c = readCloud(las, {}, &report);
    EXPECT_EQ(report.format, Format::Las);
    EXPECT_EQ(report.encoding, versionOf(format) + " point format " + std::to_string(format));
    expectCloudHolds(c, t);
    EXPECT_EQ(c.grid.scale, Eigen::Vector3d::Constant(0.001));
    EXPECT_EQ(c.grid.offset, Eigen::Vector3d(500000, 4000000, 0));
    const ExtraField* gpsTime = extra(c, "gps_time");
    EXPECT_EQ(gpsTime != nullptr, format != 0 && format != 2);
    EXPECT_TRUE(!gpsTime || gpsTime->isDouble);
    EXPECT_TRUE(hasNote(report.notes, "coordinate system (LASF_Projection 34735) not kept"));
    EXPECT_EQ(hasNote(report.notes, "waveform packets"),
              format == 4 || format == 5 || format == 9 || format == 10);
}

// Streamed in chunks of 7 points (bde/io/cloud_stream.h): the same points, and the same
// bytes written as LAS (two passes) and PLY, as through a whole cloud.
TEST_P(EveryPointFormat, StreamsAsItReadsAndWritesWhole) {
    const int format = GetParam();
    test::TempDir tmp;
    const std::string las = tmp.file("in.las");
    writeWithTool(las, "--format " + std::to_string(format) + " --version " + versionOf(format) +
                           " --points 300 --extra-bytes");
    const PointCloud whole = readCloud(las);
    for (const char* out : {"out.las", "out.ply"}) {
        SCOPED_TRACE(out);
        writeCloud(whole, tmp.file(std::string("whole.") + out));
        std::vector<std::string> notes;
        const ConvertReport r = convertCloud(las, tmp.file(out), {}, {}, &notes, {}, 7);
        EXPECT_TRUE(r.streamed);
        EXPECT_EQ(test::readText(tmp.file(out)),
                  test::readText(tmp.file(std::string("whole.") + out)));
    }
}

TEST_P(EveryPointFormat, WritesWhatTheIndependentReaderReadsBackExactly) {
    const int format = GetParam();
    test::TempDir tmp;
    const Table original =
        writeWithTool(tmp.file("in.las"), "--format " + std::to_string(format) + " --version " +
                                              versionOf(format) + " --points 300 --extra-bytes");
    const PointCloud c = readCloud(tmp.file("in.las"));
    writeCloud(c, tmp.file("out.las"));
    // The independent reader checks the header against the records and reads our points.
    const Table ours = parseTable(lasTool("dump " + tmp.file("out.las")));
    expectCloudHolds(c, ours, true);
    // The coordinates come back as the same doubles: the file's grid is kept.
    for (const char* axis : {"x", "y", "z"})
        for (std::size_t i = 0; i < c.size(); ++i)
            ASSERT_EQ(ours.rows[i][ours.column(axis)], original.rows[i][original.column(axis)]);
    // And BDE reads its own LAS back bit for bit.
    const PointCloud back = readCloud(tmp.file("out.las"));
    test::expectSamePoints(c, back);
    EXPECT_EQ(back.origin, c.origin);
    EXPECT_EQ(back.grid.scale, c.grid.scale);
    EXPECT_EQ(back.grid.offset, c.grid.offset);
}

INSTANTIATE_TEST_SUITE_P(Las, EveryPointFormat, ::testing::Range(0, 11),
                         [](const auto& info) { return "format_" + std::to_string(info.param); });

// LAS to BDE (whose `grid` line keeps the file's scale and offset) and back: the same
// integers, so the same coordinates.
TEST(Las, ThroughBdeTheCoordinatesComeBackUnchanged) {
    test::TempDir tmp;
    const Table original = writeWithTool(tmp.file("in.las"), "--format 3 --version 1.2");
    writeCloud(readCloud(tmp.file("in.las")), tmp.file("mid.bde"));
    EXPECT_NE(
        test::readText(tmp.file("mid.bde")).find("\ngrid 0.001 0.001 0.001 500000 4000000 0\n"),
        std::string::npos);
    writeCloud(readCloud(tmp.file("mid.bde")), tmp.file("out.las"));
    const Table back = parseTable(lasTool("dump " + tmp.file("out.las")));
    for (const char* axis : {"x", "y", "z", "gps_time", "classification", "scan_angle"})
        for (std::size_t i = 0; i < original.rows.size(); ++i)
            ASSERT_EQ(back.rows[i][back.column(axis)], original.rows[i][original.column(axis)])
                << axis << " of point " << i;
}

TEST(Las, EightBitColoursAreTakenAsTheyAreWithANote) {
    test::TempDir tmp;
    const Table t = writeWithTool(tmp.file("c.las"), "--format 2 --version 1.2 --rgb8");
    ReadReport report;
    const PointCloud c = readCloud(tmp.file("c.las"), {}, &report);
    expectCloudHolds(c, t, false);
    EXPECT_TRUE(hasNote(report.notes, "no value exceeds 255"));
    // BDE writes 8-bit colours as LAS asks, scaled to 16 bits: 255 is 65535.
    writeCloud(c, tmp.file("out.las"));
    const Table ours = parseTable(lasTool("dump " + tmp.file("out.las")));
    for (std::size_t i = 0; i < c.size(); ++i)
        ASSERT_EQ(ours.rows[i][ours.column("red")], 257.0 * c.colors[3 * i]);
}

TEST(Las, SixteenBitColoursKeepTheirHighByteWithANote) {
    test::TempDir tmp;
    writeWithTool(tmp.file("c.las"), "--format 7 --version 1.4");
    ReadReport report;
    readCloud(tmp.file("c.las"), {}, &report);
    EXPECT_TRUE(hasNote(report.notes, "RGB: 16-bit colours reduced to their high 8 bits"));
}

TEST(Las, UndocumentedExtraBytesAreSkippedWithANote) {
    test::TempDir tmp;
    const Table t =
        writeWithTool(tmp.file("u.las"), "--format 1 --version 1.2 --extra-bytes --undocumented 3");
    ReadReport report;
    const PointCloud c = readCloud(tmp.file("u.las"), {}, &report);
    expectCloudHolds(c, t);
    EXPECT_TRUE(
        hasNote(report.notes, "3 undocumented extra bytes per point (data type 0) not kept"));
}

// The global encoding's bit 0 says whether GPS time is adjusted standard time; BDE sets
// it from the values (week seconds never exceed 604800).
TEST(Las, TheGpsTimeKindFollowsTheValues) {
    test::TempDir tmp;
    for (const char* kind : {"", "--week-time"}) {
        writeWithTool(tmp.file("t.las"), std::string("--format 1 --version 1.2 ") + kind);
        writeCloud(readCloud(tmp.file("t.las")), tmp.file("out.las"));
        const std::string bytes = test::readText(tmp.file("out.las"));
        EXPECT_EQ(bytes[6] & 1, *kind ? 0 : 1) << kind;
    }
}

// A cloud from elsewhere (normals, radii, curvature, float and double extras, colours):
// LAS 1.2 format 3, every attribute in described extra bytes, read back bit for bit but
// the coordinates, which LAS stores on a grid.
TEST(Las, EveryAttributeOfACloudSurvivesAsExtraBytes) {
    PointCloud c = test::randomCloud(200, 9);
    for (std::size_t k = 0; k < 24; ++k) c.positions[k] = float(k) * 0.37f;  // no 1e8 outlier
    for (float& v : c.intensity) v = std::round(v);  // LAS intensity is an integer
    test::TempDir tmp;
    std::vector<std::string> notes;
    writeCloud(c, tmp.file("r.las"), {}, &notes);
    const std::string bytes = test::readText(tmp.file("r.las"));
    EXPECT_EQ(bytes.substr(24, 2), std::string("\x01\x02"));  // version 1.2
    EXPECT_EQ(int(bytes[104]), 3);                            // GPS time and RGB: point format 3
    lasTool("dump " + tmp.file("r.las"));  // a valid file to the independent reader
    const PointCloud back = readCloud(tmp.file("r.las"));
    PointCloud expected = c;
    expected.positions = back.positions;  // compared below
    test::expectSamePoints(expected, back, false);
    for (const ExtraField& e : c.extras) {
        ASSERT_NE(extra(back, e.name), nullptr) << e.name;
        EXPECT_TRUE(test::sameBits(extra(back, e.name)->values, e.values, e.name.c_str()));
        EXPECT_TRUE(test::sameBits(extra(back, e.name)->doubles, e.doubles, e.name.c_str()));
    }
    for (std::size_t k = 0; k < c.positions.size(); ++k)
        ASSERT_NEAR(back.positions[k], c.positions[k], 1e-6) << k;  // scale 1e-7 here
    EXPECT_TRUE(hasNote(notes, "values moved onto LAS's grid"));
}

TEST(Las, TheFormatIsTheSmallestThatHoldsTheFields) {
    test::TempDir tmp;
    PointCloud c;
    c.positions = {0, 0, 0, 1, 1, 1};
    writeCloud(c, tmp.file("plain.las"));
    std::string bytes = test::readText(tmp.file("plain.las"));
    EXPECT_EQ(int(bytes[25]), 2);
    EXPECT_EQ(int(bytes[104]), 0);
    ExtraField& cls = c.extras.emplace_back();
    cls.name = "classification";
    cls.values = {2, 40};  // above 31: only formats 6-10 hold it
    writeCloud(c, tmp.file("classes.las"));
    bytes = test::readText(tmp.file("classes.las"));
    EXPECT_EQ(int(bytes[25]), 4);
    EXPECT_EQ(int(bytes[104]), 6);
    EXPECT_EQ(extra(readCloud(tmp.file("classes.las")), "classification")->values, cls.values);
}

TEST(Las, ValuesOutsideAFieldsRangeAreClampedWithANote) {
    PointCloud c;
    c.positions = {0, 0, 0};
    c.intensity = {70000.5f};
    ExtraField& user = c.extras.emplace_back();
    user.name = "user_data";
    user.values = {-3};
    std::vector<std::string> notes;
    const PointCloud back =
        readCloudFromMemory(encodeCloud(c, Format::Las, Encoding::Binary, &notes), "c.las");
    EXPECT_EQ(back.intensity, std::vector<float>{65535});
    EXPECT_EQ(extra(back, "user_data")->values, std::vector<float>{0});
    EXPECT_TRUE(hasNote(
        notes, "field 'intensity': 1 values rounded or clamped to LAS's integers (0 to 65535)"));
    EXPECT_TRUE(hasNote(notes, "field 'user_data': 1 values rounded or clamped"));
}

TEST(Las, RefusesWhatItCannotHold) {
    PointCloud c;
    c.positions = {0, 0, 0, std::nanf(""), 0, 0};
    EXPECT_THROW(encodeCloud(c, Format::Las, Encoding::Binary), UsageError);
    c.positions = {0, 0, 0};
    EXPECT_THROW(encodeCloud(c, Format::Las, Encoding::Ascii), UsageError);
}

// Headers that lie or break are refused with the file, the byte offset and the field.
TEST(Las, BadHeadersAreRefusedNamingTheField) {
    test::TempDir tmp;
    writeWithTool(tmp.file("g.las"), "--format 1 --version 1.2 --points 10");
    const std::string good = test::readText(tmp.file("g.las"));
    auto expectRefused = [&](std::string bytes, const std::string& message) {
        try {
            readCloudFromMemory(bytes, "b.las");
            ADD_FAILURE() << "accepted; expected " << message;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    };
    auto patched = [&](std::size_t at, std::string with) {
        std::string b = good;
        b.replace(at, with.size(), with);
        return b;
    };
    expectRefused(good.substr(0, 100), "the file ends inside the LAS header");
    expectRefused(good.substr(0, good.size() - 5),
                  "declares 10 points of 28 bytes, the file ends after 9");
    expectRefused(patched(24, "\x02"), "version: LAS version 2.2, expected 1.0 to 1.4");
    // Read as LAS when it is not one (--from las): its signature says so, not its version.
    ReadOptions asLas;
    asLas.format = Format::Las;
    try {
        readCloudFromMemory(patched(0, "PCDx"), "b.las", asLas);
        ADD_FAILURE() << "a file without LASF accepted as LAS";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "b.las: byte 0: signature: expected LASF, the signature of a LAS file: this is "
                  "not one");
    }
    expectRefused(patched(104, "\x81"), "a LAZ (compressed LAS) file");
    expectRefused(patched(104, "\x0b"), "point data format 11, expected 0 to 10");
    expectRefused(patched(105, std::string("\x10\x00", 2)), "point record length: 16 bytes");
    expectRefused(patched(131, std::string(8, '\0')), "x scale factor: expected a finite non-zero");
    const auto doubleBytes = [](double v) { return std::string(reinterpret_cast<char*>(&v), 8); };
    expectRefused(patched(131, doubleBytes(1e300)),
                  "byte 131: x scale factor: 1e+300: one step is beyond float range");
    expectRefused(patched(155, doubleBytes(1.7e308)),
                  "byte 155: x offset: 1.7e+308 is too large for the scale");
    expectRefused(patched(96, std::string("\xff\xff\xff\x00", 4)), "offset to point data");
    expectRefused(patched(100, std::string("\x01\x00\x00\x00", 4)), "variable length record 1");
    expectRefused(patched(94, std::string("\x10\x00", 2)), "header size: 16 bytes");
    // LAS 1.4: counts that disagree, in either direction, are refused, never read as 0.
    writeWithTool(tmp.file("g14.las"), "--format 6 --version 1.4 --points 3");
    const std::string good14 = test::readText(tmp.file("g14.las"));
    auto patched14 = [&](std::size_t at, std::uint64_t value, std::size_t size) {
        std::string b = good14;
        b.replace(at, size, std::string(reinterpret_cast<const char*>(&value), size));
        return b;
    };
    std::string legacy3 = patched14(107, 3, 4);
    legacy3.replace(247, 8, std::string(8, '\0'));
    expectRefused(legacy3,  // the 64-bit count 0, the legacy count set
                  "byte 247: number of point records: the 64-bit count says 0, the legacy "
                  "count 3: expected the legacy count 0 or the same");
    expectRefused(patched14(107, 5, 4), "the 64-bit count says 3, the legacy count 5");
    EXPECT_EQ(readCloudFromMemory(patched14(107, 0, 4), "b.las").size(), 3u);  // legacy 0: fine
}

TEST(Las, BdeConvertTurnsLasIntoPlyAndRefusesLazWithExitTwo) {
    test::TempDir tmp;
    writeWithTool(tmp.file("in.las"), "--format 7 --version 1.4 --points 20");
    const auto ok = test::run(test::toolPath("bde-convert") + " " + tmp.file("in.las") + " " +
                              tmp.file("out.ply"));
    EXPECT_EQ(ok.exitCode, 0) << ok.stderrText;
    EXPECT_NE(ok.stderrText.find("(las 1.4 point format 7)"), std::string::npos) << ok.stderrText;
    EXPECT_NE(test::readText(tmp.file("out.ply")).find("property double gps_time\n"),
              std::string::npos);
    std::string laz = test::readText(tmp.file("in.las"));
    laz[104] = char(0x87);
    test::writeText(tmp.file("in.laz"), laz);
    const auto refused = test::run(test::toolPath("bde-convert") + " " + tmp.file("in.laz") + " " +
                                   tmp.file("out2.ply"));
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_EQ(refused.stderrText,
              "bde-convert: error: " + tmp.file("in.laz") +
                  ": byte 104: point format: a LAZ (compressed LAS) file: BDE reads uncompressed "
                  "LAS; decompress it first, e.g. laszip -i in.laz -o in.las or pdal translate "
                  "in.laz in.las\n");
    EXPECT_FALSE(std::filesystem::exists(tmp.file("out2.ply")));
    // A truncated file: one error line, exit 2, and what was at the output path stays.
    laz[104] = char(7);
    test::writeText(tmp.file("cut.las"), laz.substr(0, 400));
    test::writeText(tmp.file("kept.ply"), "precious");
    const auto cut = test::run(test::toolPath("bde-convert") + " " + tmp.file("cut.las") + " " +
                               tmp.file("kept.ply"));
    EXPECT_EQ(cut.exitCode, 2);
    EXPECT_EQ(std::count(cut.stderrText.begin(), cut.stderrText.end(), '\n'), 1) << cut.stderrText;
    EXPECT_NE(cut.stderrText.find("point records: declares 20 points"), std::string::npos)
        << cut.stderrText;
    EXPECT_EQ(test::readText(tmp.file("kept.ply")), "precious");
    // NaN coordinates kept (--keep-invalid) cannot go to LAS: exit 1, nothing written.
    test::writeText(tmp.file("nan.xyz"), "0 0 0\nnan 1 1\n");
    const auto nan = test::run(test::toolPath("bde-convert") + " " + tmp.file("nan.xyz") + " " +
                               tmp.file("nan.las") + " --keep-invalid");
    EXPECT_EQ(nan.exitCode, 1);
    EXPECT_EQ(nan.stderrText,
              "bde-convert: error: LAS has no NaN or Inf coordinates; 1 points have one (read "
              "without --keep-invalid to drop them)\n");
    EXPECT_FALSE(std::filesystem::exists(tmp.file("nan.las")));
}

TEST(Las, ABdeGridLineOfZeroScalesIsRefused) {
    try {
        readCloudFromMemory("2\nfields x y z\ngrid 0 1 1 0 0 0\npoints 0\n", "g.bde");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "g.bde: line 3: grid: expected three finite non-zero scales and three "
                     "finite offsets");
    }
}

}  // namespace
}  // namespace bde::io

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Malformed input is an InputError that names the file, the line (or byte) and what was
// expected; no reader trusts a header's count before checking it against the file size.
#include <random>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde::io {
namespace {

// Reads `bytes` as `name` and returns the error message ("" if it did not throw).
std::string errorOf(const std::string& bytes, const std::string& name = "bad.txt",
                    std::optional<Format> format = std::nullopt) {
    try {
        readCloudFromMemory(bytes, name, {format, false});
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const char* kPcdHeader =
    "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
    "TYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n";

TEST(BadInput, EmptyFile) {
    EXPECT_EQ(errorOf("", "empty.pcd"), "empty.pcd: empty file, expected a point cloud");
}

TEST(BadInput, MissingFileNamesThePath) {
    try {
        readCloud("/nonexistent/scan.ply");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/scan.ply: cannot open: No such file or directory");
    }
}

TEST(BadInput, NonNumericTokenInAsciiPcdNamesLineAndField) {
    std::string pcd = std::string(kPcdHeader) + "DATA ascii\n1 2 3\n4 abc 6\n";
    EXPECT_EQ(errorOf(pcd, "t.pcd"), "t.pcd: line 13: point 2: y: expected a number, found 'abc'");
}

TEST(BadInput, AsciiPcdWithTooFewValuesOnALine) {
    std::string pcd = std::string(kPcdHeader) + "DATA ascii\n1 2 3\n4 5\n";
    EXPECT_EQ(errorOf(pcd, "t.pcd"),
              "t.pcd: line 13: point 2: z: expected a number, found end of line");
}

TEST(BadInput, AsciiPcdWithAnExtraValue) {
    std::string pcd = std::string(kPcdHeader) + "DATA ascii\n1 2 3 4\n4 5 6\n";
    EXPECT_EQ(errorOf(pcd, "t.pcd"), "t.pcd: line 12: point 1: expected end of line, found '4'");
}

TEST(BadInput, AsciiPcdEndingEarly) {
    std::string pcd = std::string(kPcdHeader) + "DATA ascii\n1 2 3\n";
    EXPECT_EQ(errorOf(pcd, "t.pcd"),
              "t.pcd: line 10: POINTS: declares 2 points, the file ends after 1");
}

TEST(BadInput, HugePointCountIsRefusedBeforeAllocating) {
    std::string pcd = kPcdHeader;
    pcd.replace(pcd.find("WIDTH 2"), 7, "WIDTH 4000000000");
    pcd.replace(pcd.find("POINTS 2"), 8, "POINTS 4000000000");
    EXPECT_EQ(errorOf(pcd + "DATA ascii\n1 2 3\n", "t.pcd"),
              "t.pcd: line 10: POINTS: declares 4000000000 points, the file ends after 1");
    EXPECT_NE(
        errorOf(pcd + "DATA binary\n0123456789ab", "t.pcd").find("exceeds the 4 GiB PCD limit"),
        std::string::npos);
}

TEST(BadInput, TruncatedBinaryPcd) {
    std::string pcd = std::string(kPcdHeader) + "DATA binary\n" + std::string(20, '\0');
    EXPECT_EQ(errorOf(pcd, "t.pcd"),
              "t.pcd: line 10: POINTS: declares 2 points of 12 bytes (24 bytes), the file holds 20 "
              "(truncated?)");
}

TEST(BadInput, TruncatedOrCorruptCompressedPcd) {
    PointCloud cloud = test::randomCloud(100, 4);
    std::string good = encodeCloud(cloud, Format::Pcd, Encoding::BinaryCompressed);
    std::string cut = good.substr(0, good.size() - 10);
    EXPECT_NE(errorOf(cut, "c.pcd").find("exceeds the"), std::string::npos)
        << errorOf(cut, "c.pcd");
    // Overwrite the LZF stream with noise: PCL's decoder fails, or the data decodes to
    // a different size; either way an error, never a crash.
    std::string noisy = good;
    std::size_t body = noisy.find("DATA binary_compressed\n") + 23 + 8;
    std::mt19937 rng(1);
    for (std::size_t i = body; i < noisy.size(); ++i) noisy[i] = static_cast<char>(rng());
    EXPECT_NE(errorOf(noisy, "c.pcd"), "");
}

TEST(BadInput, UnknownPcdKeywordAndBadDataKind) {
    EXPECT_EQ(errorOf(std::string(kPcdHeader) + "COLOUR red\nDATA ascii\n", "t.pcd"),
              "t.pcd: line 11: COLOUR: unknown PCD header keyword, expected VERSION, FIELDS, SIZE, "
              "TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA");
    EXPECT_EQ(errorOf(std::string(kPcdHeader) + "DATA zipped\n", "t.pcd"),
              "t.pcd: line 11: DATA: expected ascii, binary or binary_compressed, found 'zipped'");
}

TEST(BadInput, PcdWithoutXyz) {
    std::string pcd = kPcdHeader;
    pcd.replace(pcd.find("FIELDS x y z"), 12, "FIELDS a b c");
    EXPECT_EQ(errorOf(pcd + "DATA ascii\n1 2 3\n4 5 6\n", "t.pcd"),
              "t.pcd: line 10: POINTS: expected fields x, y and z");
}

TEST(BadInput, PlyNonNumericTokenAndTruncation) {
    std::string head =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n";
    EXPECT_EQ(errorOf(head + "1 2 3\n4 5 x6\n", "s.ply"),
              "s.ply: line 9: point 2: z: expected a number, found 'x6'");
    EXPECT_EQ(errorOf(head + "1 2 3\n", "s.ply"),
              "s.ply: line 3: element vertex: declares 2 vertices, the file ends after 1");
    std::string bin =
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n" +
        std::string(24, '\0');
    EXPECT_EQ(errorOf(bin, "s.ply"),
              "s.ply: line 3: element vertex: declares 1000000000 vertices of 12 bytes, the file "
              "holds 2 (truncated?)");
}

TEST(BadInput, PlyHeaderErrors) {
    EXPECT_EQ(errorOf("ply\nformat ascii 2.0\n", "s.ply"),
              "s.ply: line 2: format: unsupported PLY version '2.0', expected 1.0");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "s.ply"),
              "s.ply: line 5: header: expected 'end_header', found end of file");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int "
                      "vertex_indices\nend_header\n3 0 1 2\n",
                      "s.ply"),
              "s.ply: header: no 'vertex' element");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n", "s.ply"),
              "s.ply: line 4: property: unknown property type 'quad'");
}

TEST(BadInput, PlyUcharColourOutOfRange) {
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nend_header\n0 0 0 255 256 0\n";
    EXPECT_EQ(errorOf(ply, "c.ply"),
              "c.ply: line 11: point 1: green: expected an integer in [0, 255], found '256'");
}

TEST(BadInput, BdeUnknownVersionAndBadRows) {
    EXPECT_EQ(errorOf("7\n", "x.bde"),
              "x.bde: line 1: version: unknown BDE version 7, expected 1 or 2");
    EXPECT_EQ(errorOf("2\nfields x y z\npoints 2\n0 0 0\n1 1\n", "x.bde"),
              "x.bde: line 5: point 2: z: expected a number, found end of line");
    EXPECT_EQ(errorOf("2\nfields x y z\npoints 3\n0 0 0\n1 1 1\n", "x.bde"),
              "x.bde: line 3: points: declares 3 points, the file ends after 2");
    EXPECT_EQ(errorOf("2\nfields x y z\npoints 99999999999\n0 0 0\n", "x.bde"),
              "x.bde: line 3: points: declares 99999999999 points, the file ends after 1");
    EXPECT_EQ(errorOf("2\nfields x y z\nmaterial diffuse 1 1 1\n", "x.bde"),
              "x.bde: line 3: material: expected an object line before material");
    EXPECT_EQ(errorOf("2\nfields x y z w\npoints 1\n0 0 0 0\nshiny\n", "x.bde"),
              "x.bde: line 5: shiny: unknown keyword, expected fields, viewpoint, origin, "
              "grid, organized, object, "
              "transform, material or points");
    EXPECT_EQ(errorOf("2\nfields x z\npoints 0\n", "x.bde"),
              "x.bde: line 2: fields: expected fields x, y and z");
}

TEST(BadInput, BdeVersion1CountsAndLayout) {
    const std::string head = "1\n0 0 0\n0 0 0\n1 1 1\n0 0 0\n0.8 0.8 0.8\n0 0 0\n1 0\n";
    EXPECT_EQ(errorOf(head + "3\n0 0 0\n1 1 1\n", "v1.bde"),
              "v1.bde: line 9: point count: declares 3 surfels, the file ends after 2");
    EXPECT_EQ(errorOf(head + "2\n0 0 0\n1 1 1 0 0 1\n", "v1.bde"),
              "v1.bde: line 11: surfel 2: expected 3 values like the first surfel, found 6");
    EXPECT_EQ(errorOf(head + "1\n0 0 0\n1 1 1\n", "v1.bde"),
              "v1.bde: line 11: expected end of file after 1 surfels");
    EXPECT_EQ(errorOf("1\n0 0\n", "v1.bde"),
              "v1.bde: line 2: translation: expected a number, found end of line");
}

TEST(BadInput, NumbersBeyondFloatAreRoundedOrRefusedByName) {
    // An underflow is its rounding (0 here); an overflow is refused as what it is.
    const PointCloud tiny = readCloudFromMemory("1e-50 0 0\n-1e-46 1 2\n", "tiny.xyz");
    EXPECT_EQ(tiny.positions[0], 0.0f);
    EXPECT_EQ(tiny.positions[3], -0.0f);
    EXPECT_EQ(errorOf("1 2 3\n1e39 0 0\n", "huge.xyz"),
              "huge.xyz: line 2: point 2: x: expected a number within float range (magnitude up "
              "to 3.4e38), found '1e39'");
    // A material value must be a finite number (a NaN colour would make an all-NaN image).
    EXPECT_EQ(errorOf("2\nfields x y z\nobject a\nmaterial diffuse 0.5 nan 0.5\npoints 1\n0 0 0\n",
                      "nan.bde"),
              "nan.bde: line 4: material diffuse: expected a finite number, found 'nan'");
    EXPECT_EQ(errorOf("2\nfields x y z\nobject a\nmaterial emission inf 0 0\npoints 1\n0 0 0\n",
                      "inf.bde"),
              "inf.bde: line 4: material emission: expected a finite number, found 'inf'");
}

TEST(BadInput, HeadersThatDeclareHugeFieldListsAreRefusedNamingTheLimit) {
    // Each of these took seconds to minutes (a quadratic name check) or gigabytes before.
    std::string pcd =
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 100000 "
        "100000\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n";
    EXPECT_EQ(errorOf(pcd, "count.pcd"),
              "count.pcd: line 6: COUNT: expected a count in [1, 4096] for field 'x', found "
              "'100000'");
    pcd =
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z a\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 "
        "4094\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n";
    EXPECT_EQ(errorOf(pcd, "sum.pcd"),
              "sum.pcd: line 6: COUNT: the fields hold more than 4096 values per point; BDE "
              "reads at most 4096");
    std::string names;
    for (int k = 0; k < 100000; ++k) names += " f" + std::to_string(k);
    EXPECT_EQ(errorOf("# .PCD v0.7\nVERSION 0.7\nFIELDS" + names + "\n", "fields.pcd"),
              "fields.pcd: line 3: FIELDS: more than 4096 values; BDE reads at most 4096 fields");
    std::string ply = "ply\nformat ascii 1.0\nelement vertex 1\n";
    for (int k = 0; k < 100000; ++k) ply += "property float p" + std::to_string(k) + "\n";
    EXPECT_EQ(errorOf(ply + "end_header\n", "props.ply"),
              "props.ply: line 4100: property: more than 4096 properties in element 'vertex'; "
              "BDE reads at most 4096");
    EXPECT_EQ(errorOf("2\nfields x y z" + names + "\npoints 0\n", "names.bde"),
              "names.bde: line 2: fields: more than 4096 fields; BDE reads at most 4096");
    // Just below the limit, thousands of distinct extra fields read fine (and quickly).
    std::string many = "2\nfields x y z";
    for (int k = 0; k < 4000; ++k) many += " e" + std::to_string(k);
    many += "\npoints 1\n0 0 0";
    for (int k = 0; k < 4000; ++k) many += " 1";
    const PointCloud wide = readCloudFromMemory(many + "\n", "many.bde");
    EXPECT_EQ(wide.extras.size(), 4000u);
    EXPECT_EQ(errorOf("2\nfields x y z e e\npoints 0\n", "twice.bde"),
              "twice.bde: line 2: fields: field 'e' appears twice");
}

TEST(BadInput, DoublesBeyondFloatAreRefusedNotMadeInfinite) {
    // A PLY double that float cannot hold: an attribute (ASCII, with its line; binary, with
    // its field) or a coordinate even relative to the origin. Never an infinity, never a
    // point silently dropped as invalid.
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
        "property double z\nproperty double intensity\nend_header\n";
    EXPECT_EQ(errorOf(head + "1 2 3 1e300\n1 2 3 4\n", "a.ply"),
              "a.ply: line 9: point 1: intensity: beyond float range (magnitude up to 3.4e38)");
    std::string binary =
        "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
        "property double y\nproperty double z\nproperty double intensity\nend_header\n";
    const double row[4] = {1, 2, 3, -1e300};
    binary.append(reinterpret_cast<const char*>(row), sizeof row);
    EXPECT_EQ(errorOf(binary, "b.ply"),
              "b.ply: intensity: 1 values beyond float range (magnitude up to 3.4e38)");
    EXPECT_EQ(errorOf(head + "1 2 3 4\n1e300 2 3 4\n", "c.ply"),
              "c.ply: x: point 2: 1.0000000000000001e+300 is 1e+300 from the origin (1), beyond "
              "float range (magnitude up to 3.4e38)");
}

TEST(BadInput, XyzRowsMustAgree) {
    EXPECT_EQ(errorOf("1 2 3\n4 5 6 7\n", "p.xyz"),
              "p.xyz: line 2: point 2: expected 3 values, found more ('7')");
    EXPECT_EQ(errorOf("1 2\n", "p.xyz"),
              "p.xyz: line 1: expected 3 values (x y z) or 6 (x y z nx ny nz) per line, found 2");
    EXPECT_EQ(errorOf("1 2 3\n1 2 zz\n", "p.xyz"),
              "p.xyz: line 2: point 2: z: expected a number, found 'zz'");
}

TEST(BadInput, RandomBytesNeverCrashAnyReader) {
    // Every reader, fed noise (with and without a valid-looking header), throws
    // InputError or reads something; nothing else escapes.
    const std::string headers[] = {"",
                                   "ply\nformat binary_little_endian 1.0\nelement vertex 5\n"
                                   "property float x\nproperty float y\nproperty float z\n"
                                   "end_header\n",
                                   std::string(kPcdHeader) + "DATA binary\n",
                                   std::string(kPcdHeader) + "DATA binary_compressed\n",
                                   "2\n",
                                   "1\n"};
    std::size_t refused = 0, read = 0;
    for (unsigned seed = 0; seed < 200; ++seed) {
        std::mt19937 rng(seed);
        std::string noise(rng() % 200, '\0');
        for (char& c : noise) c = static_cast<char>(rng());
        for (const auto& h : headers)
            for (Format f : {Format::Bde, Format::Pcd, Format::Ply, Format::Xyz}) {
                try {
                    const PointCloud c = readCloudFromMemory(h + noise, "noise", {f, false});
                    EXPECT_EQ(c.positions.size(), 3 * c.size());
                    ++read;
                } catch (const InputError& e) {
                    // One line, naming the input.
                    const std::string message = e.what();
                    ASSERT_EQ(message.rfind("noise", 0), 0u) << message;
                    ASSERT_EQ(message.find('\n'), std::string::npos) << message;
                    ++refused;
                }
            }
    }
    EXPECT_EQ(refused + read, 200u * 6 * 4);
    EXPECT_GT(refused, read);  // noise is mostly refused; what reads is a well-formed cloud
}

}  // namespace
}  // namespace bde::io

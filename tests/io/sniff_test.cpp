// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde::io {
namespace {

TEST(SniffFormat, RecognisesEachFormatFromItsFirstBytes) {
    EXPECT_EQ(sniffFormat("ply\nformat ascii 1.0\n"), Format::Ply);
    EXPECT_EQ(sniffFormat("ply\r\nformat ascii 1.0\r\n"), Format::Ply);
    EXPECT_EQ(sniffFormat("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"),
              Format::Pcd);
    EXPECT_EQ(sniffFormat("VERSION .5\nFIELDS x y z\n"), Format::Pcd);
    EXPECT_EQ(sniffFormat("2\nfields x y z\n"), Format::Bde);
    EXPECT_EQ(sniffFormat("\n# comment\n1\n0 0 0\n"), Format::Bde);
    EXPECT_EQ(sniffFormat("1 2 3\n4 5 6\n"), Format::Xyz);
    EXPECT_EQ(sniffFormat("0.5 0.25 1\n"), Format::Xyz);
    EXPECT_EQ(sniffFormat(std::string("LASF\0\0", 6)), Format::Las);
}

TEST(FormatFromExtension, IgnoresCaseAndFolders) {
    EXPECT_EQ(formatFromExtension("a/b.PLY"), Format::Ply);
    EXPECT_EQ(formatFromExtension("scan.pcd"), Format::Pcd);
    EXPECT_EQ(formatFromExtension("x.bde"), Format::Bde);
    EXPECT_EQ(formatFromExtension("pts.txt"), Format::Xyz);
    EXPECT_EQ(formatFromExtension("Scan.LAS"), Format::Las);
    EXPECT_EQ(formatFromExtension("scan.laz"), std::nullopt);  // LAZ is not written
    EXPECT_EQ(formatFromExtension("dir.v2/file"), std::nullopt);
    EXPECT_EQ(formatFromExtension("noext"), std::nullopt);
}

TEST(ParseFormat, RejectsUnknownNames) {
    EXPECT_EQ(parseFormat("pcd"), Format::Pcd);
    EXPECT_EQ(parseFormat("las"), Format::Las);
    EXPECT_THROW(parseFormat("laz"), UsageError);
    EXPECT_THROW(parseFormat("e57"), UsageError);
}

}  // namespace
// Formats people bring that BDE does not read are named, with what to do, instead of the
// XYZ fallback's "line 1: expected 3 values".
TEST(ForeignFormats, AreNamedWithWhatToDo) {
    auto errorOf = [](const std::string& bytes, const std::string& name) {
        try {
            readCloudFromMemory(bytes, name);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    std::string las = "LASF" + std::string(300, '\0');
    las[24] = 1;  // version 1.2
    las[25] = 2;
    las[104] = char(0x83);  // point format 3, compressed
    EXPECT_EQ(errorOf(las, "scan.laz"),
              "scan.laz: byte 104: point format: a LAZ (compressed LAS) file: BDE reads "
              "uncompressed LAS; decompress it first, e.g. laszip -i in.laz -o in.las or pdal "
              "translate in.laz in.las");
    // LAS read as XYZ (--from xyz) says what it is.
    std::string asXyz;
    try {
        readCloudFromMemory(las, "scan.las", {Format::Xyz});
    } catch (const InputError& e) {
        asXyz = e.what();
    }
    EXPECT_EQ(asXyz, "scan.las: a LAS file, not XYZ text: read it as las (without --from xyz)");
    EXPECT_NE(errorOf("ASTM-E57" + std::string(100, '\0'), "s.e57").find("s.e57: an E57 file"),
              std::string::npos);
    EXPECT_NE(errorOf("BDEKDTR" + std::string(100, '\0'), "t.kdt").find("a BDE tree file"),
              std::string::npos);
    std::string stl(84 + 50, '\0');
    stl[80] = 1;  // one triangle
    EXPECT_NE(errorOf(stl, "m.stl").find("m.stl: a binary STL mesh, not a point cloud"),
              std::string::npos);
    EXPECT_NE(errorOf("solid cube\nfacet normal 0 0 1\n", "c.stl").find("an ASCII STL mesh"),
              std::string::npos);
    EXPECT_NE(errorOf("# Blender\nmtllib a.mtl\nv 1 2 3\nf 1 2 3\n", "m.obj")
                  .find("m.obj: a Wavefront OBJ mesh, not a point cloud"),
              std::string::npos);
    // XYZ itself still reads.
    EXPECT_EQ(readCloudFromMemory("1 2 3\n4 5 6\n", "p.xyz").size(), 2u);
}

}  // namespace bde::io

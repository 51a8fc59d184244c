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
}

TEST(FormatFromExtension, IgnoresCaseAndFolders) {
    EXPECT_EQ(formatFromExtension("a/b.PLY"), Format::Ply);
    EXPECT_EQ(formatFromExtension("scan.pcd"), Format::Pcd);
    EXPECT_EQ(formatFromExtension("x.bde"), Format::Bde);
    EXPECT_EQ(formatFromExtension("pts.txt"), Format::Xyz);
    EXPECT_EQ(formatFromExtension("dir.v2/file"), std::nullopt);
    EXPECT_EQ(formatFromExtension("noext"), std::nullopt);
}

TEST(ParseFormat, RejectsUnknownNames) {
    EXPECT_EQ(parseFormat("pcd"), Format::Pcd);
    EXPECT_THROW(parseFormat("las"), UsageError);
}

}  // namespace
}  // namespace bde::io

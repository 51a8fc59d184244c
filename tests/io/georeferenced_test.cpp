// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Georeferenced clouds (UTM-sized double coordinates) keep their precision: positions are
// stored relative to a whole-unit origin, and every writer gives the coordinates back.
#include <cmath>
#include <cstring>

#include "bde/io/cloud_io.h"

#include "encodings.h"
#include "test_support.h"

namespace bde::io {
namespace {

// A binary PLY of 50 points at x ~ 500 km, y ~ 4,000 km (metres, as UTM), in double.
std::string utmPly(std::vector<double>& xyz) {
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 50\nproperty double x\n"
        "property double y\nproperty double z\nend_header\n";
    for (int i = 0; i < 50; ++i) {
        const double p[3] = {500000.123 + 0.0107 * i, 4000000.456 - 0.0031 * i,
                             100.789 + 0.001 * i};
        xyz.insert(xyz.end(), p, p + 3);
        ply.append(reinterpret_cast<const char*>(p), sizeof p);
    }
    return ply;
}

void expectCoordinates(const PointCloud& c, const std::vector<double>& xyz) {
    ASSERT_EQ(c.size() * 3, xyz.size());
    for (std::size_t k = 0; k < xyz.size(); ++k)
        ASSERT_NEAR(c.origin[k % 3] + double(c.positions[k]), xyz[k], 1e-6) << "value " << k;
}

TEST(Georeferenced, DoubleCoordinatesKeepTheirPrecisionRelativeToAnOrigin) {
    std::vector<double> xyz;
    ReadReport report;
    PointCloud c = readCloudFromMemory(utmPly(xyz), "utm.ply", {}, &report);
    EXPECT_EQ(c.origin, Eigen::Vector3d(500000, 4000000, 100));
    expectCoordinates(c, xyz);  // float alone would be off by up to 0.25 m at y = 4e6
    ASSERT_FALSE(report.notes.empty());
    EXPECT_EQ(report.notes[0],
              "double coordinates kept relative to the origin (500000 4000000 100)");
}

TEST(Georeferenced, EveryFormatWritesTheAbsoluteCoordinatesBack) {
    std::vector<double> xyz;
    PointCloud c = readCloudFromMemory(utmPly(xyz), "utm.ply", {});
    for (const auto& fe : test::allEncodings(true)) {
        const Format f = fe.format;
        const Encoding e = fe.encoding;
        SCOPED_TRACE(fe.name());
        PointCloud back = readCloudFromMemory(encodeCloud(c, f, e), "again", {});
        EXPECT_EQ(back.origin, c.origin);
        EXPECT_TRUE(test::sameBits(back.positions, c.positions, "positions"));
        expectCoordinates(back, xyz);
    }
}

TEST(Georeferenced, SmallDoubleCoordinatesNeedNoOrigin) {
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
        "property double z\nend_header\n0.5 -2 3\n1 2 1023.5\n";
    PointCloud c = readCloudFromMemory(ply, "small.ply", {});
    EXPECT_TRUE(c.origin.isZero(0));
    EXPECT_EQ(c.positions, (std::vector<float>{0.5f, -2, 3, 1, 2, 1023.5f}));
}

}  // namespace
}  // namespace bde::io

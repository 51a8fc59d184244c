// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Double extra fields: a file's double column that BDE does not interpret (a scanner's
// time stamp) stays double through every format, never rounded to float.
#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "encodings.h"
#include "test_support.h"

namespace bde::io {
namespace {

// 1.3e9 s plus microseconds: float's step there is 128 s, so float would keep none of it.
constexpr double kStamp = 1300000000.123456;

const ExtraField& field(const PointCloud& c, const std::string& name) {
    for (const ExtraField& e : c.extras)
        if (e.name == name) return e;
    throw std::runtime_error("no extra field " + name);
}

TEST(DoubleFields, APcdF8ColumnStaysDouble) {
    const std::string file =
        "VERSION 0.7\nFIELDS x y z timestamp\nSIZE 4 4 4 8\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 1300000000.123456\n4 5 6 -0.5\n";
    const PointCloud c = readCloudFromMemory(file, "t.pcd");
    const ExtraField& t = field(c, "timestamp");
    ASSERT_TRUE(t.isDouble);
    EXPECT_TRUE(t.values.empty());
    EXPECT_EQ(t.doubles, (std::vector<double>{kStamp, -0.5}));
    EXPECT_EQ(t.value(0), kStamp);
}

TEST(DoubleFields, APlyDoublePropertyStaysDouble) {
    const std::string file =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nproperty double gps_time\nproperty int ring\nend_header\n"
        "1 2 3 1300000000.123456 7\n";
    const PointCloud c = readCloudFromMemory(file, "t.ply");
    EXPECT_TRUE(field(c, "gps_time").isDouble);
    EXPECT_EQ(field(c, "gps_time").doubles, std::vector<double>{kStamp});
    EXPECT_FALSE(field(c, "ring").isDouble);  // integers are carried as float, as before
    EXPECT_EQ(field(c, "ring").values, std::vector<float>{7});
}

TEST(DoubleFields, BdeVersion2DeclaresThemAsNameColonDouble) {
    const PointCloud c = readCloudFromMemory(
        "2\nfields x y z gps_time:double\npoints 1\n1 2 3 1300000000.123456\n", "t.bde");
    EXPECT_EQ(field(c, "gps_time").doubles, std::vector<double>{kStamp});
    try {
        readCloudFromMemory("2\nfields x:double y z\npoints 0\n", "u.bde");
        FAIL() << "a double position was accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(
            e.what(),
            "u.bde: line 2: fields: 'x:double': only extra fields are double (positions keep "
            "their precision through origin)");
    }
}

// Every format and encoding writes a double field as double and reads back the same bits
// (NaN, -0, subnormals and the largest double included).
class DoubleFieldsRoundTrip : public ::testing::TestWithParam<test::FormatEncoding> {};

TEST_P(DoubleFieldsRoundTrip, KeepsEveryBit) {
    PointCloud c = test::randomCloud(40, 5);
    std::vector<double>& stamps = c.extras[1].doubles;
    const double specials[] = {std::numeric_limits<double>::quiet_NaN(), -0.0, 4.9e-324,
                               1.7976931348623157e308, kStamp};
    std::copy(std::begin(specials), std::end(specials), stamps.begin());
    test::TempDir tmp;
    const std::string path = tmp.file("c." + formatName(GetParam().format));
    writeCloud(c, path, {GetParam().format, GetParam().encoding});
    const PointCloud back = readCloud(path);
    test::expectSamePoints(c, back);
    const std::string text = test::readText(path);
    // The header declares the field double: SIZE 8 last in PCD, a double property in PLY.
    const char* declared = GetParam().format == Format::Pcd   ? " 8\nTYPE"
                           : GetParam().format == Format::Ply ? "property double gps_time\n"
                                                              : " gps_time:double\n";
    EXPECT_NE(text.find(declared), std::string::npos) << text.substr(0, 400);
}

INSTANTIATE_TEST_SUITE_P(EveryEncoding, DoubleFieldsRoundTrip,
                         ::testing::ValuesIn(test::allEncodings()),
                         [](const auto& info) { return test::testNameOf(info.param); });

TEST(DoubleFields, InvalidPointsAreRemovedFromThemToo) {
    PointCloud c = test::randomCloud(4, 1);
    c.positions[3] = std::numeric_limits<float>::quiet_NaN();  // point 1
    const std::vector<double> kept = {c.extras[1].doubles[0], c.extras[1].doubles[2],
                                      c.extras[1].doubles[3]};
    EXPECT_EQ(removeInvalidPoints(c), 1u);
    EXPECT_EQ(c.extras[1].doubles, kept);
    c.validate();
    c.resize(6);
    EXPECT_EQ(c.extras[1].doubles.size(), 6u);
    EXPECT_TRUE(c.extras[1].values.empty());
}

}  // namespace
}  // namespace bde::io

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Fitting a depth camera's pinhole to an organized cloud's grid: exact on a pinhole's
// image wherever its holes are, the same streamed as whole, and refused for grids that are
// not a pinhole's image.
#include "bde/core/sensor.h"

#include <cmath>

#include <gtest/gtest.h>

#include "bde/core/point_cloud.h"

#include "depth_image.h"

namespace bde {
namespace {

constexpr std::uint32_t kWidth = 64, kHeight = 48;
const Pinhole kLens{70.0, 74.0, 30.3, 20.6, kWidth, kHeight, {}};

void expectLens(const std::optional<Pinhole>& fitted, const Pinhole& lens, double tolerance) {
    ASSERT_TRUE(fitted.has_value());
    EXPECT_NEAR(fitted->fx, lens.fx, tolerance * lens.fx);
    EXPECT_NEAR(fitted->fy, lens.fy, tolerance * lens.fy);
    EXPECT_NEAR(fitted->cx, lens.cx, tolerance * lens.width);
    EXPECT_NEAR(fitted->cy, lens.cy, tolerance * lens.height);
    EXPECT_EQ(fitted->width, lens.width);
    EXPECT_EQ(fitted->height, lens.height);
}

TEST(Pinhole, APinholesImageGivesBackItsLensWhereverItsHolesAre) {
    expectLens(test::depthImage(kLens).fitPinhole(), kLens, 1e-5);
}

TEST(Pinhole, AnImageMovedWithItsSensorsPoseIsFittedInThePosesFrame) {
    const Viewpoint pose{
        {1.5f, -2, 0.25f},
        Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()))};
    Pinhole posed = kLens;
    posed.pose = pose;
    const std::optional<Pinhole> fitted = test::depthImage(posed).fitPinhole();
    expectLens(fitted, kLens, 1e-5);
    EXPECT_EQ(fitted->pose.position, pose.position);
    EXPECT_EQ(fitted->pose.orientation.coeffs(), pose.orientation.coeffs());
}

TEST(Pinhole, AnImageInItsCamerasFrameIsFittedThereWhateverItsViewpoint) {
    // PCL's VIEWPOINT may place the image in a larger scene without moving its points
    // (the bundled table scan's is a half turn about x): the image's own frame wins.
    PointCloud image = test::depthImage(kLens);
    image.viewpoint.orientation = Eigen::Quaternionf(0, 1, 0, 0);
    const std::optional<Pinhole> fitted = image.fitPinhole();
    expectLens(fitted, kLens, 1e-5);
    EXPECT_TRUE(fitted->pose.isDefault());
}

TEST(Pinhole, AStreamedGridFitsAsTheWholeDoes) {
    const PointCloud whole = test::depthImage(kLens);
    PinholeFit fit(kWidth, kHeight, whole.viewpoint);
    std::vector<std::size_t> first, second;
    for (std::size_t i = 0; i < whole.size(); ++i) (i < 1000 ? first : second).push_back(i);
    addToPinholeFit(selectPoints(whole, first), 0, fit);
    addToPinholeFit(selectPoints(whole, second), first.size(), fit);
    const auto streamed = fit.result(), fitted = whole.fitPinhole();
    ASSERT_TRUE(streamed && fitted);
    EXPECT_EQ(streamed->fx, fitted->fx);
    EXPECT_EQ(streamed->cy, fitted->cy);
}

TEST(Pinhole, GridsThatAreNoPinholesImageAreRefused) {
    // A spinning lidar's rings: columns follow the azimuth, rows the elevation.
    PointCloud rings;
    rings.width = kWidth;
    rings.height = kHeight;
    for (std::uint32_t row = 0; row < kHeight; ++row)
        for (std::uint32_t col = 0; col < kWidth; ++col) {
            const double azimuth = -1.2 + 2.4 * col / kWidth,
                         elevation = -0.4 + 0.8 * row / kHeight;
            rings.positions.insert(
                rings.positions.end(),
                {float(5 * std::sin(azimuth) * std::cos(elevation)), float(5 * std::sin(elevation)),
                 float(5 * std::cos(azimuth) * std::cos(elevation))});
        }
    EXPECT_FALSE(rings.fitPinhole()) << "rings";
    PointCloud behind = test::depthImage(kLens);
    behind.positions[3 * 100 + 2] = -1;
    EXPECT_FALSE(behind.fitPinhole()) << "a point behind the camera";
    Pinhole mirrored = kLens;
    mirrored.fx = -kLens.fx;
    EXPECT_FALSE(test::depthImage(mirrored).fitPinhole()) << "columns running right to left";
    PointCloud unorganized = test::depthImage(kLens);
    unorganized.width = std::uint32_t(unorganized.size());
    unorganized.height = 1;
    EXPECT_FALSE(unorganized.fitPinhole()) << "no grid";
    PinholeFit few(kWidth, kHeight);
    for (std::size_t i = 0; i + 1 < PinholeFit::kMinPoints; ++i)
        few.add(i * 5, Eigen::Vector3d(double(i), double(i % 3), 2));
    EXPECT_FALSE(few.result()) << "too few points";
}

}  // namespace
}  // namespace bde

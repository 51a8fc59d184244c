// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The emission a pixel shows directly, estimated from its own camera rays (Monte Carlo
// with AA, pixels the emitters' projections may cover): an emissive disc on black against
// its pixels' coverage by quadrature, unbiased at the rim and exact inside and outside.
#include <cmath>

#include "bde/render/camera.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "render_support.h"

namespace bde::render {
namespace {

constexpr int kSize = 24;
constexpr float kRadius = 0.3f, kEmission = 2;

// One black disc of radius 0.3 at the origin facing +z, emitting 2, seen from z = 1.
SceneDesc discScene(int samples) {
    SceneDesc scene;
    scene.objects.resize(1);
    Material lamp;
    lamp.diffuse = Eigen::Vector3f::Zero();
    lamp.emission = Eigen::Vector3f::Constant(kEmission);
    scene.objects[0].material = lamp;
    scene.camera.position = {0, 0, 1};
    scene.camera.lookAt = {0, 0, 0};
    scene.camera.angleY = 60;
    scene.render.width = scene.render.height = kSize;
    scene.render.illumination = RenderSettings::Illumination::MonteCarlo;
    scene.render.antialias = true;
    scene.render.samples = samples;
    scene.render.maxDepth = 1;
    scene.render.ambient = Eigen::Vector3f::Zero();
    return scene;
}

PointCloud disc() {
    PointCloud c;
    c.positions = {0, 0, 0};
    c.normals = {0, 0, 1};
    c.radii = {kRadius};
    c.width = 1;
    return c;
}

// The fraction of each pixel's area whose camera ray meets the disc (64 x 64 rays).
std::vector<double> coverage(const SceneDesc& scene) {
    const Camera camera(scene.camera, kSize, kSize);
    constexpr int kGrid = 64;
    std::vector<double> out(std::size_t(kSize) * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            int inside = 0;
            for (int j = 0; j < kGrid; ++j)
                for (int i = 0; i < kGrid; ++i) {
                    const Ray ray = camera.ray(x + (i + 0.5f) / kGrid, y + (j + 0.5f) / kGrid);
                    const Eigen::Vector3f p =
                        ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;
                    inside += p.norm() <= kRadius;
                }
            out[std::size_t(y) * kSize + x] = double(inside) / (kGrid * kGrid);
        }
    return out;
}

TEST(EmissionRim, ADiscsPixelsShowItsCoverageUnbiasedAndExactInsideAndOut) {
    const SceneDesc scene = discScene(8);
    BuildReport report;
    const RenderScene built = buildRenderScene(scene, {disc()}, report);
    RenderStats stats;
    ImagePasses passes;
    const Image image = renderImage(built, scene, stats, {}, &passes);
    const std::vector<double> truth = coverage(scene);
    double rimSquares = 0, rimError = 0, rimTruth = 0;
    int rim = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
        const double value = image.rgb[3 * k] / kEmission;
        EXPECT_EQ(passes.emission.rgb[3 * k], image.rgb[3 * k]) << k;  // black: all emission
        if (truth[k] == 0 || truth[k] == 1) {
            EXPECT_EQ(value, truth[k]) << "pixel " << k;
            continue;
        }
        ++rim;
        rimSquares += (value - truth[k]) * (value - truth[k]);
        rimError += value - truth[k];
        rimTruth += truth[k];
    }
    ASSERT_GT(rim, 40);
    const double rms = std::sqrt(rimSquares / rim);
    std::printf("rim pixels %d, rms coverage error %.4f, mean %+.4f of %.4f\n", rim, rms,
                rimError / rim, rimTruth / rim);
    // With 8 positions, the paths' own, a rim pixel's coverage is off by 0.067 (rms,
    // measured); its own 32 camera rays halve that.
    EXPECT_LT(rms, 0.045);
    EXPECT_LT(std::abs(rimError) / rimTruth, 0.03) << "the rim's total light";
    // The extra rays go to the pixels the disc's bounding sphere may project to, only.
    const Camera camera(scene.camera, kSize, kSize);
    const auto box = camera.imageBounds(Eigen::Vector3f::Zero(), kRadius);
    ASSERT_TRUE(box);
    const int x0 = std::max(0, int(std::floor(box->min().x()))),
              x1 = std::min(kSize - 1, int(box->max().x()));
    const int y0 = std::max(0, int(std::floor(box->min().y()))),
              y1 = std::min(kSize - 1, int(box->max().y()));
    const std::uint64_t footprint = std::uint64_t(x1 - x0 + 1) * (y1 - y0 + 1);
    EXPECT_LT(footprint, std::uint64_t(kSize) * kSize);
    EXPECT_EQ(stats.cameraRays, std::uint64_t(kSize) * kSize * 8 + footprint * 4 * 8);
}

TEST(EmissionRim, AnEmitterBesideTheImageAddsNoRaysAndOneBeforeTheLensAddsThemEverywhere) {
    SceneDesc scene = discScene(4);
    const std::uint64_t paths = std::uint64_t(kSize) * kSize * 4;
    for (const auto& [centre, extraPixels] :
         {std::pair{Eigen::Vector3f(5, 0, 0), std::uint64_t(0)},
          // 0.01 before the camera's plane: it projects far beyond the image on every side.
          std::pair{Eigen::Vector3f(0, 0, 1 - kRadius - 0.01f), std::uint64_t(kSize) * kSize}}) {
        PointCloud lamp = disc();
        std::copy_n(centre.data(), 3, lamp.positions.data());
        BuildReport report;
        const RenderScene built = buildRenderScene(scene, {lamp}, report);
        RenderStats stats;
        renderImage(built, scene, stats);
        EXPECT_EQ(stats.cameraRays, paths + extraPixels * 4 * 4) << centre.transpose();
    }
}

}  // namespace
}  // namespace bde::render

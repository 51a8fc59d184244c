// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// buildRenderScene in-process: object transforms in the thesis's order with normals by the
// inverse transpose, the scene's transform after a cloud's own, radii from the cloud,
// given or automatic (0.6 x the 6th neighbour, per object), and the per-point albedo.
#include "bde/render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>
#include <utility>

#include "bde/kdtree/surfel_radius.h"

#include "test_support.h"

namespace bde::render {
namespace {

constexpr float kHalfPi = float(M_PI / 2);

// One point at (1, 0, 0) with normal (1, 1, 0) / sqrt 2 and radius 0.1.
PointCloud onePoint() {
    PointCloud c;
    c.positions = {1, 0, 0};
    c.normals = {float(M_SQRT1_2), float(M_SQRT1_2), 0};
    c.radii = {0.1f};
    c.width = 1;
    return c;
}

RenderScene build(const SceneDesc& scene, const std::vector<PointCloud>& clouds) {
    BuildReport report;
    return buildRenderScene(scene, clouds, report);
}

void expectVector(const std::vector<float>& v, std::size_t i, Eigen::Vector3f expected) {
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(v[3 * i + a], expected[a], 1e-6f) << "element " << i << " axis " << a;
}

TEST(RenderScene, ObjectsAreScaledThenRotatedAboutZYXThenTranslated) {
    // M = T * Rx * Ry * Rz * S with S = (2, 1, 1), Rz and Rx a quarter turn, T = (0, 0, 5):
    // (1, 0, 0) -S-> (2, 0, 0) -Rz-> (0, 2, 0) -Rx-> (0, 0, 2) -T-> (0, 0, 7). Any other
    // order lands elsewhere. The normal goes by the inverse transpose R S^-1:
    // (1, 1, 0) -S^-1-> (0.5, 1, 0) ~ (1, 2, 0) -Rz-> (-2, 1, 0) -Rx-> (-2, 0, 1), / sqrt 5,
    // where transforming it as a point would give (-1, 0, 2) / sqrt 5.
    SceneDesc scene;
    SceneObjectDesc object;
    object.transform.scale = {2, 1, 1};
    object.transform.rotate = {kHalfPi, 0, kHalfPi};
    object.transform.translate = {0, 0, 5};
    scene.objects = {object};
    const RenderScene built = build(scene, {onePoint()});
    ASSERT_EQ(built.size(), 1u);
    expectVector(built.positions(), 0, {0, 0, 7});
    expectVector(built.normals(), 0, Eigen::Vector3f(-2, 0, 1) / std::sqrt(5.0f));
    // The cloud's radius field scales with the largest |scale|.
    EXPECT_FLOAT_EQ(built.radii()[0], 0.2f);
}

TEST(RenderScene, TheScenesTransformFollowsTheCloudsOwnObjectTransform) {
    // A BDE v2 object translated by (1, 0, 0) in its file, the scene scaling it by 3:
    // world = S_scene * (T_object * p), so the origin lands at (3, 0, 0), not (1, 0, 0).
    PointCloud cloud = onePoint();
    cloud.positions = {0, 0, 0};
    cloud.objects.resize(1);
    cloud.objects[0].transform.translate = {1, 0, 0};
    cloud.objectIndex = {0};
    SceneDesc scene;
    SceneObjectDesc object;
    object.transform.scale = {3, 3, 3};
    scene.objects = {object};
    const RenderScene built = build(scene, {cloud});
    expectVector(built.positions(), 0, {3, 0, 0});
    expectVector(built.normals(), 0, {float(M_SQRT1_2), float(M_SQRT1_2), 0});
}

// A square grid of n x n points of spacing h at height z.
std::vector<float> grid(int n, float h, float z) {
    std::vector<float> xyz;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) xyz.insert(xyz.end(), {i * h, j * h, z});
    return xyz;
}

// A built scene's arrays, view and tree describe each other, so callers read them only,
// and a move keeps the view on the arrays it moved (their buffers move with them); the
// accelerator is changed only by useAccelerator, which builds what it lacks.
static_assert(std::is_same_v<decltype(std::declval<const RenderScene&>().positions()),
                             const std::vector<float>&>);
static_assert(!std::is_copy_constructible_v<RenderScene>);
TEST(RenderScene, TheViewFollowsAMoveAndUseAcceleratorBuildsWhatItLacks) {
    SceneDesc scene;
    scene.objects.push_back({"cloud", {}, std::nullopt, false, 0});
    RenderScene built = build(scene, {onePoint()});
    ASSERT_EQ(built.accelerator(), RenderSettings::Accelerator::Bvh);
    EXPECT_TRUE(built.tree().nodes.empty());
    const float* centres = built.positions().data();
    const RenderScene moved = std::move(built);
    EXPECT_EQ(moved.view().centers, centres);
    EXPECT_EQ(moved.positions().data(), centres);
    RenderScene other = build(scene, {onePoint()});
    other.useAccelerator(RenderSettings::Accelerator::KdTree, 4);
    EXPECT_EQ(other.accelerator(), RenderSettings::Accelerator::KdTree);
    EXPECT_EQ(other.tree().options.maxLeaf, 4u);
    const Ray ray{{1, -1, 0}, {0, 1, 0}};  // through the point's disc
    EXPECT_EQ(kdtree::closestHit(other.tree(), ray, 0, 10)->surfel, 0u);
}

TEST(SurfelRadii, AreSixTenthsOfTheSixthNeighboursDistance) {
    // On a grid the 6th nearest other point of an interior point is a diagonal one, at
    // h sqrt 2 (4 at h, then 4 at h sqrt 2).
    const float h = 0.01f;
    const std::vector<float> xyz = grid(20, h, 0);
    const std::vector<float> r = kdtree::estimateSurfelRadii(xyz.data(), 400);
    for (int i = 1; i < 19; ++i)
        for (int j = 1; j < 19; ++j)
            ASSERT_NEAR(r[i * 20 + j], 0.6f * h * std::sqrt(2.0f), 1e-7f) << i << "," << j;
    // Scattered points against a brute-force 6th neighbour.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<float> cloud(3 * 500);
    for (float& v : cloud) v = u(rng);
    const std::vector<float> rc = kdtree::estimateSurfelRadii(cloud.data(), 500);
    for (std::size_t i = 0; i < 500; ++i) {
        std::vector<double> d;
        for (std::size_t j = 0; j < 500; ++j)
            if (j != i) {
                const double dx = cloud[3 * i] - cloud[3 * j],
                             dy = cloud[3 * i + 1] - cloud[3 * j + 1],
                             dz = cloud[3 * i + 2] - cloud[3 * j + 2];
                d.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
            }
        std::nth_element(d.begin(), d.begin() + 5, d.end());
        ASSERT_NEAR(rc[i], 0.6 * d[5], 1e-6) << "point " << i;
    }
}

TEST(SurfelRadii, AutomaticRadiiComeFromEachObjectsOwnSpacing) {
    // A fine grid (h = 0.01) 0.004 under a coarse one (h = 0.1), as a lamp under a
    // ceiling: per object each keeps 0.6 sqrt 2 h of its own grid; as one object the coarse
    // points' 6th neighbours would be fine-grid points, far closer.
    PointCloud cloud;
    cloud.positions = grid(20, 0.01f, 0);
    const std::vector<float> coarse = grid(8, 0.1f, 0.004f);
    cloud.positions.insert(cloud.positions.end(), coarse.begin(), coarse.end());
    const std::size_t n = 400 + 64;
    cloud.normals.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) cloud.normals[3 * i + 2] = 1;
    cloud.objects.resize(2);
    cloud.objectIndex.assign(n, 0);
    std::fill(cloud.objectIndex.begin() + 400, cloud.objectIndex.end(), 1u);
    cloud.width = std::uint32_t(n);
    SceneDesc scene;
    scene.objects.resize(1);
    BuildReport report;
    const RenderScene built = buildRenderScene(scene, {cloud}, report);
    EXPECT_EQ(report.radiusSource, "auto per object");
    auto at = [&](std::size_t i) { return built.radii()[i]; };
    EXPECT_NEAR(at(10 * 20 + 10), 0.6f * 0.01f * std::sqrt(2.0f), 1e-7f);
    EXPECT_NEAR(at(400 + 1 * 8 + 1), 0.6f * 0.1f * std::sqrt(2.0f), 1e-6f);
    // Without the object split the coarse point takes the fine grid's spacing.
    cloud.objects.clear();
    cloud.objectIndex.clear();
    const RenderScene merged = build(scene, {cloud});
    EXPECT_LT(merged.radii()[400 + 1 * 8 + 1], 0.6f * 0.02f);
    // A given radius wins over the automatic one; the cloud's own field over both.
    scene.render.surfelRadius = 0.05f;
    EXPECT_EQ(build(scene, {cloud}).radii()[0], 0.05f);
    cloud.radii.assign(n, 0.007f);
    EXPECT_EQ(build(scene, {cloud}).radii()[0], 0.007f);
}

TEST(RenderScene, AlbedoIsTheMaterialsDiffuseOrThePointsLinearColour) {
    PointCloud cloud = onePoint();
    cloud.colors = {255, 128, 0};
    SceneDesc scene;
    scene.objects.resize(1);
    // No diffuse named: the point's sRGB colour, decoded per channel.
    RenderScene built = build(scene, {cloud});
    expectVector(built.albedo(), 0, {1.0f, 0.2158605f, 0.0f});
    // A diffuse named: it wins, all three channels.
    scene.material.diffuse = {0.2f, 0.5f, 0.8f};
    scene.materialDiffuseGiven = true;
    built = build(scene, {cloud});
    expectVector(built.albedo(), 0, {0.2f, 0.5f, 0.8f});
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Normals on surfaces with known answers (planes, a sphere, a cylinder; clean and noisy),
// degenerate input, neighbourhood kinds, weights, and both orientations.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "bde/core/error.h"
#include "bde/kdtree/point_tree.h"
#include "bde/normals/compare.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

namespace bde::normals {
namespace {

std::vector<float> grid(int side, float h, int plane) {  // plane: 0 = XY, 1 = XZ, 2 = YZ
    std::vector<float> xyz;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) {
            float a = i * h, b = j * h;
            if (plane == 0) xyz.insert(xyz.end(), {a, b, 0.5f});
            if (plane == 1) xyz.insert(xyz.end(), {a, 0.5f, b});
            if (plane == 2) xyz.insert(xyz.end(), {0.5f, a, b});
        }
    return xyz;
}

// Fibonacci sphere: n nearly uniform points of radius r about c.
std::vector<float> sphere(std::size_t n, float r, Eigen::Vector3f c = Eigen::Vector3f::Zero()) {
    std::vector<float> xyz;
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (std::size_t i = 0; i < n; ++i) {
        double y = 1 - 2 * (i + 0.5) / n, rr = std::sqrt(1 - y * y), phi = golden * i;
        xyz.insert(xyz.end(), {float(c.x() + r * rr * std::cos(phi)), float(c.y() + r * y),
                               float(c.z() + r * rr * std::sin(phi))});
    }
    return xyz;
}

std::vector<float> radialNormals(const std::vector<float>& xyz, Eigen::Vector3f c, bool cylinder) {
    std::vector<float> out;
    for (std::size_t i = 0; i < xyz.size(); i += 3) {
        Eigen::Vector3f d = Eigen::Vector3f(xyz[i], xyz[i + 1], xyz[i + 2]) - c;
        if (cylinder) d.z() = 0;
        d.normalize();
        out.insert(out.end(), {d.x(), d.y(), d.z()});
    }
    return out;
}

TEST(EstimateNormals, AxisPlanesGiveTheAxisAndZeroCurvature) {
    for (int plane = 0; plane < 3; ++plane) {
        std::vector<float> xyz = grid(30, 0.01f, plane);
        NormalResult r = estimateNormals(xyz.data(), xyz.size() / 3, {});
        EXPECT_EQ(r.failed, 0u);
        const int axis = plane == 0 ? 2 : plane == 1 ? 1 : 0;
        for (std::size_t i = 0; i < xyz.size() / 3; ++i) {
            ASSERT_NEAR(std::abs(r.normals[3 * i + axis]), 1.0f, 1e-6f);
            ASSERT_NEAR(r.curvature[i], 0.0f, 1e-7f);
        }
    }
}

TEST(EstimateNormals, SphereNormalsAreRadial) {
    std::vector<float> xyz = sphere(5000, 1.0f);
    NormalResult r = estimateNormals(xyz.data(), 5000, {});
    std::vector<float> truth = radialNormals(xyz, Eigen::Vector3f::Zero(), false);
    AngleStatistics s = compareNormals(r.normals.data(), truth.data(), 5000);
    EXPECT_EQ(s.compared, 5000u);
    // PCA on a curved patch of 16 unevenly spread points tilts a little (measured: mean
    // 0.32, largest 0.76 degrees; PCL's estimator gives the same, see the cross-checks).
    EXPECT_LT(s.meanDegrees, 0.4);
    EXPECT_LT(s.maxDegrees, 1.0);
    // Curvature of a sphere patch of k points is small but not zero.
    EXPECT_GT(r.curvature[100], 0.0f);
    EXPECT_LT(r.curvature[100], 0.01f);
}

TEST(EstimateNormals, CylinderNormalsAreRadialWithNoise) {
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0f, 0.002f);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<float> clean, noisy;
    for (int i = 0; i < 8000; ++i) {
        float a = 2 * float(M_PI) * u(rng), z = 2 * u(rng);
        clean.insert(clean.end(), {std::cos(a), std::sin(a), z});
        float rr = 1 + noise(rng);
        noisy.insert(noisy.end(), {rr * std::cos(a), rr * std::sin(a), z});
    }
    NormalOptions o;
    o.k = 30;
    for (const auto* cloud : {&clean, &noisy}) {
        NormalResult r = estimateNormals(cloud->data(), 8000, o);
        std::vector<float> truth = radialNormals(*cloud, Eigen::Vector3f::Zero(), true);
        AngleStatistics s = compareNormals(r.normals.data(), truth.data(), 8000);
        // Bounds from measurements with margin: random sampling leaves neighbourhoods
        // lopsided (clean: 0.55 degrees mean); noise of 0.2% of the radius adds more.
        EXPECT_LT(s.meanDegrees, cloud == &clean ? 0.7 : 3.0) << s.meanDegrees;
    }
}

TEST(EstimateNormals, WeightsCentringAndNeighbourhoodKindsAgreeOnAPlane) {
    std::vector<float> xyz = grid(25, 0.01f, 0);
    const std::size_t n = xyz.size() / 3;
    NormalOptions variants[5];
    variants[0].weightExponent = 2;  // the thesis's d^-2
    variants[1].centering = Centering::Point;
    variants[2].k = 0, variants[2].radius = 0.025f;
    variants[3].k = 16, variants[3].radius = 0.015f;  // hybrid
    variants[4].minDistance = 0.005f;                 // leaves the point itself out
    for (const NormalOptions& o : variants) {
        NormalResult r = estimateNormals(xyz.data(), n, o);
        EXPECT_EQ(r.failed, 0u);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_NEAR(std::abs(r.normals[3 * i + 2]), 1.0f, 1e-6f);
    }
}

TEST(EstimateNormals, BruteForceBackendGivesTheSameNormals) {
    std::vector<float> xyz = sphere(800, 0.5f);
    NormalOptions o;
    NormalResult tree = estimateNormals(xyz.data(), 800, o);
    o.backend = SearchBackend::BruteForce;
    NormalResult brute = estimateNormals(xyz.data(), 800, o);
    AngleStatistics s = compareNormals(tree.normals.data(), brute.normals.data(), 800);
    EXPECT_LT(s.maxDegrees, 1e-3);
    for (std::size_t i = 0; i < 800; ++i) EXPECT_NEAR(tree.curvature[i], brute.curvature[i], 1e-6f);
}

// Normals at points of their own (PCL's setIndices and setSearchSurface): at the surface's
// points the very same bits as estimateNormals; off it, the surface's normal there.
TEST(EstimateNormalsAt, SurfacePointsGiveTheSameBitsAndOtherPointsTheSurfaceNormal) {
    const std::vector<float> xyz = sphere(3000, 1.0f);
    NormalOptions o;
    o.k = 12;
    const NormalResult all = estimateNormals(xyz.data(), 3000, o);
    const NormalResult at = estimateNormalsAt(xyz.data(), 3000, xyz.data(), 3000, o);
    EXPECT_EQ(at.normals, all.normals);
    EXPECT_EQ(at.curvature, all.curvature);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> queries = {0, 0, 1.01f, 0.6f, 0.8f, 0, nan, 0, 0};
    const NormalResult off = estimateNormalsAt(queries.data(), 3, xyz.data(), 3000, o);
    EXPECT_EQ(off.failed, 1u);
    EXPECT_TRUE(std::isnan(off.normals[6]));
    const std::vector<float> truth = radialNormals({0, 0, 1.01f, 0.6f, 0.8f, 0}, {0, 0, 0}, false);
    EXPECT_LT(compareNormals(off.normals.data(), truth.data(), 2).maxDegrees, 1.0);
    o.backend = SearchBackend::BruteForce;
    EXPECT_THROW(estimateNormalsAt(queries.data(), 3, xyz.data(), 3000, o), UsageError);
}

TEST(EstimateNormals, DegenerateInputGivesNaNNeverACrash) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Two points: too few. A NaN point: left out and NaN itself.
    std::vector<float> two = {0, 0, 0, 1, 0, 0};
    NormalResult r = estimateNormals(two.data(), 2, {});
    EXPECT_EQ(r.failed, 2u);
    EXPECT_TRUE(std::isnan(r.normals[0]));
    std::vector<float> withNaN = grid(5, 0.1f, 0);
    withNaN[0] = nan;
    r = estimateNormals(withNaN.data(), 25, {});
    EXPECT_EQ(r.failed, 1u);
    EXPECT_TRUE(std::isnan(r.normals[0]));
    EXPECT_NEAR(std::abs(r.normals[5]), 1.0f, 1e-6f);
    // Collinear points: the normal is some direction perpendicular to the line.
    std::vector<float> line;
    for (int i = 0; i < 50; ++i) line.insert(line.end(), {float(i), 2.0f * i, 0});
    r = estimateNormals(line.data(), 50, {});
    EXPECT_EQ(r.failed, 0u);
    Eigen::Vector3f dir = Eigen::Vector3f(1, 2, 0).normalized();
    EXPECT_NEAR(Eigen::Map<Eigen::Vector3f>(&r.normals[30]).dot(dir), 0.0f, 1e-5f);
    // Every point the same: no plane at all.
    std::vector<float> same(3 * 20, 0.25f);
    r = estimateNormals(same.data(), 20, {});
    EXPECT_EQ(r.failed, 20u);
    EXPECT_TRUE(std::isnan(r.curvature[0]));
    // No neighbourhood asked for: a usage error.
    NormalOptions none;
    none.k = 0;
    EXPECT_THROW(estimateNormals(same.data(), 20, none), UsageError);
}

TEST(Orientation, MinimumSpanningTreeTurnsASphereOutwards) {
    std::vector<float> xyz = sphere(4000, 1.0f);
    NormalResult r = estimateNormals(xyz.data(), 4000, {});
    std::mt19937 rng(3);
    for (std::size_t i = 0; i < 4000; ++i)  // scramble the signs
        if (rng() % 2)
            for (int a = 0; a < 3; ++a) r.normals[3 * i + a] *= -1;
    EXPECT_EQ(orientByMinimumSpanningTree(xyz.data(), 4000, r.normals.data()), 1u);
    std::vector<float> truth = radialNormals(xyz, Eigen::Vector3f::Zero(), false);
    EXPECT_EQ(compareNormals(r.normals.data(), truth.data(), 4000).signDisagreement, 0.0);
}

TEST(Orientation, EachSeparatePartIsSeededOutwards) {
    std::vector<float> a = sphere(1500, 0.3f, {-2, 0, 0}), b = sphere(1500, 0.3f, {2, 0, 0});
    a.insert(a.end(), b.begin(), b.end());
    NormalResult r = estimateNormals(a.data(), 3000, {});
    EXPECT_EQ(orientByMinimumSpanningTree(a.data(), 3000, r.normals.data()), 2u);
    std::vector<float> truthA =
        radialNormals(std::vector<float>(a.begin(), a.begin() + 4500), {-2, 0, 0}, false);
    std::vector<float> truthB =
        radialNormals(std::vector<float>(a.begin() + 4500, a.end()), {2, 0, 0}, false);
    EXPECT_EQ(compareNormals(r.normals.data(), truthA.data(), 1500).signDisagreement, 0.0);
    EXPECT_EQ(compareNormals(r.normals.data() + 4500, truthB.data(), 1500).signDisagreement, 0.0);
}

TEST(Orientation, TheEstimationsTreeGivesTheSameOrientationAsABuiltOne) {
    std::vector<float> xyz = sphere(3000, 1.0f);
    xyz.insert(xyz.end(), {NAN, 0, 0});  // not indexed by either tree
    const std::size_t n = xyz.size() / 3;
    const kdtree::PointTree tree = kdtree::buildPointTree(xyz.data(), n);
    NormalOptions o;
    o.tree = &tree;
    NormalResult r = estimateNormals(xyz.data(), n, o);
    std::mt19937 rng(5);
    for (std::size_t i = 0; i < n; ++i)
        if (rng() % 2)
            for (int a = 0; a < 3; ++a) r.normals[3 * i + a] *= -1;
    auto oriented = [&](const kdtree::PointTree* shared) {
        std::vector<float> normals = r.normals;
        MstOptions mst;
        mst.tree = shared;
        EXPECT_EQ(orientByMinimumSpanningTree(xyz.data(), n, normals.data(), mst), 1u);
        return normals;
    };
    const std::vector<float> built = oriented(nullptr);
    const std::vector<float> shared = oriented(&tree);
    EXPECT_EQ(0, std::memcmp(built.data(), shared.data(), built.size() * sizeof(float)));
    // A point of the tree without a normal: the tree is not the graph's, one is built.
    for (int a = 0; a < 3; ++a) r.normals[3 * 7 + a] = NAN;
    const std::vector<float> withHole = oriented(nullptr);
    const std::vector<float> sharedWithHole = oriented(&tree);
    EXPECT_EQ(0,
              std::memcmp(withHole.data(), sharedWithHole.data(), withHole.size() * sizeof(float)));
    EXPECT_TRUE(std::isnan(sharedWithHole[3 * 7]));
    std::vector<float> truth = radialNormals(xyz, Eigen::Vector3f::Zero(), false);
    EXPECT_EQ(compareNormals(sharedWithHole.data(), truth.data(), n - 1).signDisagreement, 0.0);
}

TEST(EstimateNormals, TimesTheTreeTheQueriesAndTheFit) {
    std::vector<float> xyz = sphere(20000, 1.0f);
    const NormalResult built = estimateNormals(xyz.data(), 20000, {});
    EXPECT_GT(built.seconds.tree, 0);
    EXPECT_GT(built.seconds.queries, 0);
    EXPECT_GT(built.seconds.fit, 0);
    const kdtree::PointTree tree = kdtree::buildPointTree(xyz.data(), 20000);
    NormalOptions o;
    o.tree = &tree;
    const NormalResult given = estimateNormals(xyz.data(), 20000, o);
    EXPECT_EQ(given.seconds.tree, 0);  // the caller built it
    EXPECT_GT(given.seconds.queries, 0);
    EXPECT_EQ(0, std::memcmp(built.normals.data(), given.normals.data(),
                             built.normals.size() * sizeof(float)));
}

TEST(Orientation, TowardsAViewpoint) {
    std::vector<float> xyz = grid(10, 0.1f, 0);
    NormalResult r = estimateNormals(xyz.data(), 100, {});
    orientTowardsViewpoint(xyz.data(), 100, r.normals.data(), {0, 0, -5});
    for (std::size_t i = 0; i < 100; ++i) EXPECT_FLOAT_EQ(r.normals[3 * i + 2], -1.0f);
}

TEST(CompareNormals, ReportsAnglesAndSigns) {
    const float s = std::sqrt(0.5f);
    std::vector<float> a = {0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0};
    std::vector<float> b = {0, 0, -1, 0, s, s, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(),
                            0, 0};
    AngleStatistics st = compareNormals(a.data(), b.data(), 4);
    EXPECT_EQ(st.compared, 3u);
    EXPECT_NEAR(st.maxDegrees, 45.0, 1e-4);
    EXPECT_NEAR(st.meanDegrees, 15.0, 1e-4);
    EXPECT_NEAR(st.signDisagreement, 1.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace bde::normals

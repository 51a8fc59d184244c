// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The point tree against brute force: k-NN and radius search on uniform, clustered,
// duplicated, collinear and planar clouds of 0 to 10,000 points, seeded by the loop index;
// k-NN through knnSearch and through each way of keeping the k best the processor can run.
#include "bde/kdtree/point_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "point_tree_knn.h"  // modules/kdtree/src: the kernels behind knnSearch

namespace bde::kdtree {
namespace {

enum class Shape { Uniform, Clustered, Duplicated, Collinear, Planar };

std::vector<float> makeCloud(Shape shape, std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::normal_distribution<float> g(0.0f, 0.01f);
    std::vector<float> xyz(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        float* p = &xyz[3 * i];
        switch (shape) {
            case Shape::Uniform:
                p[0] = u(rng), p[1] = u(rng), p[2] = u(rng);
                break;
            case Shape::Clustered: {
                float cx = std::floor(u(rng) * 3), cy = std::floor(u(rng) * 3);
                p[0] = cx + g(rng), p[1] = cy + g(rng), p[2] = g(rng);
                break;
            }
            case Shape::Duplicated:  // 8 distinct positions, each many times
                p[0] = float(i % 2), p[1] = float((i / 2) % 2), p[2] = float((i / 4) % 2);
                break;
            case Shape::Collinear:
                p[0] = u(rng), p[1] = 2 * p[0], p[2] = -p[0];
                break;
            case Shape::Planar:
                p[0] = u(rng), p[1] = u(rng), p[2] = 0.5f;
                break;
        }
    }
    return xyz;
}

float sqDist(const float* a, const float* b) {
    const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

// The exact answer: distances of the k nearest, sorted.
std::vector<float> bruteKnnDistances(const std::vector<float>& xyz, const float* q, std::size_t k) {
    std::vector<float> d;
    for (std::size_t i = 0; i < xyz.size() / 3; ++i) d.push_back(sqDist(&xyz[3 * i], q));
    std::sort(d.begin(), d.end());
    d.resize(std::min(k, d.size()));
    return d;
}

// A k-NN search as knnSearch's signature has it: knnSearch itself, or one of its kernels
// for the k it covers (maxK).
struct Searcher {
    std::string name;
    std::size_t maxK;
    std::function<std::size_t(const PointTree&, const float*, std::size_t, std::uint32_t*, float*)>
        search;
};

std::vector<Searcher> everySearcher() {
    std::vector<Searcher> all = {{"knnSearch", std::numeric_limits<std::size_t>::max(), knnSearch}};
    for (const detail::KnnKernel& kernel : detail::knnKernels())
        all.push_back({kernel.name, kernel.maxM,
                       [fn = kernel.search](const PointTree& tree, const float* q, std::size_t k,
                                            std::uint32_t* idx, float* d) -> std::size_t {
                           const std::size_t m = std::min(k, tree.size());
                           return m == 0 ? 0 : fn(tree, q, m, idx, d);
                       }});
    return all;
}

// Checks one k-NN answer: the distances equal brute force's exactly, each index has the
// distance reported, and indices are distinct (ties may pick different points).
void expectKnnMatches(const std::vector<float>& xyz, const PointTree& tree, const float* q,
                      std::size_t k, const Searcher& searcher = everySearcher().front()) {
    SCOPED_TRACE(searcher.name + ", k " + std::to_string(k));
    std::vector<std::uint32_t> idx(k + 1, 0xffffffffu);
    std::vector<float> dist(k + 1, -1.0f);
    std::size_t m = searcher.search(tree, q, k, idx.data(), dist.data());
    std::vector<float> expected = bruteKnnDistances(xyz, q, k);
    ASSERT_EQ(m, expected.size());
    for (std::size_t j = 0; j < m; ++j) {
        ASSERT_EQ(dist[j], expected[j]) << "rank " << j;
        ASSERT_EQ(sqDist(&xyz[3 * std::size_t(idx[j])], q), dist[j]);
    }
    std::vector<std::uint32_t> sorted(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(m));
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "repeated index";
    EXPECT_EQ(idx[m], 0xffffffffu) << "wrote past the result";
}

struct Case {
    Shape shape;
    const char* name;
};

class PointTreeShapes : public ::testing::TestWithParam<Case> {};

TEST_P(PointTreeShapes, KnnMatchesBruteForce) {
    const std::vector<Searcher> searchers = everySearcher();
    for (std::size_t n : {0u, 1u, 2u, 100u, 10000u}) {
        for (unsigned seed = 0; seed < 2; ++seed) {
            SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
            std::vector<float> xyz = makeCloud(GetParam().shape, n, seed);
            PointTree tree = buildPointTree(xyz.data(), n);
            EXPECT_EQ(tree.size(), n);
            std::mt19937 rng(seed + 100);
            std::uniform_real_distribution<float> u(-1.2f, 1.2f);
            for (int t = 0; t < 40; ++t) {
                float q[3] = {u(rng), u(rng), u(rng)};
                if (t % 2 && n > 0) std::copy_n(&xyz[3 * (rng() % n)], 3, q);  // a cloud point
                for (const Searcher& searcher : searchers)
                    for (std::size_t k : {1u, 2u, 7u, 16u, 24u, 50u, 64u})
                        if (std::min(k, n) <= searcher.maxK)
                            expectKnnMatches(xyz, tree, q, k, searcher);
            }
        }
    }
}

TEST_P(PointTreeShapes, RadiusMatchesBruteForce) {
    for (std::size_t n : {0u, 1u, 100u, 10000u}) {
        std::vector<float> xyz = makeCloud(GetParam().shape, n, 3);
        PointTree tree = buildPointTree(xyz.data(), n);
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        std::vector<Neighbor> found;
        for (int t = 0; t < 30; ++t) {
            float q[3] = {u(rng), u(rng), u(rng)};
            float r = 0.05f * float(t % 6 + 1);
            radiusSearch(tree, q, r, found);
            std::vector<std::pair<float, std::uint32_t>> expected;
            for (std::size_t i = 0; i < n; ++i) {
                float d = sqDist(&xyz[3 * i], q);
                if (d < r * r) expected.push_back({d, static_cast<std::uint32_t>(i)});
            }
            std::sort(expected.begin(), expected.end());
            ASSERT_EQ(found.size(), expected.size());
            for (std::size_t j = 0; j < found.size(); ++j) {
                EXPECT_EQ(found[j].index, expected[j].second);
                EXPECT_EQ(found[j].sqDistance, expected[j].first);
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Clouds, PointTreeShapes,
                         ::testing::Values(Case{Shape::Uniform, "uniform"},
                                           Case{Shape::Clustered, "clustered"},
                                           Case{Shape::Duplicated, "duplicated"},
                                           Case{Shape::Collinear, "collinear"},
                                           Case{Shape::Planar, "planar"}),
                         [](const auto& info) { return std::string(info.param.name); });

// On a grid every query has many neighbours at equal distances: the answer is the brute
// force's ordered by (distance, index), the lowest indices taken at the k-th distance,
// whatever the tree's leaf size and whichever way the k best are kept (each kernel, for
// the k it covers), and a subset of the points kept in their order (a tile of the cloud)
// that holds the neighbours finds the same ones.
TEST(PointTree, TiesAreBrokenByIndexWhateverTheTree) {
    std::vector<float> xyz;
    for (int i = 0; i < 24; ++i)
        for (int j = 0; j < 24; ++j)
            for (float z : {0.0f, 0.25f}) xyz.insert(xyz.end(), {0.25f * i, 0.25f * j, z});
    const std::size_t n = xyz.size() / 3;
    std::vector<std::uint32_t> order(n);
    for (const Searcher& searcher : everySearcher())
        for (const std::size_t k : {13u, 16u, 27u, 45u}) {
            if (k > searcher.maxK) continue;
            for (std::uint32_t leaf : {1u, 3u, 10u, 64u}) {
                const PointTree tree = buildPointTree(xyz.data(), n, {leaf});
                for (std::size_t q = 0; q < n; q += 7) {
                    const float* p = &xyz[3 * q];
                    for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
                    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
                        const float da = sqDist(&xyz[3 * a], p), db = sqDist(&xyz[3 * b], p);
                        return da < db || (da == db && a < b);
                    });
                    std::uint32_t idx[45];
                    float dist[45];
                    ASSERT_EQ(searcher.search(tree, p, k, idx, dist), k);
                    for (std::size_t j = 0; j < k; ++j)
                        ASSERT_EQ(idx[j], order[j]) << searcher.name << ", k " << k << ", leaf "
                                                    << leaf << ", query " << q << ", rank " << j;
                }
            }
        }
}

// knnSearch takes the quickest kernel for k, and the AVX2 and SSE4.2 ones wherever the
// processor has them, so that these tests run them (and the scalar ones beside them).
TEST(PointTree, KnnSearchTakesTheFirstKernelThatCoversK) {
    const std::vector<detail::KnnKernel>& kernels = detail::knnKernels();
    std::vector<std::string> names;
    for (const detail::KnnKernel& kernel : kernels) names.push_back(kernel.name);
    std::vector<std::string> expected;
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2")) expected = {"keys16_avx2", "keys32_avx2", "keys64_avx2"};
    if (__builtin_cpu_supports("sse4.2")) expected.push_back("keys16_sse42");
#endif
    expected.insert(expected.end(), {"keys16", "insertion"});
    EXPECT_EQ(names, expected);
    EXPECT_EQ(kernels.back().maxM, std::numeric_limits<std::size_t>::max());
    // What the reports name: the first kernel whose maxM covers k.
    for (const std::size_t k : {1u, 16u, 17u, 32u, 64u, 65u, 1000u}) {
        const auto covers = std::find_if(kernels.begin(), kernels.end(),
                                         [k](const detail::KnnKernel& c) { return k <= c.maxM; });
        EXPECT_STREQ(knnKernelName(k), covers->name) << "k " << k;
    }
}

TEST(PointTree, SkipsInvalidPoints) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> xyz = {
        0, 0, 0, nan, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::infinity(), 0};
    PointTree tree = buildPointTree(xyz.data(), 4);
    EXPECT_EQ(tree.size(), 2u);
    std::uint32_t idx[4];
    float d[4];
    float q[3] = {0.9f, 0, 0};
    ASSERT_EQ(knnSearch(tree, q, 4, idx, d), 2u);
    EXPECT_EQ(idx[0], 2u);
    EXPECT_EQ(idx[1], 0u);
}

// Each point's reach to its k nearest (itself first) is the brute-force k-th distance;
// with fewer than k points indexed, the farthest there is; NaN for an invalid point.
TEST(PointTree, FarthestOfKNearestIsTheBruteForceKthDistance) {
    const std::vector<float> xyz = makeCloud(Shape::Clustered, 3000, 5);
    const PointTree tree = buildPointTree(xyz.data(), 3000);
    const std::vector<float> d2 = farthestOfKNearest(tree, xyz.data(), 3000, 7);
    for (std::size_t i = 0; i < 3000; i += 37)
        EXPECT_EQ(d2[i], bruteKnnDistances(xyz, &xyz[3 * i], 7)[6]) << "point " << i;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> few = {0, 0, 0, 3, 0, 0, nan, 0, 0};
    const std::vector<float> d =
        farthestOfKNearest(buildPointTree(few.data(), 3), few.data(), 3, 7);
    EXPECT_EQ(d[0], 9.0f);
    EXPECT_EQ(d[1], 9.0f);
    EXPECT_TRUE(std::isnan(d[2]));
}

TEST(PointTree, LeavesRespectTheLeafSizeAndNodesAreEightBytes) {
    std::vector<float> xyz = makeCloud(Shape::Uniform, 5000, 1);
    PointTree tree = buildPointTree(xyz.data(), 5000, {8});
    std::size_t leaves = 0, slots = 0;
    for (const KdNode& n : tree.nodes)
        if (n.isLeaf()) {
            ++leaves;
            slots += n.count();
            EXPECT_LE(n.count(), 8u);
        }
    EXPECT_EQ(slots, 5000u);  // each point in exactly one leaf
    EXPECT_EQ(tree.nodes.size(), 2 * leaves - 1);
    EXPECT_LT(tree.depth, 40u);
    static_assert(sizeof(KdNode) == 8);
}

// Scanners write one position many times (0,0,0 for a missed return, a stopped scan
// head): all copies land in one leaf. k-NN there takes the first k copies in leaf order,
// and stops once it has them, so a query costs about k visits, not the leaf's size (all
// of these queries scanning every copy would take minutes; bde-info did).
TEST(PointTree, CoincidingPointsAreTakenInLeafOrderWithoutScanningThemAll) {
    constexpr std::size_t kCopies = 200000, kOthers = 1000;
    std::vector<float> xyz(3 * kCopies, 0.0f);
    const std::vector<float> others = makeCloud(Shape::Uniform, kOthers, 5);
    xyz.insert(xyz.end(), others.begin(), others.end());
    const PointTree tree = buildPointTree(xyz.data(), xyz.size() / 3);
    std::vector<std::uint32_t> copiesInLeafOrder;
    for (std::uint32_t index : tree.indices)
        if (index < kCopies) copiesInLeafOrder.push_back(index);
    std::uint32_t idx[16];
    float d[16];
    for (const Searcher& searcher : everySearcher()) {
        if (searcher.maxK < 16) continue;
        for (std::size_t i = 0; i < kCopies; ++i) {
            ASSERT_EQ(searcher.search(tree, &xyz[3 * i], 16, idx, d), 16u) << searcher.name;
            ASSERT_EQ(d[15], 0.0f);
            ASSERT_TRUE(std::equal(idx, idx + 16, copiesInLeafOrder.begin()))
                << searcher.name << ", query " << i;
        }
        // A point away from the copies.
        expectKnnMatches(xyz, tree, &xyz[3 * kCopies], 16, searcher);
    }
}

TEST(PointTree, ExponentiallyClusteredPointsKeepTheDepthBounded) {
    // Each point halves the distance to the origin: midpoint splits alone would peel one
    // point per level; the median fallback keeps the depth logarithmic past level 40.
    std::vector<float> xyz;
    for (int i = 0; i < 2000; ++i)
        xyz.insert(xyz.end(), {std::ldexp(1.0f, -(i % 120)), float(i / 120), 0});
    PointTree tree = buildPointTree(xyz.data(), xyz.size() / 3, {1});
    EXPECT_LE(tree.depth, 120u);
    float q[3] = {0, 0, 0};
    expectKnnMatches(xyz, tree, q, 10);
}

}  // namespace
}  // namespace bde::kdtree

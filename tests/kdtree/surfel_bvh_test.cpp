// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The surfel BVH against brute force, as the k-d tree's tests pin it: closest hits at the
// same t for random rays over disc and sphere surfels, any-hit agreeing, no self-hits, no
// leaks through a tiled plane; every surfel in exactly one leaf; the same hierarchy on
// any thread count.
#include "bde/kdtree/surfel_bvh.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "bde/core/error.h"
#include "bde/kdtree/surfel_tree.h"

#include "surfel_fixtures.h"

namespace bde::kdtree {
namespace {

using namespace testing_surfels;

class SurfelBvhShapes : public ::testing::TestWithParam<SurfelShape> {};

TEST_P(SurfelBvhShapes, ClosestHitMatchesBruteForce) {
    for (std::size_t n : {0u, 1u, 2u, 9u, 100u, 5000u}) {
        for (unsigned seed = 0; seed < 2; ++seed) {
            SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
            Surfels s = randomSurfels(n, seed);
            SurfelView v = s.view(GetParam());
            SurfelBvh bvh = buildSurfelBvh(v, {});
            std::mt19937 rng(seed + 10);
            int hits = 0;
            for (int i = 0; i < 2000; ++i) {
                Ray ray = randomRay(rng);
                auto expected = closestHitBruteForce(v, ray, 0.0f, 100.0f);
                expectSameHit(closestHit(bvh, ray, 0.0f, 100.0f), expected);
                hits += expected.has_value();
                EXPECT_EQ(anyHit(bvh, ray, 0.0f, 100.0f), expected.has_value());
                if (expected) {
                    EXPECT_FALSE(anyHit(bvh, ray, 0.0f, 0.999f * expected->t));
                    // Skipping the surfel hit finds the next one, as brute force does.
                    expectSameHit(closestHit(bvh, ray, 0.0f, 100.0f, expected->surfel),
                                  closestHitBruteForce(v, ray, 0.0f, 100.0f, expected->surfel));
                }
            }
            if (n >= 100) {
                EXPECT_GT(hits, 100);  // the rays do meet surfels
            }
        }
    }
}

TEST_P(SurfelBvhShapes, AnyLeafSizeGivesTheSameHits) {
    Surfels s = randomSurfels(3000, 4);
    SurfelView v = s.view(GetParam());
    for (std::uint32_t leaf : {1u, 2u, 3u, 4u, 5u, 16u, 64u}) {  // whole and partial groups
        SCOPED_TRACE("leaf " + std::to_string(leaf));
        BvhOptions o;
        o.maxLeaf = leaf;
        SurfelBvh bvh = buildSurfelBvh(v, o);
        EXPECT_LE(statistics(bvh).largestLeaf, leaf);
        std::mt19937 rng(9);
        for (int i = 0; i < 500; ++i) {
            Ray ray = randomRay(rng);
            expectSameHit(closestHit(bvh, ray, 0.0f, 100.0f),
                          closestHitBruteForce(v, ray, 0.0f, 100.0f));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, SurfelBvhShapes,
                         ::testing::Values(SurfelShape::Disc, SurfelShape::Sphere),
                         [](const auto& info) {
                             return info.param == SurfelShape::Disc ? std::string("disc")
                                                                    : std::string("sphere");
                         });

TEST(SurfelBvh, ListsEverySurfelOnceAndLeavesOutTheInvalid) {
    Surfels s = randomSurfels(1000, 3);
    s.centers[3 * 17] = std::numeric_limits<float>::quiet_NaN();
    s.radii[40] = std::numeric_limits<float>::infinity();
    SurfelBvh bvh = buildSurfelBvh(s.view(SurfelShape::Disc), {});
    std::vector<std::uint32_t> listed = bvh.indices;
    std::sort(listed.begin(), listed.end());
    std::vector<std::uint32_t> expected(1000);
    std::iota(expected.begin(), expected.end(), 0u);
    expected.erase(expected.begin() + 40);
    expected.erase(expected.begin() + 17);
    EXPECT_EQ(listed, expected);
}

// Each leaf's records start the group its node names, field by field, in the order of
// `indices`; the lanes past its end have a NaN centre and no surfel; the leaves' groups
// fill the records exactly.
TEST(SurfelBvh, EachLeafsGroupsHoldItsSurfelsAndPaddingNoRayCanHit) {
    Surfels s = randomSurfels(3000, 8);
    const SurfelView v = s.view(SurfelShape::Disc);
    const SurfelBvh bvh = buildSurfelBvh(v, {});
    constexpr std::uint32_t G = SurfelBvh::kGroup;
    std::size_t groups = 0, position = 0;
    std::vector<std::uint32_t> seen;
    for (const BvhNode& node : bvh.nodes)
        for (int l = 0; l < 4; ++l) {
            if (node.count[l] == 0) continue;
            const std::uint32_t leafGroups = (node.count[l] + G - 1) / G;
            groups += leafGroups;
            for (std::uint32_t k = 0; k < G * leafGroups; ++k) {
                const float* g =
                    bvh.records.data() + SurfelBvh::kGroupFloats * (node.child[l] + k / G) + k % G;
                std::uint32_t id;
                std::memcpy(&id, g + 7 * G, 4);
                if (k >= node.count[l]) {
                    EXPECT_TRUE(std::isnan(g[0]) && std::isnan(g[G]) && std::isnan(g[2 * G]));
                    EXPECT_EQ(id, UINT32_MAX);
                    continue;
                }
                seen.push_back(id);
                ASSERT_LT(id, v.count);
                for (int a = 0; a < 3; ++a) {
                    EXPECT_EQ(g[a * G], v.centers[3 * id + a]);
                    EXPECT_EQ(g[(4 + a) * G], v.normals[3 * id + a]);
                }
                EXPECT_EQ(g[3 * G], v.radius(id) * v.radius(id));
            }
            position += node.count[l];
        }
    EXPECT_EQ(bvh.records.size(), SurfelBvh::kGroupFloats * groups);
    EXPECT_EQ(position, bvh.indices.size());
    std::vector<std::uint32_t> listed = bvh.indices;
    std::sort(seen.begin(), seen.end());
    std::sort(listed.begin(), listed.end());
    EXPECT_EQ(seen, listed);
}

TEST(SurfelBvh, NoRayLeaksThroughTheSeamsOfATiledPlane) {
    expectNoLeaksThroughATiledPlane([](const SurfelView& v) { return buildSurfelBvh(v, {}); });
}

TEST(SurfelBvh, AxisParallelRaysFromABoxFaceStillHit) {
    // Rays with zero direction components, starting exactly on the plane of the discs'
    // (zero-width) boxes: the case where a slab test meets 0 x infinity.
    Surfels s = tiledPlane(10, 0.1f);
    SurfelBvh bvh = buildSurfelBvh(s.view(SurfelShape::Disc), {});
    for (int i = 0; i < 10; ++i) {
        const Ray down{{0.1f * i, 0.2f, 1.0f}, {0, 0, -1}};
        auto hit = closestHit(bvh, down, 0.0f, 10.0f);
        ASSERT_TRUE(hit.has_value());
        EXPECT_FLOAT_EQ(hit->t, 1.0f);
        // Along the plane, in it: a disc has no thickness, so nothing is hit.
        const Ray along{{-1.0f, 0.1f * i, 0.0f}, {1, 0, 0}};
        EXPECT_EQ(closestHit(bvh, along, 0.0f, 10.0f).has_value(),
                  closestHitBruteForce(s.view(SurfelShape::Disc), along, 0.0f, 10.0f).has_value());
    }
}

TEST(SurfelBvh, ARayLeavingASurfelDoesNotHitItself) {
    expectNoSelfHits([](const SurfelView& v) { return buildSurfelBvh(v, {}); });
}

TEST(SurfelBvh, CoincidentSurfelsStayWithinTheTraversalsDepth) {
    // Identical centres give the SAH no plane: the build halves the ranges instead.
    Surfels s;
    for (int i = 0; i < 5000; ++i) {
        s.centers.insert(s.centers.end(), {0.5f, 0.5f, 0.5f});
        s.normals.insert(s.normals.end(), {0, 0, 1});
        s.radii.push_back(0.1f);
    }
    SurfelBvh bvh = buildSurfelBvh(s.view(SurfelShape::Disc), {});
    EXPECT_LE(statistics(bvh).largestLeaf, bvh.options.maxLeaf);
    auto hit = closestHit(bvh, Ray{{0.5f, 0.5f, 2.0f}, {0, 0, -1}}, 0.0f, 10.0f);
    ASSERT_TRUE(hit.has_value());
    EXPECT_FLOAT_EQ(hit->t, 1.5f);
    EXPECT_FALSE(anyHit(bvh, Ray{{0.5f, 0.5f, 2.0f}, {0, 0, 1}}, 0.0f, 10.0f));
}

TEST(SurfelBvh, SurfelsAtTheEdgeOfFloatsRangeNeitherCrashNorHideOthers) {
    // Centres and radii near FLT_MAX overflow the boxes and the centre sums to infinity:
    // the binning must neither index outside its bins nor lose the ordinary surfels.
    Surfels s = randomSurfels(2000, 8);
    const float huge = 3e38f;
    for (int i = 0; i < 40; ++i) {
        const float sign = i % 2 ? 1.0f : -1.0f;
        s.centers.insert(s.centers.end(), {sign * huge, huge * (i % 3 == 0), -sign * huge});
        s.normals.insert(s.normals.end(), {0, 0, 1});
        s.radii.push_back(i % 4 == 0 ? huge : 1.0f);
    }
    const SurfelView v = s.view(SurfelShape::Disc);
    SurfelBvh bvh = buildSurfelBvh(v, {});
    EXPECT_EQ(bvh.indices.size(), v.count);
    std::mt19937 rng(12);
    for (int i = 0; i < 2000; ++i) {
        Ray ray = randomRay(rng);
        expectSameHit(closestHit(bvh, ray, 0.0f, 100.0f),
                      closestHitBruteForce(v, ray, 0.0f, 100.0f));
    }
}

TEST(SurfelBvh, RejectsOptionsOutOfRange) {
    Surfels s = randomSurfels(10, 1);
    BvhOptions o;
    o.maxLeaf = 0;
    EXPECT_THROW(buildSurfelBvh(s.view(SurfelShape::Disc), o), UsageError);
    o = {};
    o.intersectCost = 0;
    EXPECT_THROW(buildSurfelBvh(s.view(SurfelShape::Disc), o), UsageError);
    SurfelView noNormals = s.view(SurfelShape::Disc);
    noNormals.normals = nullptr;
    EXPECT_THROW(buildSurfelBvh(noNormals, {}), UsageError);
}

TEST(SurfelBvh, StatisticsDescribeTheHierarchy) {
    Surfels s = randomSurfels(2000, 2);
    SurfelView v = s.view(SurfelShape::Disc);
    SurfelBvh bvh = buildSurfelBvh(v, {});
    BvhStatistics st = statistics(bvh);
    EXPECT_EQ(st.nodes, bvh.nodes.size());
    EXPECT_NEAR(st.meanLeaf * double(st.leaves), 2000.0, 1e-6);  // each surfel once
    EXPECT_LE(st.largestLeaf, bvh.options.maxLeaf);
    EXPECT_GT(st.sahCost, 0);
    EXPECT_LT(st.sahCost, 2000.0);  // better than testing everything
    EXPECT_GT(st.depth, 2u);
}

TEST(SurfelBvh, TheParallelBuildMakesTheSameHierarchyOnAnyThreadCount) {
    Surfels s = randomSurfels(60000, 5);  // large enough for the top levels to run as tasks
    SurfelView v = s.view(SurfelShape::Disc);
    omp_set_num_threads(1);
    SurfelBvh one = buildSurfelBvh(v, {});
    omp_set_num_threads(2);
    SurfelBvh two = buildSurfelBvh(v, {});
    ASSERT_EQ(one.nodes.size(), two.nodes.size());
    EXPECT_EQ(std::memcmp(one.nodes.data(), two.nodes.data(), one.nodes.size() * sizeof(BvhNode)),
              0);
    EXPECT_EQ(one.indices, two.indices);
    ASSERT_EQ(one.records.size(), two.records.size());
    EXPECT_EQ(
        std::memcmp(one.records.data(), two.records.data(), one.records.size() * sizeof(float)), 0);
    std::mt19937 rng(4);
    for (int i = 0; i < 500; ++i) {
        Ray ray = randomRay(rng);
        expectSameHit(closestHit(two, ray, 0.0f, 100.0f),
                      closestHitBruteForce(v, ray, 0.0f, 100.0f));
    }
}

}  // namespace
}  // namespace bde::kdtree

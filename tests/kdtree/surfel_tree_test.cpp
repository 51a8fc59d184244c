// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The SAH surfel tree against brute force: closest hits identical (surfel and t) for
// random rays over disc and sphere surfels; any-hit agreeing; no self-hits; no leaks
// through the seams of a disc-tiled plane.
#include "bde/kdtree/surfel_tree.h"

#include <omp.h>

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "bde/core/error.h"
#include "bde/core/progress.h"
#include "bde/kdtree/surfel_bvh.h"

#include "surfel_fixtures.h"

namespace bde::kdtree {
namespace {

using namespace testing_surfels;

class SurfelTreeShapes : public ::testing::TestWithParam<SurfelShape> {};

TEST_P(SurfelTreeShapes, ClosestHitMatchesBruteForce) {
    for (std::size_t n : {0u, 1u, 2u, 100u, 5000u}) {
        for (unsigned seed = 0; seed < 2; ++seed) {
            SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
            Surfels s = randomSurfels(n, seed);
            SurfelView v = s.view(GetParam());
            SurfelTree tree = buildSurfelTree(v, {});
            std::mt19937 rng(seed + 10);
            int hits = 0;
            for (int i = 0; i < 2000; ++i) {
                Ray ray = randomRay(rng);
                auto expected = closestHitBruteForce(v, ray, 0.0f, 100.0f);
                auto got = closestHit(tree, ray, 0.0f, 100.0f);
                expectSameHit(got, expected);
                hits += expected.has_value();
                // Any-hit agrees, over the whole ray and over a range that ends short of
                // the closest hit.
                EXPECT_EQ(anyHit(tree, ray, 0.0f, 100.0f), expected.has_value());
                if (expected) {
                    EXPECT_FALSE(anyHit(tree, ray, 0.0f, 0.999f * expected->t));
                }
            }
            if (n >= 100) {
                EXPECT_GT(hits, 100);  // the rays do meet surfels
            }
        }
    }
}

TEST_P(SurfelTreeShapes, SmallLeavesAndDeepTreesGiveTheSameHits) {
    Surfels s = randomSurfels(3000, 4);
    SurfelView v = s.view(GetParam());
    SahOptions fine;
    fine.maxLeaf = 1;
    SurfelTree tree = buildSurfelTree(v, fine);
    SahStatistics st = statistics(tree, v.count);
    EXPECT_LE(st.depth, std::size_t(tree.options.maxDepth));
    EXPECT_GT(st.depth, 5u);
    std::mt19937 rng(9);
    for (int i = 0; i < 1000; ++i) {
        Ray ray = randomRay(rng);
        expectSameHit(closestHit(tree, ray, 0.0f, 100.0f),
                      closestHitBruteForce(v, ray, 0.0f, 100.0f));
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, SurfelTreeShapes,
                         ::testing::Values(SurfelShape::Disc, SurfelShape::Sphere),
                         [](const auto& info) {
                             return info.param == SurfelShape::Disc ? std::string("disc")
                                                                    : std::string("sphere");
                         });

TEST(SurfelTree, NoRayLeaksThroughTheSeamsOfATiledPlane) {
    expectNoLeaksThroughATiledPlane([](const SurfelView& v) { return buildSurfelTree(v, {}); });
}

TEST(SurfelTree, ARayLeavingASurfelDoesNotHitItself) {
    expectNoSelfHits([](const SurfelView& v) { return buildSurfelTree(v, {}); });
}

TEST(SurfelTree, CoincidentSurfelsStillBuildAndHit) {
    Surfels s;
    for (int i = 0; i < 500; ++i) {
        s.centers.insert(s.centers.end(), {0.5f, 0.5f, 0.5f});
        s.normals.insert(s.normals.end(), {0, 0, 1});
        s.radii.push_back(0.1f);
    }
    SurfelView v = s.view(SurfelShape::Disc);
    SurfelTree tree = buildSurfelTree(v, {});
    auto hit = closestHit(tree, Ray{{0.5f, 0.5f, 2.0f}, {0, 0, -1}}, 0.0f, 10.0f);
    ASSERT_TRUE(hit.has_value());
    EXPECT_FLOAT_EQ(hit->t, 1.5f);
}

TEST(SurfelTree, RejectsOptionsOutOfRange) {
    Surfels s = randomSurfels(10, 1);
    SahOptions o;
    o.maxLeaf = 0;
    EXPECT_THROW(buildSurfelTree(s.view(SurfelShape::Disc), o), UsageError);
    o = {};
    o.emptyBonus = 2;
    EXPECT_THROW(buildSurfelTree(s.view(SurfelShape::Disc), o), UsageError);
    o = {};
    o.maxDepth = 99;
    EXPECT_THROW(buildSurfelTree(s.view(SurfelShape::Disc), o), UsageError);
}

TEST(SurfelTree, StatisticsDescribeTheTree) {
    Surfels s = randomSurfels(2000, 2);
    SurfelView v = s.view(SurfelShape::Disc);
    SurfelTree tree = buildSurfelTree(v, {});
    SahStatistics st = statistics(tree, v.count);
    EXPECT_EQ(st.nodes, tree.nodes.size());
    EXPECT_EQ(st.nodes, 2 * st.leaves - 1);
    EXPECT_GT(st.sahCost, 0);
    EXPECT_LT(st.sahCost, 80.0 * 2000);     // better than testing everything
    EXPECT_GE(tree.indices.size(), 2000u);  // straddlers listed in both children
    EXPECT_EQ(tree.options.maxDepth, static_cast<int>(std::lround(8 + 1.3 * std::log2(2000.0))));
}

TEST(SurfelTree, TheParallelBuildMakesTheSameTreeOnAnyThreadCount) {
    Surfels s = randomSurfels(60000, 5);  // large enough for the top levels to run as tasks
    SurfelView v = s.view(SurfelShape::Disc);
    omp_set_num_threads(1);
    SurfelTree one = buildSurfelTree(v, {});
    omp_set_num_threads(2);
    SurfelTree two = buildSurfelTree(v, {});
    ASSERT_EQ(one.nodes.size(), two.nodes.size());
    EXPECT_EQ(std::memcmp(one.nodes.data(), two.nodes.data(), one.nodes.size() * sizeof(KdNode)),
              0);
    EXPECT_EQ(one.indices, two.indices);
    std::mt19937 rng(4);
    for (int i = 0; i < 500; ++i) {
        Ray ray = randomRay(rng);
        expectSameHit(closestHit(two, ray, 0.0f, 100.0f),
                      closestHitBruteForce(v, ray, 0.0f, 100.0f));
    }
}

// A progress callback that throws mid-build ends both builds with its exception, while
// their OpenMP tasks are still building the other halves: each waits for its tasks before
// the exception leaves (one leaving early would free what a running task still uses).
TEST(TreeBuilds, AProgressCallbackThatThrowsMidBuildEndsTheBuildWithItsException) {
    struct Stop {};
    const Surfels s = randomSurfels(200000, 3);
    const SurfelView view = s.view(SurfelShape::Disc);
    const Progress throwing = [](double done) {
        if (done > 0 && done < 1) throw Stop{};
    };
    for (int round = 0; round < 3; ++round) {
        EXPECT_THROW(buildSurfelBvh(view, {}, throwing), Stop);
        EXPECT_THROW(buildSurfelTree(view, {}, throwing), Stop);
    }
    // And the builds still work afterwards, on the same threads.
    EXPECT_EQ(buildSurfelBvh(view).indices.size(), 200000u);
}

}  // namespace
}  // namespace bde::kdtree

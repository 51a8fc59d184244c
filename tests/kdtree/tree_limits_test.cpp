// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The trees' size limits (core/limits.h) are input errors that name them, before any
// work: never a failed internal check (exit 3) or an index that wraps.
#include "tree_limits.h"  // modules/kdtree/src

#include <string>

#include <gtest/gtest.h>

#include "bde/core/error.h"
#include "bde/core/limits.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_tree.h"

namespace bde::kdtree {
namespace {

// The message of f's InputError ("" when it throws none).
template <class F>
std::string inputErrorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A view that claims `count` surfels: the limit is checked before any is read.
SurfelView claiming(std::size_t count) {
    static const float one[3] = {0, 0, 1};
    SurfelView v;
    v.centers = one;
    v.normals = one;
    v.uniformRadius = 1;
    v.count = count;
    return v;
}

TEST(TreeLimits, MoreSurfelsThanATreeHoldsAreAnInputErrorNamingTheLimit) {
    const SurfelView v = claiming(kMaxSurfels + 1);
    EXPECT_EQ(inputErrorOf([&] { buildSurfelBvh(v); }),
              "2147483648 surfels: a surfel BVH holds at most 2147483647 (split the cloud into "
              "tiles: bde-tile)");
    EXPECT_EQ(inputErrorOf([&] { buildSurfelTree(v); }),
              "2147483648 surfels: a k-d tree holds at most 2147483647 (split the cloud into "
              "tiles: bde-tile)");
}

TEST(TreeLimits, MorePointsThanAPointTreeIndexesAreAnInputErrorNamingTheLimit) {
    const float one[3] = {0, 0, 0};
    EXPECT_EQ(inputErrorOf([&] { buildPointTree(one, kMaxTreePoints + 1); }),
              "4294967296 points: a point tree holds at most 4294967295 (split the cloud into "
              "tiles: bde-tile)");
    PointTreeOptions none;
    none.leafSize = 0;
    EXPECT_THROW(buildPointTree(one, 1, none), UsageError);
}

TEST(TreeLimits, NodeFieldsBeyondThirtyBitsAndReferencesBeyondThirtyTwoAreInputErrors) {
    EXPECT_EQ(detail::nodeField(kMaxTreeNodes), kMaxTreeNodes);
    EXPECT_NE(inputErrorOf([] {
                  detail::nodeField(kMaxTreeNodes + 1);
              }).find("more than 1073741823, the most a k-d tree node addresses"),
              std::string::npos);
    EXPECT_EQ(detail::referenceOffset(0xffffffffu), 0xffffffffu);
    EXPECT_NE(inputErrorOf([] {
                  detail::referenceOffset(std::size_t(1) << 32);
              }).find("more than 4294967295 surfel references"),
              std::string::npos);
}

}  // namespace
}  // namespace bde::kdtree

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ray-casting k-d tree over surfels: surface-area-heuristic splits (Physically Based
// Rendering's KdTreeAccel, as in the thesis), built from presorted edges in O(N log N)
// (Wald & Havran 2006), stored as flat 8-byte nodes; closest-hit and any-hit traversal,
// front to back over a fixed stack.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "bde/core/progress.h"
#include "bde/geometry/surfels.h"
#include "bde/kdtree/kd_node.h"

namespace bde::kdtree {

/// The deepest tree the builder makes and the traversal's stack holds.
constexpr int kMaxTreeDepth = 60;

/// Build parameters, with pbrt's defaults but for the leaf size (the scene's kd_nodes).
struct SahOptions {
    float intersectCost = 80.0f;  ///< cost of one ray-surfel test
    float traversalCost = 1.0f;   ///< cost of one interior-node step
    float emptyBonus = 0.5f;      ///< cost discount for a split with an empty side
    std::uint32_t maxLeaf = 10;   ///< make a leaf at or below this many surfels
    int maxDepth = -1;            ///< -1: round(8 + 1.3 log2 N); at most 60
    int badRefines = 3;           ///< splits that raise the cost allowed on one path
};

/// Statistics of a built tree, for bde-kdbuild's report.
struct SahStatistics {
    std::size_t nodes = 0, leaves = 0, emptyLeaves = 0, largestLeaf = 0;
    std::size_t depth = 0;  ///< levels below the root (a lone leaf: 0), as SahOptions::maxDepth
    double meanLeaf = 0;    ///< mean surfels per non-empty leaf
    double sahCost = 0;     ///< expected cost of a random ray that hits the root box
    double bytesPerSurfel = 0;
};

struct SurfelTree {
    std::vector<KdNode> nodes;           ///< node 0 is the root
    std::vector<std::uint32_t> indices;  ///< surfel indices of the leaves (straddlers repeat)
    Eigen::AlignedBox3f bounds;          ///< of all surfels
    SahOptions options;                  ///< as built (maxDepth resolved)
    SurfelShape shape = SurfelShape::Disc;
    /// The surfels copied into leaf order, kLeafRecord floats per entry of `indices`
    /// (centre xyz, radius^2, normal xyz, surfel index as bits), so that a leaf's tests
    /// read contiguous memory. Made by buildSurfelTree and attachSurfels; not saved.
    std::vector<float> leafSurfels;
    static constexpr std::size_t kLeafRecord = 8;
};

/// Fills tree.leafSurfels from the surfels the tree indexes (after loading a tree file).
void attachSurfels(SurfelTree& tree, const SurfelView& surfels);

/// Builds the tree over every surfel of `surfels` (a surfel with a non-finite centre is
/// left out), reporting how far it is to `progress`. Throws UsageError for options out
/// of range.
SurfelTree buildSurfelTree(const SurfelView& surfels, const SahOptions& options = {},
                           const Progress& progress = {});

/// Computes the statistics of a tree.
SahStatistics statistics(const SurfelTree& tree, std::size_t surfelCount);

/// The closest hit with t in (tMin, tMax), skipping surfel `ignore` (the one a secondary
/// ray leaves from; pass UINT32_MAX for none). Needs tree.leafSurfels (see attachSurfels).
std::optional<Hit> closestHit(const SurfelTree& tree, const Ray& ray, float tMin, float tMax,
                              std::uint32_t ignore = UINT32_MAX);

/// True if any surfel but `ignore` is hit with t in (tMin, tMax): the shadow-ray test,
/// which stops at the first hit.
bool anyHit(const SurfelTree& tree, const Ray& ray, float tMin, float tMax,
            std::uint32_t ignore = UINT32_MAX);

/// The same answers by testing every surfel (but those with a non-finite centre or
/// radius, which the trees leave out): the reference for tests and benchmarks.
std::optional<Hit> closestHitBruteForce(const SurfelView& surfels, const Ray& ray, float tMin,
                                        float tMax, std::uint32_t ignore = UINT32_MAX);

}  // namespace bde::kdtree

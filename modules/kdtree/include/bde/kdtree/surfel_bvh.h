// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The 4-wide bounding volume hierarchy over surfels, beside the thesis's k-d tree: every
// surfel is listed in exactly one leaf, so the overlapping discs of a closed scan are not
// copied into every leaf they straddle (the k-d tree's cost on such scenes). Built by a
// binned surface-area heuristic over the surfels' box centres (Wald, "On fast
// construction of SAH-based bounding volume hierarchies", 2007), in place, with the top
// levels run as OpenMP tasks; the binary tree is then collapsed into nodes of four
// children whose boxes a ray tests together (Dammertz et al., "Shallow bounding volume
// hierarchies for fast SIMD ray tracing of incoherent rays", 2008). The same surfels
// give the same hierarchy on any thread count.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "bde/core/progress.h"
#include "bde/geometry/surfels.h"

namespace bde::kdtree {

/// Build parameters. The costs are relative: one surfel test against one visit of a
/// four-wide node (four box tests and the ordering of the boxes met). Surfels are tested
/// four at a time, so a visit costs about as much as eight disc tests, and leaves of up
/// to 16 surfels pay: measured on a closed sphere of 33k overlapping discs, 1.33 Mrays/s
/// with (4, 8 surfels), 1.55 with these.
struct BvhOptions {
    float intersectCost = 1.0f;  ///< cost of one ray-surfel test
    float traversalCost = 8.0f;  ///< cost of one node visit
    std::uint32_t maxLeaf = 16;  ///< no leaf holds more surfels (unless they cannot be split)
};

/// A node of four children, their boxes stored axis by axis so that one ray is tested
/// against all four at once. A child is a node (count 0) or a leaf of `count` surfels
/// whose records start at group `child` of SurfelBvh::records; an unused child has an
/// empty box.
struct alignas(64) BvhNode {
    float lower[3][4], upper[3][4];  ///< [axis][child]
    std::uint32_t child[4];
    std::uint32_t count[4];
};
static_assert(sizeof(BvhNode) == 128, "a BvhNode must fill two cache lines exactly");

/// Statistics of a built hierarchy, for bde-kdbuild's and bde-bench's reports.
struct BvhStatistics {
    std::size_t nodes = 0, leaves = 0, largestLeaf = 0, depth = 0;
    double meanLeaf = 0;  ///< mean surfels per leaf
    double sahCost = 0;   ///< expected cost of a random ray that hits the root box
    double bytesPerSurfel = 0;
};

struct SurfelBvh {
    std::vector<BvhNode> nodes;          ///< node 0 is the root (none: no surfels)
    std::vector<std::uint32_t> indices;  ///< surfel of each leaf position (each once)
    Eigen::AlignedBox3f bounds;          ///< of all surfels
    BvhOptions options;
    SurfelShape shape = SurfelShape::Disc;
    /// The surfels in leaf order, in groups of kGroup that a ray tests together. A group
    /// stores its surfels field by field, kGroup floats each: centre x, y and z, radius^2,
    /// normal x, y and z, surfel index as bits. Each leaf starts a group; the lanes past a
    /// leaf's end have a NaN centre, which no ray hits.
    std::vector<float> records;
    static constexpr std::uint32_t kGroup = 4;
    static constexpr std::size_t kGroupFloats = 8 * kGroup;
};

/// Builds the hierarchy over every surfel of `surfels` (a surfel with a non-finite centre
/// or radius is left out), reporting how far it is to `progress`. Throws UsageError for
/// options out of range.
SurfelBvh buildSurfelBvh(const SurfelView& surfels, const BvhOptions& options = {},
                         const Progress& progress = {});

/// Computes the statistics of a hierarchy.
BvhStatistics statistics(const SurfelBvh& bvh);

/// The closest hit with t in (tMin, tMax), skipping surfel `ignore` (UINT32_MAX: none):
/// the same t as closestHitBruteForce.
std::optional<Hit> closestHit(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax,
                              std::uint32_t ignore = UINT32_MAX);

/// True if any surfel but `ignore` is hit with t in (tMin, tMax), stopping at the first.
bool anyHit(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax,
            std::uint32_t ignore = UINT32_MAX);

}  // namespace bde::kdtree

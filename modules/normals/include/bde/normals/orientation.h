// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Giving normals a consistent sign: towards a viewpoint (PCL's flipNormalTowardsViewpoint),
// or by propagation over a minimum spanning tree of the k-NN graph with weights
// 1 - |n_i . n_j| (Hoppe et al., "Surface reconstruction from unorganized points", 1992),
// seeded to face outwards.

#include <cstddef>

#include <Eigen/Core>

#include "bde/core/progress.h"

namespace bde::kdtree {
struct PointTree;
}

namespace bde::normals {

/// Flips each normal so that it faces `viewpoint`: n . (viewpoint - p) >= 0.
void orientTowardsViewpoint(const float* xyz, std::size_t n, float* normals,
                            const Eigen::Vector3f& viewpoint);

struct MstOptions {
    std::size_t k = 10;  ///< neighbours per point in the graph
    /// A point tree over the same xyz (the one the normals were estimated with, say) to
    /// find the graph's neighbours in, instead of building one; not owned. Used when every
    /// point it indexes has a normal (the usual case); otherwise a tree is built over the
    /// points that have one, as without it.
    const kdtree::PointTree* tree = nullptr;
    Progress progress = {};  ///< how far the graph and the walk are (bde/core/progress.h)
};

/// Consistent orientation: Prim's algorithm over the symmetrised k-NN graph; each point
/// takes its sign from the point it is reached from. Every connected part is seeded at its
/// point farthest from the cloud's centroid, whose normal is turned away from the
/// centroid (outwards on closed surfaces). NaN normals are left alone. Returns the number
/// of connected parts.
std::size_t orientByMinimumSpanningTree(const float* xyz, std::size_t n, float* normals,
                                        const MstOptions& options = {});

}  // namespace bde::normals

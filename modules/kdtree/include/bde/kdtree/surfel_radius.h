// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfel radii from the spacing of neighbours ("surfel_radius=auto"): large enough that
// the discs of a sampled surface overlap and close it, small enough not to blur detail.

#include <cstddef>
#include <vector>

#include "bde/core/progress.h"

namespace bde::kdtree {

struct RadiusOptions {
    std::size_t neighbours = 6;  ///< the k-th nearest neighbour sets the local spacing
    float scale = 0.6f;          ///< radius = scale x distance to that neighbour
    Progress progress = {};      ///< how many points are done (bde/core/progress.h)
};

/// One radius per point: scale x the distance to its k-th nearest other point. On a square
/// grid of spacing h the 6th neighbour is at h sqrt(2), giving 0.85 h, above the h / sqrt(2)
/// that closes the surface. A cloud of k or fewer finite points, where no point has k
/// neighbours, gets radius 1 everywhere. Non-finite points get NaN. The distances are
/// farthestOfKNearest's (bde/kdtree/point_tree.h); OpenMP parallel.
std::vector<float> estimateSurfelRadii(const float* xyz, std::size_t n,
                                       const RadiusOptions& options = {});

}  // namespace bde::kdtree

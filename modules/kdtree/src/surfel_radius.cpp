// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/kdtree/surfel_radius.h"

#include <cmath>

#include "bde/kdtree/point_tree.h"

namespace bde::kdtree {

std::vector<float> estimateSurfelRadii(const float* xyz, std::size_t n,
                                       const RadiusOptions& options) {
    const PointTree tree = buildPointTree(xyz, n);
    const std::size_t k = options.neighbours + 1;  // the point finds itself first
    std::vector<float> radii = farthestOfKNearest(tree, xyz, n, k, options.progress);
    // Fewer than k points in all: none has k neighbours, and any size will do.
    const bool lone = tree.size() < k;
    for (float& r : radii)
        if (!std::isnan(r)) r = lone ? 1.0f : options.scale * std::sqrt(r);
    return radii;
}

}  // namespace bde::kdtree

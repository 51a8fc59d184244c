// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Neighbour distances over a whole cloud, from the point tree's k-NN search: the spacing
// of a cloud, and each point's reach to its k nearest (surfel radii, bde-tile's halos).
#include <algorithm>
#include <cmath>
#include <limits>

#include "bde/kdtree/point_tree.h"

namespace bde::kdtree {

float medianNeighbourDistance(const PointTree& tree, const float* xyz, std::size_t n,
                              std::size_t step) {
    std::vector<float> nearest;
    for (std::size_t i = 0; i < n && tree.size() >= 2; i += std::max<std::size_t>(1, step)) {
        std::uint32_t idx[2];
        float d2[2];
        // The first neighbour of an indexed point is itself (or a duplicate, at 0).
        if (knnSearch(tree, xyz + 3 * i, 2, idx, d2) == 2) nearest.push_back(std::sqrt(d2[1]));
    }
    if (nearest.empty()) return 0;
    std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(nearest.size() / 2),
                     nearest.end());
    return nearest[nearest.size() / 2];
}

std::vector<float> farthestOfKNearest(const PointTree& tree, const float* xyz, std::size_t n,
                                      std::size_t k, const Progress& progress) {
    std::vector<float> d2(n, std::numeric_limits<float>::quiet_NaN());
    if (k == 0) return std::vector<float>(n, 0.0f);
    const long count = static_cast<long>(n);
    constexpr long kChunk = 4096;
    ProgressMeter meter(progress, n);
#pragma omp parallel
    {
        std::vector<std::uint32_t> idx(k);
        std::vector<float> d(k);
#pragma omp for schedule(dynamic, kChunk)
        for (long i = 0; i < count; ++i) {
            if (i % kChunk == kChunk - 1) meter.add(kChunk);
            if (meter.stopped()) continue;  // the progress threw: the rest is skipped
            const float* p = xyz + 3 * i;
            if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) continue;
            const std::size_t m = knnSearch(tree, p, k, idx.data(), d.data());
            if (m) d2[std::size_t(i)] = d[m - 1];
        }
    }
    meter.rethrowIfStopped();
    meter.finish();
    return d2;
}

}  // namespace bde::kdtree

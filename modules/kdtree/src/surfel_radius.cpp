// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/kdtree/surfel_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bde/kdtree/point_tree.h"

namespace bde::kdtree {

std::vector<float> estimateSurfelRadii(const float* xyz, std::size_t n,
                                       const RadiusOptions& options) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> radii(n, nan);
    PointTree tree = buildPointTree(xyz, n);
    const std::size_t k = options.neighbours + 1;  // the point finds itself first
    const long count = static_cast<long>(n);
    constexpr long kChunk = 4096;
    ProgressMeter meter(options.progress, n);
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
            if (knnSearch(tree, p, k, idx.data(), d.data()) == k)
                radii[i] = options.scale * std::sqrt(d[k - 1]);
            else
                radii[i] = -1.0f;  // filled with the median below
        }
    }
    meter.rethrowIfStopped();
    std::vector<float> known;
    for (float r : radii)
        if (r >= 0) known.push_back(r);
    float median = 1.0f;  // a lone point: any size will do
    if (!known.empty()) {
        std::nth_element(known.begin(), known.begin() + known.size() / 2, known.end());
        median = known[known.size() / 2];
    }
    for (float& r : radii)
        if (r < 0) r = median;
    meter.finish();
    return radii;
}

}  // namespace bde::kdtree

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench rays: closest-hit and any-hit ray casting through the SAH surfel tree,
// against brute force (small scenes) and Embree 3's oriented disc points (when built in).

#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct RaysBenchOptions {
    std::vector<std::size_t> sizes = {33028, 500000, 2000000};  ///< disc surfels per scene
    std::size_t rays = 1 << 20;                                 ///< rays per kind
    std::vector<int> threads = {1, 2};
    int repeat = 3;
};

/// For each scene size, traces primary camera rays and cosine-distributed bounce rays
/// (from surfel centres about their normals) with every tracer, interleaved; reports
/// times, rays per second and how often the tracers agree on the surfel hit.
std::vector<Result> runRaysBench(const RaysBenchOptions& options);

}  // namespace bde::bench

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench rays: closest-hit and any-hit ray casting through the SAH surfel tree,
// against brute force (small scenes) and Embree 3's oriented disc points (when built in).

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct RaysBenchOptions {
    std::vector<std::size_t> sizes = {33028, 500000, 2000000};  ///< disc surfels per scene
    std::size_t rays = 1 << 20;                                 ///< rays per kind
    std::vector<int> threads = {1, 2};
    int repeat = 3;
    /// Also the closed scenes (the demo room; a sphere shell and a box room at each size),
    /// whose renderer's paths are traced by BDE and by Embree.
    bool closed = true;
    std::string scenes, data;  ///< BDE's scenes/ and data/ folders, for the demo room
};

/// For each scene size, traces primary camera rays and cosine-distributed bounce rays
/// (from surfel centres about their normals) with every tracer, interleaved; reports
/// times, rays per second and how often the tracers agree on the surfel hit. Then the
/// renderer's Monte Carlo paths in the open height field (500k surfels and up) and in the
/// closed scenes, traced by BDE's tree and by Embree.
std::vector<Result> runRaysBench(const RaysBenchOptions& options);

}  // namespace bde::bench

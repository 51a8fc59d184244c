// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench render: the thesis's Table 6.1 re-run: the Stanford bunny at 148 to 33,028
// surfels, 640 x 360, hard shadows from one point light, with and without the k-d tree.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct RenderBenchOptions {
    std::string bunny;  ///< path of bun_zipper.ply
    std::vector<std::size_t> sizes = {148, 548, 2116, 8324, 33028};
    int repeat = 3;
    int threads = 0;         ///< 0: all cores
    bool bruteForce = true;  ///< also without the tree (slow at the largest sizes)
    /// Also the thesis's Figure 9.9: Monte Carlo time against paths per pixel (33,028
    /// surfels under a uniform sky, 640 x 360, depth 3), and the throughput of a
    /// 500,000-surfel Monte Carlo render.
    bool curve = false;
};

std::vector<Result> runRenderBench(const RenderBenchOptions& options);

}  // namespace bde::bench

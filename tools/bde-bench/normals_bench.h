// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench normals: estimateNormals against PCL's NormalEstimationOMP, and the time of
// the minimum-spanning-tree orientation.

#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct NormalsBenchOptions {
    std::size_t points = 1000000;
    std::size_t k = 16;
    int repeat = 3;
    std::vector<int> threads = {1, 2};
};

std::vector<Result> runNormalsBench(const NormalsBenchOptions& options);

}  // namespace bde::bench

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench normals: estimateNormals against PCL's NormalEstimationOMP in process,
// bde-normals against pcl_normal_estimation as whole processes, and the time of the
// minimum-spanning-tree orientation; on a random-order cloud and on real scans in scan
// order.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct NormalsBenchOptions {
    std::size_t points = 1000000;
    std::size_t k = 16;
    int repeat = 3;
    std::vector<int> threads = {1, 2};
    /// The clouds (bench_clouds.h): random order, and real scans in their scan order.
    std::vector<std::string> clouds = {"random", "scan_bunny", "scan_table"};
    bool tools = true;     ///< also the whole-process cases
    std::string dataDir;   ///< where the scans are (the repository's data/)
    std::string toolsDir;  ///< where bde-normals is
};

std::vector<Result> runNormalsBench(const NormalsBenchOptions& options);

}  // namespace bde::bench

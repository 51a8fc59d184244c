// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench knn: the point tree against FLANN, nanoflann and PCL's KdTreeFLANN.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct KnnBenchOptions {
    std::size_t points = 1000000;  ///< cloud size; every point is also a query
    std::size_t k = 16;
    int repeat = 3;  ///< runs per library (medians reported)
    std::vector<int> threads = {1, 2};
    /// The clouds (bench_clouds.h): random order, and real scans in their scan order.
    std::vector<std::string> clouds = {"random", "scan_bunny", "scan_table"};
    std::string dataDir;  ///< where the scans are (the repository's data/)
};

/// On each cloud, builds each library's tree and queries every point in the cloud's
/// order (random, or the scan's), interleaved;
/// reports build time and query time per thread count, and checks that all libraries
/// return the same distances.
std::vector<Result> runKnnBench(const KnnBenchOptions& options);

/// bde::pcl::Search against pcl::search::KdTree inside PCL's Euclidean clustering and
/// normal estimation (pcl_search_bench.cpp), on the same cloud.
std::vector<Result> runPclSearchBench(const KnnBenchOptions& options);

}  // namespace bde::bench

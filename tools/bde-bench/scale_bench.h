// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench scale: the stages at growing cloud sizes, each a separate process timed and
// measured (peak resident memory): bde-convert (streamed: PCD to PLY and back against
// pcl_converter, to XYZ text, to LAS in two passes) and bde-info, and bde-normals
// on the whole cloud against the tile pipeline (bde-tile split, one bde-normals job per
// tile through GNU parallel, bde-tile merge), whose output must equal the whole run's.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct ScaleBenchOptions {
    std::vector<std::size_t> sizes = {1000000, 10000000};  ///< points per generated cloud
    int jobs = 0;                                          ///< parallel tile jobs (0: the cores)
    bool tiles = true;     ///< the tile pipeline too (the slowest cases)
    std::string workDir;   ///< where the files go (default: a temporary folder)
    std::string toolsDir;  ///< where the bde tools are
};

/// For each size: a wavy surface (positions only, in scan order: rows of y) written as
/// binary PCD; then the cases above, one run each (the sizes make repeats costly).
std::vector<Result> runScaleBench(const ScaleBenchOptions& options);

}  // namespace bde::bench

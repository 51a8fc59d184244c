// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench convert: bde-convert against PCL's pcl_converter on the same files.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct ConvertBenchOptions {
    std::size_t points = 1000000;  ///< points in the generated cloud
    int repeat = 3;                ///< runs per tool and case (the median is reported)
    std::string workDir;           ///< where the files go (default: a temporary folder)
    std::string toolsDir;          ///< where bde-convert is
};

/// Generates a cloud (positions and normals on a wavy surface) as ASCII PLY, then times
/// ASCII PLY -> binary PCD and binary PCD -> ASCII PLY with both tools, interleaved.
std::vector<Result> runConvertBench(const ConvertBenchOptions& options);

}  // namespace bde::bench

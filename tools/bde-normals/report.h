// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What bde-normals says after a run: the summary line, a warning when most normals are
// NaN, and the comparisons of --compare (a reference cloud) and --compare-pcl (PCL's
// NormalEstimationOMP, run here).

#include <string>

#include "bde/core/point_cloud.h"
#include "bde/normals/normal_estimation.h"

#include "options.h"

namespace bde::tool::normals {

/// What the estimation and orientation did, for the summary.
struct RunSummary {
    std::size_t failed = 0;  ///< normals left NaN
    double estimateSeconds = 0;
    std::string orientation;  ///< how they were oriented, in words
    double orientSeconds = 0;
};

/// The reference cloud of --compare, read (and checked) before any work is done.
PointCloud readReference(const std::string& path);

/// Prints the summary, the warnings and the comparisons to stderr.
void printReport(const Options& o, const bde::normals::NormalOptions& options,
                 const PointCloud& cloud, const PointCloud& reference, const RunSummary& run);

}  // namespace bde::tool::normals

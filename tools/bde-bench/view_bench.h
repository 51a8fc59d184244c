// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench view: bde-view's time from process start to a written screenshot and to its
// window's first frame, against pcl_viewer's first frame on the same binary PCD, and the
// memory bde-view needs per point beyond the cloud itself. Needs an X display
// (xvfb-run -a).

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct ViewBenchOptions {
    std::vector<std::size_t> sizes = {1000000, 10000000};
    int repeat = 3;
    std::string toolsDir;
    bool peer = true;  ///< also time pcl_viewer (when installed)
};

std::vector<Result> runViewBench(const ViewBenchOptions& options);

}  // namespace bde::bench

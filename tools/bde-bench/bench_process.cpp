// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bench_process.h"

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>

#include "bde/core/error.h"
#include "bde/core/timing.h"

namespace bde::bench {

WorkDir::WorkDir(const std::string& given) : path_(given), owned_(given.empty()) {
    if (!owned_) return;
    std::string pattern = (std::filesystem::temp_directory_path() / "bde-bench-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw InternalError("mkdtemp failed");
    path_ = pattern;
}

WorkDir::~WorkDir() {
    std::error_code ignored;
    if (owned_) std::filesystem::remove_all(path_, ignored);
}

double timeCommand(const std::string& command) {
    const auto start = Clock::now();
    const int status = std::system((command + " >/dev/null 2>&1").c_str());
    const double seconds = secondsSince(start);
    if (status != 0) throw InternalError("benchmark command failed: " + command);
    return seconds;
}

bool haveTool(const std::string& tool) {
    return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace bde::bench

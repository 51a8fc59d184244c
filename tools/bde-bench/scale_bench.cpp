// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "scale_bench.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "bench_clouds.h"
#include "bench_process.h"

namespace bde::bench {
namespace {

// One process's wall time and peak resident memory (of it and the children it waited for).
struct Run {
    double seconds = 0;
    double peakMb = 0;
};

// Through GNU time: a process started from bde-bench itself would report bde-bench's own
// high-water mark (Linux keeps it across exec), one started by `time` its own.
Run measure(const std::string& command, const std::string& dir) {
    const std::string report = dir + "/time.txt";
    const std::string quoted = "'" + command + " >/dev/null 2>&1'";
    const auto start = Clock::now();
    if (std::system(("/usr/bin/time -f %M -o " + report + " /bin/sh -c " + quoted).c_str()) != 0)
        throw InternalError("benchmark command failed: " + command);
    const double seconds = secondsSince(start);
    std::ifstream in(report);
    double kb = 0;
    if (!(in >> kb)) throw InternalError("no peak memory from /usr/bin/time for: " + command);
    return {seconds, kb / 1024.0};
}

// A wavy surface over [-1, 1]^2 without its normals, its points sorted into rows of y
// (256 rows) and along x in each, as a scanner's lines come.
PointCloud scanOrderedSurface(std::size_t n) {
    PointCloud wavy = wavySurface(n);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    const auto row = [&](std::size_t i) {
        return std::floor((wavy.positions[3 * i + 1] + 1) * 128);
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const float ra = row(a), rb = row(b);
        return ra < rb || (ra == rb && wavy.positions[3 * a] < wavy.positions[3 * b]);
    });
    wavy.normals.clear();
    return selectPoints(wavy, order);
}

bool sameBytes(const std::string& a, const std::string& b) {
    return std::system(("cmp -s " + a + " " + b).c_str()) == 0;
}

std::string note(std::size_t n, const Run& ours, const std::string& extra) {
    char text[200];
    std::snprintf(text, sizeof text, "%zu points, %.0f ns/point, peak %.0f MB%s", n,
                  1e9 * ours.seconds / double(n), ours.peakMb, extra.c_str());
    return text;
}

std::string millions(std::size_t n) { return std::to_string(n / 1000000) + "M"; }

// bde-convert from `in` to `out`, against pcl_converter (binary output) when `peer`.
Result convertCase(const std::string& tools, const std::string& dir, std::size_t n,
                   const std::string& in, const std::string& out, bool peer) {
    const std::string from = dir + "/" + in, to = dir + "/ours." + out;
    const Run ours = measure(tools + "/bde-convert -q " + from + " " + to, dir);
    const std::string name =
        "convert_" + in.substr(in.rfind('.') + 1) + "_to_" + out + "_" + millions(n);
    if (!peer) return {"scale", name, ours.seconds, "", 0.0, note(n, ours, "")};
    const Run theirs =
        measure("pcl_converter " + from + " " + dir + "/peer." + out + " -f binary", dir);
    char peerNote[64];
    std::snprintf(peerNote, sizeof peerNote, "; pcl_converter peak %.0f MB", theirs.peakMb);
    return {"scale", name, ours.seconds, "pcl", theirs.seconds, note(n, ours, peerNote)};
}

// The streamed conversions (LAS in two passes), then bde-info.
std::vector<Result> convertCases(const std::string& tools, const std::string& dir, std::size_t n) {
    std::vector<Result> results;
    results.push_back(convertCase(tools, dir, n, "cloud.pcd", "ply", true));
    results.push_back(convertCase(tools, dir, n, "ours.ply", "pcd", true));
    results.push_back(convertCase(tools, dir, n, "cloud.pcd", "xyz", false));
    results.push_back(convertCase(tools, dir, n, "cloud.pcd", "las", false));
    const Run info = measure(tools + "/bde-info -q " + dir + "/cloud.pcd", dir);
    results.push_back({"scale", "info_pcd_" + millions(n), info.seconds, "", 0.0,
                       note(n, info, " (spacing of the first 4M points)")});
    return results;
}

// The tile pipeline against bde-normals on the whole cloud.
Result tileCase(const std::string& tools, const std::string& dir, std::size_t n, int jobs) {
    const std::string in = dir + "/cloud.pcd", tiles = dir + "/tiles";
    std::filesystem::remove_all(tiles);
    const Run whole =
        measure(tools + "/bde-normals -q -k 16 " + in + " " + dir + "/whole.pcd", dir);
    const Run split = measure(
        tools + "/bde-tile split -q " + in + " " + tiles + " --size 0.5 --knn 16 --to pcd", dir);
    const Run normals =
        measure("ls " + tiles + "/*.pcd | parallel -j " + std::to_string(jobs) +
                    " --halt now,fail=1 " + tools + "/bde-normals -q -k 16 --threads 1 {} {}",
                dir);
    const Run merge =
        measure(tools + "/bde-tile merge -q " + tiles + " " + dir + "/merged.pcd", dir);
    const Run tiled{split.seconds + normals.seconds + merge.seconds,
                    std::max({split.peakMb, normals.peakMb, merge.peakMb})};
    char extra[200];
    std::snprintf(extra, sizeof extra,
                  " (split %.2f s %.0f MB, %d jobs %.2f s %.0f MB, merge %.2f s %.0f MB); "
                  "whole peak %.0f MB; %s",
                  split.seconds, split.peakMb, jobs, normals.seconds, normals.peakMb, merge.seconds,
                  merge.peakMb, whole.peakMb,
                  sameBytes(dir + "/whole.pcd", dir + "/merged.pcd") ? "identical" : "DIFFERENT");
    return {"scale",       "normals_tiled_" + millions(n), tiled.seconds, "whole",
            whole.seconds, note(n, tiled, extra)};
}

}  // namespace

std::vector<Result> runScaleBench(const ScaleBenchOptions& options) {
    for (const char* tool : {"pcl_converter", "parallel"})
        if (!haveTool(tool))
            throw UsageError(std::string(tool) + " not found; ./setup.sh installs it");
    const WorkDir work(options.workDir);
    const std::string& dir = work.path();
    const int jobs = options.jobs > 0 ? options.jobs : omp_get_num_procs();
    std::vector<Result> results;
    for (std::size_t n : options.sizes) {
        io::writeCloud(scanOrderedSurface(n), dir + "/cloud.pcd",
                       {io::Format::Pcd, io::Encoding::Binary});
        for (const Result& r : convertCases(options.toolsDir, dir, n)) results.push_back(r);
        if (options.tiles) results.push_back(tileCase(options.toolsDir, dir, n, jobs));
    }
    return results;
}

}  // namespace bde::bench

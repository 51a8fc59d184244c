// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "convert_bench.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "bench_clouds.h"
#include "bench_process.h"

namespace bde::bench {

namespace {

std::size_t fileSize(const std::string& path) {
    return static_cast<std::size_t>(std::filesystem::file_size(path));
}

}  // namespace

std::vector<Result> runConvertBench(const ConvertBenchOptions& options) {
    if (!haveTool("pcl_converter"))
        throw UsageError(
            "pcl_converter not found (Debian package pcl-tools); ./setup.sh installs it");
    const WorkDir work(options.workDir);
    const std::string& dir = work.path();
    const std::string plyIn = dir + "/cloud.ply", pcdIn = dir + "/cloud.pcd";
    {
        PointCloud cloud = wavySurface(options.points);
        io::writeCloud(cloud, plyIn, {io::Format::Ply, io::Encoding::Ascii});
        io::writeCloud(cloud, pcdIn, {io::Format::Pcd, io::Encoding::Binary});
    }
    const std::string ours = options.toolsDir + "/bde-convert";
    struct Case {
        const char* label;
        std::string oursCmd, peerCmd, input;
        bool asciiInput;
    } cases[] = {
        {"ply_ascii_to_pcd_binary", ours + " " + plyIn + " " + dir + "/o1.pcd --binary -q",
         "pcl_converter " + plyIn + " " + dir + "/p1.pcd -f binary", plyIn, true},
        {"pcd_binary_to_ply_ascii", ours + " " + pcdIn + " " + dir + "/o2.ply --ascii -q",
         "pcl_converter " + pcdIn + " " + dir + "/p2.ply -f ascii", pcdIn, false},
    };
    std::vector<Result> results;
    for (const Case& c : cases) {
        std::vector<double> tOurs, tPeer;
        for (int r = 0; r < options.repeat; ++r) {  // interleaved: drift hits both alike
            tOurs.push_back(timeCommand(c.oursCmd));
            tPeer.push_back(timeCommand(c.peerCmd));
        }
        Result res{"convert", c.label, median(tOurs), "pcl", median(tPeer), ""};
        const double mb = fileSize(c.asciiInput ? c.input : dir + "/o2.ply") / 1e6;
        char note[160];
        std::snprintf(note, sizeof note, "%zu points, %.0f MB ASCII, ours %.0f MB/s",
                      options.points, mb, mb / res.oursSeconds);
        res.note = note;
        results.push_back(res);
    }
    return results;
}

}  // namespace bde::bench

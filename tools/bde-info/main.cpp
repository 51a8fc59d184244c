// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-info: what a cloud file holds: points, fields, bounds, spacing, invalid points.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "bde/io/cloud_io.h"

#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-info";

struct Options {
    std::string input;
    std::string from;
};

// Mean distance from up to `samples` evenly spaced valid points to their nearest other
// point, by brute force (O(samples x N)): an estimate of the sampling density that needs
// no spatial index.
double meanSpacing(const bde::PointCloud& cloud, std::size_t samples, std::size_t& used) {
    std::vector<std::size_t> valid;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (!bde::isInvalidPoint(cloud, i)) valid.push_back(i);
    used = 0;
    if (valid.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t step = std::max<std::size_t>(1, valid.size() / samples);
    double sum = 0;
    for (std::size_t s = 0; s < valid.size() && used < samples; s += step, ++used) {
        const Eigen::Vector3f q = cloud.position(valid[s]);
        float best = std::numeric_limits<float>::infinity();
        for (std::size_t j : valid)
            if (j != valid[s]) best = std::min(best, (cloud.position(j) - q).squaredNorm());
        sum += std::sqrt(best);
    }
    return sum / double(used);
}

void run(const Options& o) {
    using namespace bde::io;
    ReadOptions r;
    if (!o.from.empty()) r.format = parseFormat(o.from);
    r.keepInvalid = true;  // count them, drop nothing
    ReadReport report;
    bde::PointCloud cloud = readCloud(o.input, r, &report);
    std::string fields;
    for (const auto& f : cloud.fieldNames()) fields += (fields.empty() ? "" : " ") + f;
    std::printf("file:      %s\n", o.input.c_str());
    std::printf("format:    %s %s\n", formatName(report.format).c_str(), report.encoding.c_str());
    std::printf("points:    %zu\n", cloud.size());
    if (cloud.isOrganized()) std::printf("organized: %u x %u\n", cloud.width, cloud.height);
    std::printf("invalid:   %zu (NaN or Inf coordinates)\n", report.invalidKept);
    std::printf("fields:    %s\n", fields.c_str());
    if (!cloud.objects.empty()) {
        std::printf("objects:   %zu\n", cloud.objects.size());
        for (const auto& obj : cloud.objects) std::printf("  - %s\n", obj.name.c_str());
    }
    auto box = cloud.bounds();
    if (!box.isEmpty()) {
        std::printf("bounds:    [%g %g %g] .. [%g %g %g]\n", box.min().x(), box.min().y(),
                    box.min().z(), box.max().x(), box.max().y(), box.max().z());
        std::printf("extent:    %g %g %g\n", box.sizes().x(), box.sizes().y(), box.sizes().z());
    }
    std::size_t used = 0;
    double spacing = meanSpacing(cloud, 256, used);
    if (used > 0)
        std::printf("spacing:   %g (mean nearest-neighbour distance of %zu samples)\n", spacing,
                    used);
    const auto& v = cloud.viewpoint;
    if (!v.isDefault())
        std::printf("viewpoint: %g %g %g, orientation %g %g %g %g (w x y z)\n", v.position.x(),
                    v.position.y(), v.position.z(), v.orientation.w(), v.orientation.x(),
                    v.orientation.y(), v.orientation.z());
    for (const auto& n : report.notes) std::printf("note:      %s\n", n.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Describe a point cloud file: points, fields, bounds, spacing.", kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    app.add_option("FILE", o.input, "cloud file, or - for stdin")->required();
    app.add_option("--from", o.from, "input format (default: sniffed)")
        ->check(CLI::IsMember({"bde", "pcd", "ply", "xyz"}));
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bench_clouds.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

namespace bde::bench {

PointCloud wavySurface(std::size_t n) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    PointCloud c;
    c.positions.resize(3 * n);
    c.normals.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        float x = u(rng), y = u(rng);
        float z = 0.1f * std::sin(3 * x) * std::cos(2 * y);
        Eigen::Vector3f g(-0.3f * std::cos(3 * x) * std::cos(2 * y),
                          0.2f * std::sin(3 * x) * std::sin(2 * y), 1.0f);
        g.normalize();
        for (int k = 0; k < 3; ++k) c.normals[3 * i + k] = g[k];
        c.positions[3 * i] = x;
        c.positions[3 * i + 1] = y;
        c.positions[3 * i + 2] = z;
    }
    c.width = static_cast<std::uint32_t>(n);
    return c;
}

PointCloud tiledScan(const std::string& path, std::size_t minPoints) {
    const PointCloud scan = io::readCloud(path);  // invalid points dropped
    if (scan.size() == 0) throw InputError(ErrorLocation{path, -1, -1, ""}, "no valid points");
    const Eigen::Vector3f extent = 1.05f * scan.bounds().sizes();
    const std::size_t copies = (std::max(minPoints, scan.size()) + scan.size() - 1) / scan.size();
    const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(double(copies))));
    PointCloud tiled;
    tiled.positions.reserve(3 * copies * scan.size());
    for (std::size_t c = 0; c < copies; ++c) {
        const Eigen::Vector3f shift(float(c % side) * extent.x(), float(c / side) * extent.y(), 0);
        for (std::size_t i = 0; i < scan.size(); ++i)
            for (int a = 0; a < 3; ++a)
                tiled.positions.push_back(scan.positions[3 * i + a] + shift[a]);
    }
    tiled.width = static_cast<std::uint32_t>(tiled.size());
    return tiled;
}

const std::vector<std::string>& benchCloudNames() {
    static const std::vector<std::string> names = {"random", "scan_bunny", "scan_table"};
    return names;
}

PointCloud benchCloud(const std::string& name, std::size_t n, const std::string& dataDir) {
    if (name == "random") return wavySurface(n);
    if (name == "scan_bunny") return tiledScan(dataDir + "/bun_zipper.ply", n);
    if (name == "scan_table") return tiledScan(dataDir + "/table_scene_mug_stereo_textured.pcd", n);
    throw UsageError("no benchmark cloud called " + name);
}

}  // namespace bde::bench

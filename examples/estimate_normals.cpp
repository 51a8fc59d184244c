// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Estimates the normals of a cloud from its k nearest neighbours, orients them
// consistently (minimum spanning tree) and writes the cloud with them. One point tree
// serves both steps.
//   estimate_normals IN OUT [K]
#include <cstdio>
#include <cstdlib>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/kdtree/point_tree.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

int main(int argc, char** argv) {
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: estimate_normals IN OUT [K]\n");
        return 1;
    }
    try {
        bde::PointCloud cloud = bde::io::readCloud(argv[1]);
        const bde::kdtree::PointTree tree =
            bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
        bde::normals::NormalOptions options;
        options.k = argc == 4 ? std::strtoul(argv[3], nullptr, 10) : 16;
        options.tree = &tree;
        bde::normals::NormalResult result =
            bde::normals::estimateNormals(cloud.positions.data(), cloud.size(), options);
        bde::normals::MstOptions mst;
        mst.tree = &tree;
        const std::size_t parts = bde::normals::orientByMinimumSpanningTree(
            cloud.positions.data(), cloud.size(), result.normals.data(), mst);
        cloud.normals = std::move(result.normals);
        cloud.curvature = std::move(result.curvature);
        bde::io::writeCloud(cloud, argv[2]);
        std::printf(
            "%zu normals (%zu left NaN), oriented in %zu connected parts; queries %.3f s, "
            "fit %.3f s\n",
            cloud.size(), result.failed, parts, result.seconds.queries, result.seconds.fit);
    } catch (const bde::Error& e) {
        std::fprintf(stderr, "estimate_normals: %s\n", e.what());
        return 2;
    }
    return 0;
}

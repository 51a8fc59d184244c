// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Builds the point k-d tree of a cloud and asks it for the k nearest neighbours of the
// first point and for every point within a radius of it.
//   query_tree FILE [K [RADIUS]]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/kdtree/point_tree.h"

int main(int argc, char** argv) {
    if (argc < 2 || argc > 4) {
        std::fprintf(stderr, "usage: query_tree FILE [K [RADIUS]]\n");
        return 1;
    }
    try {
        const bde::PointCloud cloud = bde::io::readCloud(argv[1]);
        const bde::kdtree::PointTree tree =
            bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
        const std::size_t k = argc >= 3 ? std::strtoul(argv[2], nullptr, 10) : 8;
        const float* query = cloud.positions.data();  // the first point
        std::vector<std::uint32_t> indices(k);
        std::vector<float> sqDistances(k);
        const std::size_t found =
            bde::kdtree::knnSearch(tree, query, k, indices.data(), sqDistances.data());
        std::printf("%zu nearest of point 0:", found);
        for (std::size_t i = 0; i < found; ++i)
            std::printf(" %u (%g)", indices[i], std::sqrt(sqDistances[i]));
        std::printf("\n");
        // Without a radius: twice the distance to the farthest of the k.
        const float radius = argc == 4 ? std::strtof(argv[3], nullptr)
                                       : 2 * std::sqrt(found ? sqDistances[found - 1] : 0.0f);
        std::vector<bde::kdtree::Neighbor> within;
        bde::kdtree::radiusSearch(tree, query, radius, within);
        std::printf("%zu points within %g of point 0\n", within.size(), radius);
    } catch (const bde::Error& e) {
        std::fprintf(stderr, "query_tree: %s\n", e.what());
        return 2;
    }
    return 0;
}

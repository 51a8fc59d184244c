// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Points whose neighbourhoods two exact k-NN libraries may legitimately disagree on.

#include <cstdint>
#include <vector>

#include "bde/kdtree/point_tree.h"

namespace bde::test {

// Points whose k nearest neighbours are not unique (the k-th and the (k+1)-th are at the
// same distance, common in quantised scanner coordinates): there each library may pick a
// different neighbourhood, so the normals legitimately differ.
inline std::vector<bool> tiedNeighbourhoods(const std::vector<float>& xyz, std::size_t k) {
    const std::size_t n = xyz.size() / 3;
    kdtree::PointTree tree = kdtree::buildPointTree(xyz.data(), n);
    std::vector<bool> tied(n, false);
    std::vector<std::uint32_t> idx(k + 1);
    std::vector<float> d(k + 1);
    for (std::size_t i = 0; i < n; ++i)
        if (kdtree::knnSearch(tree, &xyz[3 * i], k + 1, idx.data(), d.data()) == k + 1)
            tied[i] = d[k - 1] == d[k];
    return tied;
}

/// The same for queries that need not be surface points: query i (of `queries`, xyz
/// packed) is tied when its k-th and (k+1)-th nearest points of `surface` are at the same
/// distance.
inline std::vector<bool> tiedNeighbourhoods(const std::vector<float>& queries,
                                            const std::vector<float>& surface, std::size_t k) {
    kdtree::PointTree tree = kdtree::buildPointTree(surface.data(), surface.size() / 3);
    std::vector<bool> tied(queries.size() / 3, false);
    std::vector<std::uint32_t> idx(k + 1);
    std::vector<float> d(k + 1);
    for (std::size_t i = 0; i < tied.size(); ++i)
        if (kdtree::knnSearch(tree, &queries[3 * i], k + 1, idx.data(), d.data()) == k + 1)
            tied[i] = d[k - 1] == d[k];
    return tied;
}

}  // namespace bde::test

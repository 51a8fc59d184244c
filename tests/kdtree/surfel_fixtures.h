// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfels and rays shared by the tests of both ray-casting trees (the k-d tree and the
// BVH): random discs with a fifth of them axis-aligned, random rays through them, and a
// plane tiled by overlapping discs.

#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "bde/kdtree/surfels.h"

namespace bde::kdtree::testing_surfels {

struct Surfels {
    std::vector<float> centers, normals, radii;
    SurfelView view(SurfelShape shape) const {
        SurfelView v;
        v.centers = centers.data();
        v.normals = normals.data();
        v.radii = radii.data();
        v.count = radii.size();
        v.shape = shape;
        return v;
    }
};

inline Eigen::Vector3f randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> g;
    Eigen::Vector3f v(g(rng), g(rng), g(rng));
    return v.normalized();
}

inline Surfels randomSurfels(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), r(0.01f, 0.06f);
    Surfels s;
    for (std::size_t i = 0; i < n; ++i) {
        s.centers.insert(s.centers.end(), {u(rng), u(rng), 0.3f * u(rng)});
        Eigen::Vector3f nrm = randomUnit(rng);
        if (i % 5 == 0) nrm = Eigen::Vector3f::UnitZ();  // axis-aligned: zero-width boxes
        s.normals.insert(s.normals.end(), {nrm.x(), nrm.y(), nrm.z()});
        s.radii.push_back(r(rng));
    }
    return s;
}

inline Ray randomRay(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    Eigen::Vector3f o(u(rng), u(rng), u(rng));
    Eigen::Vector3f target(u(rng) / 1.5f, u(rng) / 1.5f, 0.2f * u(rng));
    return {o, (target - o).normalized()};
}

inline void expectSameHit(const std::optional<Hit>& a, const std::optional<Hit>& b) {
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a) return;
    // The same t; the surfel may differ only when two surfels are hit at exactly that t.
    EXPECT_EQ(a->t, b->t);
}

// A z = 0 plane tiled by discs on a grid of spacing h, radius 0.75 h (> h / sqrt 2, so
// the discs cover the plane).
inline Surfels tiledPlane(int cells, float h) {
    Surfels s;
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
            s.centers.insert(s.centers.end(), {i * h, j * h, 0.0f});
            s.normals.insert(s.normals.end(), {0, 0, 1});
            s.radii.push_back(0.75f * h);
        }
    return s;
}

}  // namespace bde::kdtree::testing_surfels

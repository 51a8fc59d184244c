// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfels and rays shared by the tests of both ray-casting trees (the k-d tree and the
// BVH): random discs with a fifth of them axis-aligned, random rays through them, and a
// plane tiled by overlapping discs.

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "bde/geometry/surfels.h"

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

// Rays at random points of a tiled plane, from above or below and at grazing angles too,
// all meet it: no ray leaks through the seams between discs. `build(view)` makes the tree
// (a SurfelTree or a SurfelBvh; closestHit and anyHit are found by argument lookup).
template <typename Build>
void expectNoLeaksThroughATiledPlane(Build build) {
    const float h = 0.01f;
    Surfels s = tiledPlane(100, h);
    const auto tree = build(s.view(SurfelShape::Disc));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> inside(0.0f, 99 * h);
    for (int i = 0; i < 20000; ++i) {
        Eigen::Vector3f target(inside(rng), inside(rng), 0);
        Eigen::Vector3f dir = randomUnit(rng);
        if (std::abs(dir.z()) < 0.05f) dir.z() = std::copysign(0.05f, dir.z());
        Ray ray{target - 2.0f * dir, dir.normalized()};
        auto hit = closestHit(tree, ray, 0.0f, 100.0f);
        ASSERT_TRUE(hit.has_value()) << "leak at " << target.transpose();
        EXPECT_NEAR((ray.origin + hit->t * ray.direction).z(), 0.0f, 1e-5f);
        EXPECT_TRUE(anyHit(tree, ray, 0.0f, 100.0f));
    }
}

// A bounce ray from a surfel's centre into the upper hemisphere of a tiled plane hits
// nothing, although it starts on the surfel (t = 0) and on its overlapping neighbours'
// plane: the surfel it leaves is skipped.
template <typename Build>
void expectNoSelfHits(Build build) {
    Surfels s = tiledPlane(20, 0.01f);
    const SurfelView v = s.view(SurfelShape::Disc);
    const auto tree = build(v);
    std::mt19937 rng(1);
    for (std::uint32_t i = 0; i < v.count; i += 7) {
        Eigen::Vector3f dir = randomUnit(rng);
        dir.z() = std::abs(dir.z()) + 1e-3f;
        Ray ray{v.center(i), dir.normalized()};
        EXPECT_FALSE(closestHit(tree, ray, 1e-4f, 100.0f, i).has_value());
        EXPECT_FALSE(anyHit(tree, ray, 1e-4f, 100.0f, i));
    }
}

}  // namespace bde::kdtree::testing_surfels

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The property the surfel_bvh fuzz target checks, shared with the test that reads its
// kept inputs (tests/io/fuzz_regressions_test.cpp): the surfel BVH built over any surfels
// (the bytes as a shape byte, then centres, normals and radii: NaN, infinity, subnormals
// and values near FLT_MAX included) and traced by fixed rays must not crash, and where
// every surfel is of a scan's scale (a unit normal, centre and radius within 1e4 of the
// rays' 3 units, radius at least 1e-3) its closest and any hits must be brute force's to
// the bit. Beyond that, float's rounding decides: brute force "hits" a disc of radius 0
// through an underflowed square, or a disc 1e13 away at a t whose rounding puts it
// outside the box the traversal culls by; a tree cannot agree with such answers.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_tree.h"

namespace bde::fuzz {

/// False (and a line on stderr) when the BVH and brute force disagree.
inline bool bvhAgreesWithBruteForce(std::string_view bytes) {
    if (bytes.empty()) return true;
    using namespace bde::kdtree;
    const SurfelShape shape = bytes[0] & 1 ? SurfelShape::Sphere : SurfelShape::Disc;
    bytes.remove_prefix(1);
    constexpr std::size_t kFloats = 7;  // centre, normal, radius
    const std::size_t n = std::min<std::size_t>(bytes.size() / (4 * kFloats), 4096);
    if (n == 0) return true;
    std::vector<float> values(n * kFloats);
    std::memcpy(values.data(), bytes.data(), values.size() * 4);
    std::vector<float> centers, normals, radii;
    bool conditioned = true;
    for (std::size_t i = 0; i < n; ++i) {
        const float* v = &values[kFloats * i];
        centers.insert(centers.end(), v, v + 3);
        // Unit normals, as SurfelView requires (buildRenderScene normalises them).
        Eigen::Vector3f normal(v[3], v[4], v[5]);
        if (normal.allFinite() && normal.stableNorm() > 0) normal.stableNormalize();
        normals.insert(normals.end(), {normal.x(), normal.y(), normal.z()});
        radii.push_back(v[6]);
        const float reach = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
        const bool finite = std::isfinite(reach) && std::isfinite(v[6]);
        conditioned &= !finite || (reach <= 1e4f && v[6] <= 1e4f && v[6] >= 1e-3f &&
                                   std::abs(normal.norm() - 1) < 1e-5f);
    }
    SurfelView view;
    view.centers = centers.data();
    view.normals = normals.data();
    view.radii = radii.data();
    view.count = n;
    view.shape = shape;
    const SurfelBvh bvh = buildSurfelBvh(view);
    for (int r = 0; r < 27 && !conditioned; ++r) {  // still traced, for the sanitizers
        const Ray ray{Eigen::Vector3f(float(r % 3), 0, 0), Eigen::Vector3f(0.6f, 0.0f, 0.8f)};
        (void)closestHit(bvh, ray, 0.0f, 1e30f);
        (void)anyHit(bvh, ray, 0.0f, 1e30f);
    }
    // From the corners, edges and faces of a cube, inwards.
    for (int r = 0; r < 27 && conditioned; ++r) {
        const Eigen::Vector3f origin(float(r % 3) - 1, float(r / 3 % 3) - 1, float(r / 9) - 1);
        const Ray ray{3 * origin, (Eigen::Vector3f(0.1f, 0.2f, 0.3f) - origin).normalized()};
        const auto expected = closestHitBruteForce(view, ray, 0.0f, 1e30f);
        const auto got = closestHit(bvh, ray, 0.0f, 1e30f);
        if (got.has_value() != expected.has_value() || (got && got->t != expected->t) ||
            anyHit(bvh, ray, 0.0f, 1e30f) != expected.has_value()) {
            std::fprintf(stderr, "the BVH and brute force disagree on ray %d\n", r);
            return false;
        }
    }
    return true;
}

}  // namespace bde::fuzz

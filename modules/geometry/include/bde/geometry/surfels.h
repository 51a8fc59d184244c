// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfels as ray-tracing primitives: oriented discs (centre, normal, radius) or spheres
// (centre, radius), read through a non-owning view of flat arrays, their bounds, and the
// ray tests of the thesis's chapter 8. Discs are two-sided. The trees (bde/kdtree) and
// the renderer (bde/render) share them, so that every hit is computed by one function.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bde/core/surfel_shape.h"

namespace bde {

/// The surfels a tree indexes: views of a cloud's arrays (no copy). `radii` may be null,
/// then every surfel has `uniformRadius`; `normals` may be null for spheres.
struct SurfelView {
    const float* centers = nullptr;  ///< 3N
    const float* normals = nullptr;  ///< 3N, unit length (discs)
    const float* radii = nullptr;    ///< N, or null
    float uniformRadius = 0.0f;
    std::size_t count = 0;
    SurfelShape shape = SurfelShape::Disc;

    float radius(std::size_t i) const { return radii ? radii[i] : uniformRadius; }
    Eigen::Map<const Eigen::Vector3f> center(std::size_t i) const {
        return Eigen::Map<const Eigen::Vector3f>(centers + 3 * i);
    }
    Eigen::Map<const Eigen::Vector3f> normal(std::size_t i) const {
        return Eigen::Map<const Eigen::Vector3f>(normals + 3 * i);
    }
    /// Bounds of surfel i: a disc of radius r with unit normal n reaches
    /// r sqrt(1 - n_a^2) = r sqrt(n_b^2 + n_c^2) along axis a (computed in the second form,
    /// which does not cancel for nearly axis-aligned discs); a sphere r. Grown by four
    /// float epsilons of r and |c_a|, so that they hold every hit the ray tests accept.
    Eigen::AlignedBox3f bounds(std::size_t i) const;
};

/// A ray o + t d; d need not be unit length (t is then in units of |d|).
struct Ray {
    Eigen::Vector3f origin;
    Eigen::Vector3f direction;
};

/// The closest intersection found: parameter t along the ray and the surfel's index.
struct Hit {
    float t;
    std::uint32_t surfel;
};

/// Ray against the disc (centre c, unit normal n, squared radius r2): the t in
/// (tMin, tMax) where the ray meets the disc's plane within the radius, or -1 on a miss.
/// Either face counts. Written on plain floats because the tree's leaf loop calls it on
/// its packed records; every caller shares this one function, so all agree to the bit.
inline float discHit(const float* c, const float* n, float r2, const Ray& ray, float tMin,
                     float tMax) {
    const float* o = ray.origin.data();
    const float* d = ray.direction.data();
    const float denom = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    if (denom == 0.0f) return -1.0f;  // parallel: a disc has no thickness
    const float t = (n[0] * (c[0] - o[0]) + n[1] * (c[1] - o[1]) + n[2] * (c[2] - o[2])) / denom;
    if (!(t > tMin && t < tMax)) return -1.0f;
    const float px = o[0] + t * d[0] - c[0], py = o[1] + t * d[1] - c[1],
                pz = o[2] + t * d[2] - c[2];
    return px * px + py * py + pz * pz <= r2 ? t : -1.0f;
}

/// Ray against the sphere (centre c, squared radius r2): the nearest t in (tMin, tMax) on
/// its surface, or -1. Solves |o + t d - c|^2 = r^2 in the form that avoids cancellation
/// (Physically Based Rendering, 3rd ed., 3.2.2, with b halved).
inline float sphereHit(const float* c, float r2, const Ray& ray, float tMin, float tMax) {
    const float* o = ray.origin.data();
    const float* d = ray.direction.data();
    const float ox = o[0] - c[0], oy = o[1] - c[1], oz = o[2] - c[2];
    const float a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const float b = ox * d[0] + oy * d[1] + oz * d[2];
    const float cc = ox * ox + oy * oy + oz * oz - r2;
    const float disc = b * b - a * cc;
    if (disc < 0.0f) return -1.0f;
    const float q = -(b + std::copysign(std::sqrt(disc), b));
    float t0 = q / a, t1 = q != 0.0f ? cc / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tMin && t0 < tMax) return t0;
    if (t1 > tMin && t1 < tMax) return t1;
    return -1.0f;
}

/// Ray against disc i of a view (see discHit).
inline float intersectDisc(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                           float tMax) {
    const float r = s.radius(i);
    return discHit(s.centers + 3 * i, s.normals + 3 * i, r * r, ray, tMin, tMax);
}

/// Ray against sphere i of a view (see sphereHit).
inline float intersectSphere(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                             float tMax) {
    const float r = s.radius(i);
    return sphereHit(s.centers + 3 * i, r * r, ray, tMin, tMax);
}

/// Ray against surfel i of either shape.
inline float intersectSurfel(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                             float tMax) {
    return s.shape == SurfelShape::Disc ? intersectDisc(s, i, ray, tMin, tMax)
                                        : intersectSphere(s, i, ray, tMin, tMax);
}

}  // namespace bde

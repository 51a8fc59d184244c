// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfels as ray-tracing primitives: oriented discs (centre, normal, radius) or spheres
// (centre, radius), read through a non-owning view of flat arrays, and the ray tests of
// the thesis's chapter 8. Discs are two-sided.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bde::kdtree {

enum class SurfelShape : std::uint8_t { Disc, Sphere };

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
    /// Exact bounds of surfel i: a disc of radius r with unit normal n reaches
    /// r sqrt(1 - n_a^2) along axis a; a sphere r.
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

/// Ray against disc i: the t in (tMin, tMax) where the ray meets the disc's plane within
/// its radius, or a negative value on a miss. Either face counts.
inline float intersectDisc(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                           float tMax) {
    const Eigen::Vector3f c = s.center(i);
    const Eigen::Vector3f n = s.normal(i);
    const float denom = n.dot(ray.direction);
    if (denom == 0.0f) return -1.0f;  // parallel: a disc has no thickness
    const float t = n.dot(c - ray.origin) / denom;
    if (!(t > tMin && t < tMax)) return -1.0f;
    const float r = s.radius(i);
    return (ray.origin + t * ray.direction - c).squaredNorm() <= r * r ? t : -1.0f;
}

/// Ray against sphere i: the nearest t in (tMin, tMax) on its surface, or negative.
inline float intersectSphere(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                             float tMax) {
    // Solve |o + t d - c|^2 = r^2 in the form that avoids cancellation (pbrt's
    // "Physically Based Rendering" 3rd ed., 3.2.2, with b halved).
    const Eigen::Vector3f oc = ray.origin - s.center(i);
    const float r = s.radius(i);
    const float a = ray.direction.squaredNorm();
    const float b = oc.dot(ray.direction);
    const float c = oc.squaredNorm() - r * r;
    const float disc = b * b - a * c;
    if (disc < 0.0f) return -1.0f;
    const float q = -(b + std::copysign(std::sqrt(disc), b));
    float t0 = q / a, t1 = q != 0.0f ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tMin && t0 < tMax) return t0;
    if (t1 > tMin && t1 < tMax) return t1;
    return -1.0f;
}

/// Ray against surfel i of either shape.
inline float intersectSurfel(const SurfelView& s, std::size_t i, const Ray& ray, float tMin,
                             float tMax) {
    return s.shape == SurfelShape::Disc ? intersectDisc(s, i, ray, tMin, tMax)
                                        : intersectSphere(s, i, ray, tMin, tMax);
}

}  // namespace bde::kdtree

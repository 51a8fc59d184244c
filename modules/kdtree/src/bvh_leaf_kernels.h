// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The BVH's leaf tests: a leaf's groups of four surfels against one ray, four lanes at a
// time with SSE (every x86-64 processor has it), with the shapes' own scalar tests
// elsewhere. Private to modules/kdtree (surfel_bvh_trace.cpp).

#include <cstdint>
#include <cstring>

#include "bde/kdtree/surfel_bvh.h"

#include "bvh_shared.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bde::kdtree::detail {

// Surfel `lane` of a group against the ray, by the shape's own test (discHit or sphereHit).
template <SurfelShape kShape>
inline float laneHit(const float* group, std::uint32_t lane, const Ray& ray, float tMin,
                     float tMax) {
    constexpr std::uint32_t G = SurfelBvh::kGroup;
    const float c[3] = {group[lane], group[G + lane], group[2 * G + lane]};
    if constexpr (kShape == SurfelShape::Disc) {
        const float n[3] = {group[4 * G + lane], group[5 * G + lane], group[6 * G + lane]};
        return discHit(c, n, group[3 * G + lane], ray, tMin, tMax);
    } else {
        return sphereHit(c, group[3 * G + lane], ray, tMin, tMax);
    }
}

inline std::uint32_t laneSurfel(const float* group, std::uint32_t lane) {
    std::uint32_t s;
    std::memcpy(&s, group + 7 * SurfelBvh::kGroup + lane, 4);
    return s;
}

#if defined(__SSE2__)
inline __m128 select(__m128 mask, __m128 a, __m128 b) {  // a where mask, else b
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

// A group's four discs against the ray, with discHit's arithmetic in the same order (so
// the same t to the bit): each lane's t, and the lanes hit within (tMin, tMax).
inline __m128 discHits4(const float* group, const Ray& ray, float tMin, float tMax, __m128& t) {
    const __m128 cx = _mm_loadu_ps(group), cy = _mm_loadu_ps(group + 4),
                 cz = _mm_loadu_ps(group + 8), r2 = _mm_loadu_ps(group + 12),
                 nx = _mm_loadu_ps(group + 16), ny = _mm_loadu_ps(group + 20),
                 nz = _mm_loadu_ps(group + 24);
    const __m128 ox = _mm_set1_ps(ray.origin.x()), oy = _mm_set1_ps(ray.origin.y()),
                 oz = _mm_set1_ps(ray.origin.z());
    const __m128 dx = _mm_set1_ps(ray.direction.x()), dy = _mm_set1_ps(ray.direction.y()),
                 dz = _mm_set1_ps(ray.direction.z());
    const __m128 denom =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz));
    const __m128 num = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(nx, _mm_sub_ps(cx, ox)), _mm_mul_ps(ny, _mm_sub_ps(cy, oy))),
        _mm_mul_ps(nz, _mm_sub_ps(cz, oz)));
    t = _mm_div_ps(num, denom);
    const __m128 px = _mm_sub_ps(_mm_add_ps(ox, _mm_mul_ps(t, dx)), cx);
    const __m128 py = _mm_sub_ps(_mm_add_ps(oy, _mm_mul_ps(t, dy)), cy);
    const __m128 pz = _mm_sub_ps(_mm_add_ps(oz, _mm_mul_ps(t, dz)), cz);
    const __m128 d2 =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(px, px), _mm_mul_ps(py, py)), _mm_mul_ps(pz, pz));
    const __m128 hit = _mm_and_ps(
        _mm_cmpneq_ps(denom, _mm_setzero_ps()),
        _mm_and_ps(_mm_cmpgt_ps(t, _mm_set1_ps(tMin)), _mm_cmplt_ps(t, _mm_set1_ps(tMax))));
    return _mm_and_ps(hit, _mm_cmple_ps(d2, r2));
}

// A group's four spheres against the ray, with sphereHit's arithmetic in the same order:
// each lane's nearer root in (tMin, tMax), else its farther one, and the lanes hit.
inline __m128 sphereHits4(const float* group, const Ray& ray, float tMin, float tMax, __m128& t) {
    const float* d = ray.direction.data();
    const __m128 ox = _mm_sub_ps(_mm_set1_ps(ray.origin.x()), _mm_loadu_ps(group));
    const __m128 oy = _mm_sub_ps(_mm_set1_ps(ray.origin.y()), _mm_loadu_ps(group + 4));
    const __m128 oz = _mm_sub_ps(_mm_set1_ps(ray.origin.z()), _mm_loadu_ps(group + 8));
    const __m128 dx = _mm_set1_ps(d[0]), dy = _mm_set1_ps(d[1]), dz = _mm_set1_ps(d[2]);
    const __m128 a = _mm_set1_ps(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const __m128 b =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(ox, dx), _mm_mul_ps(oy, dy)), _mm_mul_ps(oz, dz));
    const __m128 cc = _mm_sub_ps(
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(ox, ox), _mm_mul_ps(oy, oy)), _mm_mul_ps(oz, oz)),
        _mm_loadu_ps(group + 12));
    const __m128 disc = _mm_sub_ps(_mm_mul_ps(b, b), _mm_mul_ps(a, cc));
    const __m128 sign = _mm_set1_ps(-0.0f);
    const __m128 root = _mm_or_ps(_mm_andnot_ps(sign, _mm_sqrt_ps(disc)), _mm_and_ps(sign, b));
    const __m128 q = _mm_xor_ps(_mm_add_ps(b, root), sign);  // -(b + copysign(sqrt, b))
    const __m128 t0 = _mm_div_ps(q, a);
    const __m128 t1 = select(_mm_cmpneq_ps(q, _mm_setzero_ps()), _mm_div_ps(cc, q), t0);
    const __m128 swap = _mm_cmpgt_ps(t0, t1);
    const __m128 nearer = select(swap, t1, t0), farther = select(swap, t0, t1);
    const __m128 lo = _mm_set1_ps(tMin), hi = _mm_set1_ps(tMax);
    const __m128 nearIn = _mm_and_ps(_mm_cmpgt_ps(nearer, lo), _mm_cmplt_ps(nearer, hi));
    const __m128 farIn = _mm_and_ps(_mm_cmpgt_ps(farther, lo), _mm_cmplt_ps(farther, hi));
    t = select(nearIn, nearer, farther);
    return _mm_andnot_ps(_mm_cmplt_ps(disc, _mm_setzero_ps()), _mm_or_ps(nearIn, farIn));
}

// A group's four surfels against the ray: the hit distances, infinity where a lane
// misses or holds surfel `ignore`. A padding lane's NaN centre makes its t NaN, a miss.
template <SurfelShape kShape>
inline __m128 hits4(const float* group, const Ray& ray, float tMin, float tMax,
                    std::uint32_t ignore) {
    static_assert(SurfelBvh::kGroup == 4);
    __m128 t;
    __m128 hit = kShape == SurfelShape::Disc ? discHits4(group, ray, tMin, tMax, t)
                                             : sphereHits4(group, ray, tMin, tMax, t);
    const __m128i id = _mm_loadu_si128(reinterpret_cast<const __m128i*>(group + 28));
    const __m128i same = _mm_cmpeq_epi32(id, _mm_set1_epi32(int(ignore)));
    hit = _mm_andnot_ps(_mm_castsi128_ps(same), hit);
    return select(hit, t, _mm_set1_ps(kInf));
}
#endif

// The closest hit among a leaf's `count` surfels (its groups from `group`) with t in
// (tMin, best), skipping surfel `ignore`: lowers `best` and sets `hit`; of equal
// distances the first in leaf order wins, as in brute force's order.
template <SurfelShape kShape>
inline void closestInLeaf(const float* group, std::uint32_t count, const Ray& ray, float tMin,
                          std::uint32_t ignore, float& best, std::uint32_t& hit) {
    constexpr std::uint32_t G = SurfelBvh::kGroup;
#if defined(__SSE2__)
    for (std::uint32_t k = 0; k < count; k += G, group += SurfelBvh::kGroupFloats) {
        const __m128 t = hits4<kShape>(group, ray, tMin, best, ignore);
        if (!_mm_movemask_ps(_mm_cmplt_ps(t, _mm_set1_ps(kInf)))) continue;
        // The smallest t of the four, and the first lane holding it.
        __m128 m = _mm_min_ps(t, _mm_shuffle_ps(t, t, _MM_SHUFFLE(2, 3, 0, 1)));
        m = _mm_min_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 0, 3, 2)));
        const int lane = __builtin_ctz(unsigned(_mm_movemask_ps(_mm_cmpeq_ps(t, m))));
        best = _mm_cvtss_f32(m);
        hit = laneSurfel(group, std::uint32_t(lane));
    }
#else
    for (std::uint32_t k = 0; k < count; ++k) {
        const float* g = group + SurfelBvh::kGroupFloats * (k / G);
        const float t = laneHit<kShape>(g, k % G, ray, tMin, best);
        if (t >= 0 && t < best && laneSurfel(g, k % G) != ignore)
            best = t, hit = laneSurfel(g, k % G);
    }
#endif
}

// Whether any of a leaf's surfels but `ignore` is hit with t in (tMin, tMax).
template <SurfelShape kShape>
inline bool anyInLeaf(const float* group, std::uint32_t count, const Ray& ray, float tMin,
                      float tMax, std::uint32_t ignore) {
    constexpr std::uint32_t G = SurfelBvh::kGroup;
#if defined(__SSE2__)
    for (std::uint32_t k = 0; k < count; k += G, group += SurfelBvh::kGroupFloats) {
        const __m128 t = hits4<kShape>(group, ray, tMin, tMax, ignore);
        if (_mm_movemask_ps(_mm_cmplt_ps(t, _mm_set1_ps(kInf)))) return true;
    }
#else
    for (std::uint32_t k = 0; k < count; ++k) {
        const float* g = group + SurfelBvh::kGroupFloats * (k / G);
        if (laneHit<kShape>(g, k % G, ray, tMin, tMax) >= 0 && laneSurfel(g, k % G) != ignore)
            return true;
    }
#endif
    return false;
}

}  // namespace bde::kdtree::detail

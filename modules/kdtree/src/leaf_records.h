// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The packed surfel records the k-d tree tests in its leaves: 8 floats per entry (centre xyz,
// radius^2, normal xyz, surfel index as bits), in leaf order, so that a leaf's tests read
// contiguous memory.

#include <cstdint>
#include <cstring>
#include <vector>

#include "bde/geometry/surfels.h"

namespace bde::kdtree::detail {

constexpr std::size_t kRecordFloats = 8;

/// The records of surfels indices[0..], in that order. Throws UsageError for discs
/// without normals.
std::vector<float> packRecords(const std::vector<std::uint32_t>& indices,
                               const SurfelView& surfels);

/// The ray test on one record, for one shape (chosen once per query, not per surfel).
template <SurfelShape kShape>
inline float recordHit(const float* rec, const Ray& ray, float tMin, float tMax) {
    if constexpr (kShape == SurfelShape::Disc)
        return discHit(rec, rec + 4, rec[3], ray, tMin, tMax);
    else
        return sphereHit(rec, rec[3], ray, tMin, tMax);
}

inline std::uint32_t recordSurfel(const float* rec) {
    std::uint32_t s;
    std::memcpy(&s, rec + 7, 4);
    return s;
}

/// The closest hit among records [begin, end) with t in (tMin, best), skipping surfel
/// `ignore`: lowers `best` and sets `hit` (the first record wins a tie).
template <SurfelShape kShape>
inline void closestInRecords(const float* begin, const float* end, const Ray& ray, float tMin,
                             std::uint32_t ignore, float& best, std::uint32_t& hit) {
    for (const float* rec = begin; rec != end; rec += kRecordFloats) {
        const float t = recordHit<kShape>(rec, ray, tMin, best);
        if (t >= 0 && t < best) {
            const std::uint32_t s = recordSurfel(rec);
            if (s == ignore) continue;
            best = t;
            hit = s;
        }
    }
}

/// Whether any record in [begin, end) but surfel `ignore` is hit in (tMin, tMax).
template <SurfelShape kShape>
inline bool anyInRecords(const float* begin, const float* end, const Ray& ray, float tMin,
                         float tMax, std::uint32_t ignore) {
    for (const float* rec = begin; rec != end; rec += kRecordFloats)
        if (recordHit<kShape>(rec, ray, tMin, tMax) >= 0 && recordSurfel(rec) != ignore)
            return true;
    return false;
}

}  // namespace bde::kdtree::detail

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The point tree's k best kept in SSE4.2 registers, for x86-64 processors without AVX2
// (before 2013, and many Pentium, Celeron and Atom parts since). This file alone is
// compiled with -msse4.2 (modules/kdtree/CMakeLists.txt) and runs only where the processor
// has SSE4.2 (point_tree.cpp chooses); the walk it shares is its own copy (see
// point_tree_walk.h).
#include <nmmintrin.h>

#include "point_tree_knn.h"
#include "point_tree_walk.h"

namespace bde::kdtree::detail {

namespace {

// Two keys to a register: SSE4.2's pcmpgtq compares them, SSSE3's palignr shifts them.
struct Sse42 {
    using Vec = __m128i;
    static constexpr std::size_t kKeys = 2;
    static Vec broadcast(std::uint64_t key) { return _mm_set1_epi64x(static_cast<long long>(key)); }
    static Vec greater(Vec a, Vec b) { return _mm_cmpgt_epi64(a, b); }
    static Vec select(Vec a, Vec b, Vec mask) { return _mm_blendv_epi8(a, b, mask); }
    static Vec shiftIn(Vec v, Vec previous) { return _mm_alignr_epi8(v, previous, 8); }
    static void store(std::uint64_t* keys, Vec v) {
        _mm_store_si128(reinterpret_cast<Vec*>(keys), v);
    }
};

std::size_t knnBySse42Keys(const PointTree& tree, const float query[3], std::size_t m,
                           std::uint32_t* indices, float* sqDistances) {
    return knnByKeys<VectorLanes<Sse42, 8>>(tree, query, m, indices, sqDistances);
}

}  // namespace

const KnnKernel kSse42KnnKernels[1] = {{"keys16_sse42", 16, knnBySse42Keys}};

}  // namespace bde::kdtree::detail

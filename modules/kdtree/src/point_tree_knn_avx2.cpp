// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The point tree's k best kept in AVX2 registers. This file alone is compiled with -mavx2
// (modules/kdtree/CMakeLists.txt) and runs only where the processor has AVX2
// (point_tree.cpp chooses); the walk it shares is its own copy (see point_tree_walk.h).
#include <immintrin.h>

#include "point_tree_knn.h"
#include "point_tree_walk.h"

namespace bde::kdtree::detail {

namespace {

// Sorted keys in registers of four (16 in 4). A merge is 4 x (one lane rotation, three
// blends, two compares) with no dependency between registers, against 16 x (two loads, two
// compares, two moves, one store) for scalar lanes: the 1M bunny's 16-NN takes 0.95 s with
// the scalar lanes and 0.76 s with these (one thread, interleaved runs). Keeping the lanes
// in registers and only a copy in memory for key() was 7% quicker than loading them.
// The compares are signed, which orders keys since they are below 2^63.
template <int kRegisters>
struct Avx2Lanes {
    static constexpr std::size_t kCount = 4 * kRegisters;
    __m256i lanes[kRegisters];
    alignas(32) std::uint64_t keys[kCount];  // the lanes' copy that key() reads

    Avx2Lanes() {
        for (__m256i& v : lanes) v = _mm256_set1_epi64x(static_cast<long long>(kNoNeighbour));
        for (std::uint64_t& k : keys) k = kNoNeighbour;
    }

    void take(std::uint64_t key) {
        const __m256i kv = _mm256_set1_epi64x(static_cast<long long>(key));
        // Lane i of `shifted` is lane i-1 of them all (lane 0's is the lowest key there is).
        __m256i previous = _mm256_set1_epi64x(static_cast<long long>(INT64_MIN));
        for (int r = 0; r < kRegisters; ++r) {
            const __m256i v = lanes[r];
            const __m256i rotated = _mm256_permute4x64_epi64(v, _MM_SHUFFLE(2, 1, 0, 3));
            const __m256i shifted = _mm256_blend_epi32(rotated, previous, 0x03);
            previous = rotated;
            const __m256i low = _mm256_blendv_epi8(v, kv, _mm256_cmpgt_epi64(v, kv));
            lanes[r] = _mm256_blendv_epi8(low, shifted, _mm256_cmpgt_epi64(shifted, low));
            _mm256_store_si256(reinterpret_cast<__m256i*>(keys) + r, lanes[r]);
        }
    }

    std::uint64_t key(std::size_t i) const { return keys[i]; }
};

template <int kRegisters>
std::size_t knnByAvx2Keys(const PointTree& tree, const float query[3], std::size_t m,
                          std::uint32_t* indices, float* sqDistances) {
    return knnByKeys<Avx2Lanes<kRegisters>>(tree, query, m, indices, sqDistances);
}

}  // namespace

// 32 and 64 lanes beat the insertion as well: k = 32 on the 1M bunny took 1.77 s by
// insertion and 0.96 s in 8 registers; k = 50, 2.68 s and 1.59 s in 16 (one thread,
// leaves of 32).
const KnnKernel kAvx2KnnKernels[3] = {
    {"keys16_avx2", 16, knnByAvx2Keys<4>},
    {"keys32_avx2", 32, knnByAvx2Keys<8>},
    {"keys64_avx2", 64, knnByAvx2Keys<16>},
};

}  // namespace bde::kdtree::detail

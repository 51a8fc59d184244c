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

// Four keys to a register. The 1M bunny's 16-NN takes 0.95 s with the scalar lanes and
// 0.76 s with these (one thread, interleaved runs); keeping the lanes in registers and
// only a copy in memory for key() was 7% quicker than loading them at each merge.
struct Avx2 {
    using Vec = __m256i;
    static constexpr std::size_t kKeys = 4;
    static Vec broadcast(std::uint64_t key) {
        return _mm256_set1_epi64x(static_cast<long long>(key));
    }
    static Vec greater(Vec a, Vec b) { return _mm256_cmpgt_epi64(a, b); }
    static Vec select(Vec a, Vec b, Vec mask) { return _mm256_blendv_epi8(a, b, mask); }
    static Vec shiftIn(Vec v, Vec previous) {
        // Rotate each up by one lane, then previous's last lane (now its first) into lane 0.
        const int kUp = _MM_SHUFFLE(2, 1, 0, 3);
        return _mm256_blend_epi32(_mm256_permute4x64_epi64(v, kUp),
                                  _mm256_permute4x64_epi64(previous, kUp), 0x03);
    }
    static void store(std::uint64_t* keys, Vec v) {
        _mm256_store_si256(reinterpret_cast<Vec*>(keys), v);
    }
};

template <int kRegisters>
std::size_t knnByAvx2Keys(const PointTree& tree, const float query[3], std::size_t m,
                          std::uint32_t* indices, float* sqDistances) {
    return knnByKeys<VectorLanes<Avx2, kRegisters>>(tree, query, m, indices, sqDistances);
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

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ways knnSearch keeps the k best, each exposed so that tests run every one this
// processor can, not only the one knnSearch picks.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bde/kdtree/point_tree.h"

namespace bde::kdtree::detail {

/// A k-NN search for m = min(k, tree size) >= 1 neighbours, m <= maxM; as knnSearch.
using KnnKernelFn = std::size_t (*)(const PointTree& tree, const float query[3], std::size_t m,
                                    std::uint32_t* indices, float* sqDistances);

struct KnnKernel {
    const char* name;
    std::size_t maxM;
    KnnKernelFn search;
};

/// Every kernel this build and this processor can run, in knnSearch's order of preference
/// (it takes the first whose maxM covers m): where the processor has AVX2, the keys in
/// AVX2 registers for m up to 16, 32 and 64 ("keys16_avx2", ...); where it has SSE4.2,
/// 16 keys in SSE registers ("keys16_sse42"); then "keys16" (16 keys in scalar code) and
/// "insertion" (any m).
const std::vector<KnnKernel>& knnKernels();

/// The AVX2 kernels (point_tree_knn_avx2.cpp), for processors with AVX2 only.
extern const KnnKernel kAvx2KnnKernels[3];
/// The SSE4.2 kernel (point_tree_knn_sse42.cpp), for processors with SSE4.2 only.
extern const KnnKernel kSse42KnnKernels[1];

}  // namespace bde::kdtree::detail

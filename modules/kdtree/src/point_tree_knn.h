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
/// (it takes the first whose maxM covers m): "keys_avx2" (16 keys in four AVX2 registers,
/// where the processor has AVX2), "keys" (16 keys in scalar code) and "insertion" (any m).
const std::vector<KnnKernel>& knnKernels();

/// The AVX2 kernel (point_tree_knn_avx2.cpp); call only where the processor has AVX2.
std::size_t knnByKeysAvx2(const PointTree& tree, const float query[3], std::size_t m,
                          std::uint32_t* indices, float* sqDistances);

}  // namespace bde::kdtree::detail

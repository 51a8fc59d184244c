// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the BVH's build and traversal agree on (surfel_bvh_build.cpp,
// surfel_bvh_trace.cpp). Private to modules/kdtree.

#include <limits>

namespace bde::kdtree::detail {

inline constexpr float kInf = std::numeric_limits<float>::infinity();

/// Deeper than this the SAH's splits are replaced by halving the range, so that a
/// degenerate cloud (thousands of coincident surfels) cannot make a path longer than the
/// traversal's stack: the binary depth stays below kMaxBinaryDepth + 32.
inline constexpr int kMaxBinaryDepth = 64;

}  // namespace bde::kdtree::detail

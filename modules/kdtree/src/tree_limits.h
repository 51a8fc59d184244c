// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The size limits of the trees (core/limits.h) as input errors that name them, never a
// broken internal check or a wrapped index. Private to modules/kdtree.

#include <cstddef>
#include <cstdint>
#include <string>

#include "bde/core/error.h"
#include "bde/core/limits.h"
#include "bde/kdtree/kd_node.h"

namespace bde::kdtree::detail {

static_assert(kMaxTreeNodes == KdNode::kMaxIndex);

/// Refuses (InputError) more than `most` `things` ("surfels", "points") for a `tree`.
inline void checkCount(std::size_t n, std::size_t most, const char* things, const char* tree) {
    if (n > most)
        throw InputError(std::to_string(n) + " " + things + ": " + tree + " holds at most " +
                         std::to_string(most) + " (split the cloud into tiles: bde-tile)");
}

/// `i` as a KdNode child index or leaf count; InputError beyond kMaxTreeNodes.
inline std::uint32_t nodeField(std::size_t i) {
    if (i > kMaxTreeNodes)
        throw InputError("the tree needs a node index or a leaf of more than " +
                         std::to_string(kMaxTreeNodes) +
                         ", the most a k-d tree node addresses (use a larger leaf size, or "
                         "fewer coinciding points)");
    return static_cast<std::uint32_t>(i);
}

/// `i` as the offset of a leaf's references (a surfel in several leaves is referenced by
/// each); InputError beyond 32 bits.
inline std::uint32_t referenceOffset(std::size_t i) {
    if (i > 0xffffffffu)
        throw InputError("the k-d tree needs more than " + std::to_string(0xffffffffu) +
                         " surfel references (use a larger leaf size)");
    return static_cast<std::uint32_t>(i);
}

}  // namespace bde::kdtree::detail

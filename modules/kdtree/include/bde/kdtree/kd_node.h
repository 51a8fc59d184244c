// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The 8-byte node of BDE's flat k-d trees (pbrt-v3's KdAccelNode layout): one word holds
// the split position or a leaf's offset into the index array, the other the axis (or the
// leaf flag) in 2 bits and the second child's index (or the leaf's count) in 30 bits.

#include <cstdint>
#include <cstring>

namespace bde::kdtree {

struct KdNode {
    static constexpr std::uint32_t kLeafFlag = 3;
    static constexpr std::uint32_t kMaxIndex = (1u << 30) - 1;  ///< largest child or count

    std::uint32_t word = 0;  ///< float split (interior) or index offset (leaf), as bits
    std::uint32_t bits = 0;  ///< axis or kLeafFlag | (above child or count) << 2

    /// An interior node splitting `axis` (0, 1, 2) at `split`; the child below the split is
    /// the next node, the one above is at `aboveChild`.
    static KdNode interior(int axis, float split, std::uint32_t aboveChild) {
        KdNode n;
        std::memcpy(&n.word, &split, 4);
        n.bits = static_cast<std::uint32_t>(axis) | (aboveChild << 2);
        return n;
    }
    /// A leaf holding indices [offset, offset + count) of the tree's index array.
    static KdNode leaf(std::uint32_t offset, std::uint32_t count) {
        KdNode n;
        n.word = offset;
        n.bits = kLeafFlag | (count << 2);
        return n;
    }

    bool isLeaf() const { return (bits & 3) == kLeafFlag; }
    int axis() const { return static_cast<int>(bits & 3); }
    float split() const {
        float f;
        std::memcpy(&f, &word, 4);
        return f;
    }
    std::uint32_t aboveChild() const { return bits >> 2; }
    std::uint32_t offset() const { return word; }
    std::uint32_t count() const { return bits >> 2; }
};

static_assert(sizeof(KdNode) == 8, "KdNode must stay 8 bytes: the trees are arrays of them");

}  // namespace bde::kdtree

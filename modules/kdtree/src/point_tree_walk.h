// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The point tree's search walk and its k best kept as sorted keys, shared by point_tree.cpp
// and by point_tree_knn_avx2.cpp and point_tree_knn_sse42.cpp, compiled for AVX2 and SSE4.2.
//
// Everything here is in an unnamed namespace on purpose: each translation unit gets its
// own copy, so the AVX2 unit's instructions can never be linked in place of the baseline's
// (an inline function with external linkage is one symbol, and the linker keeps either
// unit's). For the same reason this file calls only library functions that are inlined
// (std::vector::data and the like); the test Build.Avx2KernelSharesNoSymbolWithTheBaseline
// (and its SSE4.2 twin) fails if such an object defines any symbol that could be shared.

#include <cstdint>
#include <cstring>
#include <limits>

#include "bde/kdtree/point_tree.h"

namespace bde::kdtree::detail {
namespace {

// A subtree still to visit, with the per-axis offsets from the query to its cell and
// their squared sum (a lower bound on the distance to any point inside).
struct Pending {
    std::uint32_t node;
    float cellDistance;
    float offset[3];
};

// Points of a leaf scanned between two looks at the bound (see traverse).
constexpr std::uint32_t kLeafBlock = 32;

// Walks the tree front to back: `bound()` is the current pruning distance (cells beyond
// it are skipped; at 0 the walk ends; it never rises) and `visit(slot, d)` takes a point
// at squared distance d (those beyond the bound may be left out).
template <typename Bound, typename Visit>
void traverse(const PointTree& tree, const float q[3], Bound bound, Visit visit) {
    Pending stack[kMaxPointTreeDepth + 2];
    std::size_t top = 0;
    stack[top++] = {0, 0.0f, {0.0f, 0.0f, 0.0f}};
    const KdNode* nodes = tree.nodes.data();
    const float* points = tree.leafPoints.data();
    while (top > 0) {
        Pending p = stack[--top];
        // Cells at the bound are visited (a point there may tie with the k-th), except
        // at bound 0, where only coinciding points are left.
        if (const float b = bound(); p.cellDistance > b || !(b > 0)) continue;
        std::uint32_t node = p.node;
        for (;;) {
            const KdNode n = nodes[node];
            if (n.isLeaf()) {
                // Only coinciding points make a leaf larger than leafSize: a million
                // copies of one point are one leaf. It is scanned in blocks and left once
                // the bound is 0, since nothing more can be taken (ties keep the point
                // found first): k-NN there costs about k visits, not the leaf's size.
                const std::uint32_t end = n.offset() + n.count();
                for (std::uint32_t block = n.offset(); block < end; block += kLeafBlock) {
                    const std::uint32_t blockEnd =
                        end - block < kLeafBlock ? end : block + kLeafBlock;
                    // The points within the bound are gathered first, without a branch,
                    // and then visited in order: the bound only falls as they are, and
                    // the test per point no longer mispredicts (0.89 -> 0.77 s for the 1M
                    // bunny's 16-NN).
                    std::uint32_t within[kLeafBlock];
                    float distance[kLeafBlock];
                    std::uint32_t count = 0;
                    const float b = bound();
                    for (std::uint32_t s = block; s < blockEnd; ++s) {
                        const float* x = points + 3 * std::size_t(s);
                        const float dx = x[0] - q[0], dy = x[1] - q[1], dz = x[2] - q[2];
                        const float d = dx * dx + dy * dy + dz * dz;
                        within[count] = s;
                        distance[count] = d;
                        count += d <= b;
                    }
                    for (std::uint32_t c = 0; c < count; ++c) visit(within[c], distance[c]);
                    if (!(bound() > 0)) return;
                }
                break;
            }
            const int axis = n.axis();
            const float diff = q[axis] - n.split();
            const std::uint32_t nearChild = diff < 0 ? node + 1 : n.aboveChild();
            const std::uint32_t farChild = diff < 0 ? n.aboveChild() : node + 1;
            // Arya-Mount: the far cell differs from this one only along `axis`.
            const float farDistance =
                p.cellDistance - p.offset[axis] * p.offset[axis] + diff * diff;
            if (farDistance <= bound()) {
                Pending& far = stack[top++];
                far = p;
                far.node = farChild;
                far.cellDistance = farDistance;
                far.offset[axis] = diff;
            }
            node = nearChild;
        }
    }
}

// A neighbour as one 64-bit key that orders as (distance, index) does: a squared distance
// is never negative (nor -0), so its bits order as the float does; the index breaks ties.
// Keys stay below 2^63 (the sign bit of a distance is 0), so signed compares order them too.
inline std::uint64_t neighbourKey(float sqDistance, std::uint32_t index) {
    std::uint32_t bits;
    std::memcpy(&bits, &sqDistance, 4);
    return std::uint64_t(bits) << 32 | index;
}

inline float keyDistance(std::uint64_t key) {
    const auto bits = static_cast<std::uint32_t>(key >> 32);
    float d;
    std::memcpy(&d, &bits, 4);
    return d;
}

// The key of no neighbour: the lanes start with it and a point must be below it to be
// taken, so that a point at an infinite distance never is.
constexpr std::uint64_t kNoNeighbour = std::uint64_t(0x7f800000u) << 32;

// Sorted keys in kRegisters vector registers of Isa::kKeys keys each, for knnByKeys. A
// merge is, per register, a shift by one lane, two signed 64-bit compares and two
// selects, with no dependency between registers; the lanes stay in registers and only a
// copy goes to memory for key(). Isa (one per instruction set, in the unit compiled for
// it) supplies Vec and: broadcast(key); greater(a, b), a mask of a > b; select(a, b, mask),
// b where mask is set, else a; shiftIn(v, previous), lane i-1 of them all (previous's
// last lane, then v's lanes but its last); store(keys, v).
template <typename Isa, int kRegisters>
struct VectorLanes {
    using Vec = typename Isa::Vec;
    static constexpr std::size_t kCount = Isa::kKeys * kRegisters;
    Vec lanes[kRegisters];
    alignas(sizeof(Vec)) std::uint64_t keys[kCount];

    VectorLanes() {
        for (Vec& v : lanes) v = Isa::broadcast(kNoNeighbour);
        for (std::uint64_t& k : keys) k = kNoNeighbour;
    }

    void take(std::uint64_t key) {
        const Vec kv = Isa::broadcast(key);
        Vec previous = Isa::broadcast(std::uint64_t(1) << 63);  // INT64_MIN: below any key
        for (int r = 0; r < kRegisters; ++r) {
            const Vec v = lanes[r];
            const Vec shifted = Isa::shiftIn(v, previous);
            previous = v;
            const Vec low = Isa::select(v, kv, Isa::greater(v, kv));
            lanes[r] = Isa::select(low, shifted, Isa::greater(shifted, low));
            Isa::store(keys + r * Isa::kKeys, lanes[r]);
        }
    }

    std::uint64_t key(std::size_t i) const { return keys[i]; }
};

// k-NN for m <= Lanes::kCount: the k best as sorted keys (kNoNeighbour past those found)
// in `Lanes`, whose take(key) merges a key in without a branch: lane i becomes
// max(lane i-1, min(lane i, key)), which shifts the lanes above the key's place up by one
// and drops the largest. The insertion sort's loop mispredicted its exit at every point
// taken (1.03 -> 0.86 s for the 1M bunny's queries with scalar lanes).
template <typename Lanes>
std::size_t knnByKeys(const PointTree& tree, const float query[3], std::size_t m,
                      std::uint32_t* indices, float* sqDistances) {
    Lanes lanes;
    std::uint64_t worst = kNoNeighbour;
    float bound = std::numeric_limits<float>::infinity();
    const std::uint32_t* slots = tree.indices.data();
    traverse(
        tree, query, [&] { return bound; },
        [&](std::uint32_t slot, float d) {
            const std::uint64_t key = neighbourKey(d, slots[slot]);
            if (!(key < worst)) return;
            lanes.take(key);
            worst = lanes.key(m - 1);
            bound = keyDistance(worst);
        });
    std::size_t found = 0;
    for (; found < m && lanes.key(found) != kNoNeighbour; ++found) {
        indices[found] = static_cast<std::uint32_t>(lanes.key(found));
        sqDistances[found] = keyDistance(lanes.key(found));
    }
    return found;
}

}  // namespace
}  // namespace bde::kdtree::detail

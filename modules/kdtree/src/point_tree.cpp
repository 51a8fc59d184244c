// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Point k-d tree: sliding-midpoint build (Maneewongvatana & Mount, "It's okay to be
// skinny, if your friends are fat", 1999) into flat 8-byte nodes, and exact k-NN and
// radius search with incremental cell distances (Arya & Mount, "Algorithms for fast
// vector quantization", 1993) over a fixed-size stack.
#include "bde/kdtree/point_tree.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "bde/core/check.h"

namespace bde::kdtree {

namespace {

// Below this depth splits are at the midpoint of the node's box (sliding to the nearest
// point when one side would be empty); deeper, at the median, which bounds the depth on
// adversarial inputs (points clustered at exponentially shrinking scales).
constexpr std::size_t kMidpointDepth = 40;
// The query stack holds at most one entry per level.
constexpr std::size_t kMaxDepth = kMaxPointTreeDepth;

struct Builder {
    const float* xyz;
    std::vector<std::uint32_t>& indices;
    std::vector<KdNode>& nodes;
    std::uint32_t leafSize;
    std::size_t maxDepth = 0;

    float coord(std::uint32_t i, int axis) const { return xyz[3 * std::size_t(i) + axis]; }

    void build(std::size_t begin, std::size_t end, std::size_t depth) {
        maxDepth = std::max(maxDepth, depth);
        const std::size_t count = end - begin;
        // Bounds of this node's points.
        float lo[3], hi[3];
        for (int a = 0; a < 3; ++a) lo[a] = hi[a] = coord(indices[begin], a);
        for (std::size_t j = begin + 1; j < end; ++j)
            for (int a = 0; a < 3; ++a) {
                float v = coord(indices[j], a);
                lo[a] = std::min(lo[a], v);
                hi[a] = std::max(hi[a], v);
            }
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
        // A leaf when small enough, or when all points coincide (no split separates them).
        if (count <= leafSize || !(hi[axis] > lo[axis])) {
            BDE_CHECK(count <= KdNode::kMaxIndex);
            nodes.push_back(
                KdNode::leaf(static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(count)));
            return;
        }
        auto first = indices.begin() + static_cast<std::ptrdiff_t>(begin);
        auto last = indices.begin() + static_cast<std::ptrdiff_t>(end);
        auto below = [&](float s) {
            return [this, axis, s](std::uint32_t i) { return coord(i, axis) < s; };
        };
        float split;
        std::vector<std::uint32_t>::iterator mid;
        if (depth < kMidpointDepth) {
            split = 0.5f * (lo[axis] + hi[axis]);
            mid = std::partition(first, last, below(split));
            // Slide the plane to the nearest point when one side is empty; the invariant
            // is: points below the split <= split <= points above it.
            if (mid == first) {
                split = lo[axis];
                mid = std::partition(first, last,
                                     [&](std::uint32_t i) { return coord(i, axis) <= split; });
            } else if (mid == last) {
                split = hi[axis];
                mid = std::partition(first, last, below(split));
            }
        } else {
            mid = first + static_cast<std::ptrdiff_t>(count / 2);
            std::nth_element(first, mid, last, [&](std::uint32_t a, std::uint32_t b) {
                return coord(a, axis) < coord(b, axis);
            });
            split = coord(*mid, axis);
        }
        const std::size_t midIndex = begin + static_cast<std::size_t>(mid - first);
        const std::size_t self = nodes.size();
        nodes.emplace_back();  // filled in once the above child's index is known
        build(begin, midIndex, depth + 1);
        const std::size_t above = nodes.size();
        BDE_CHECK(above <= KdNode::kMaxIndex);
        build(midIndex, end, depth + 1);
        nodes[self] = KdNode::interior(axis, split, static_cast<std::uint32_t>(above));
    }
};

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
    Pending stack[kMaxDepth + 2];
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
                    const std::uint32_t blockEnd = std::min(end, block + kLeafBlock);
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

}  // namespace

PointTree buildPointTree(const float* xyz, std::size_t n, const PointTreeOptions& options) {
    BDE_CHECK(options.leafSize >= 1);
    BDE_CHECK(n <= std::numeric_limits<std::uint32_t>::max());
    PointTree tree;
    tree.indices.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = xyz + 3 * i;
        if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
            tree.indices.push_back(static_cast<std::uint32_t>(i));
            tree.bounds.extend(Eigen::Vector3f(p[0], p[1], p[2]));
        }
    }
    if (tree.indices.empty()) {
        tree.nodes.push_back(KdNode::leaf(0, 0));
        tree.depth = 1;
        return tree;
    }
    tree.nodes.reserve(2 * (tree.indices.size() / options.leafSize) + 1);
    Builder builder{xyz, tree.indices, tree.nodes, options.leafSize};
    builder.build(0, tree.indices.size(), 1);
    tree.depth = builder.maxDepth;
    BDE_CHECK(tree.depth <= kMaxDepth);
    // The points in leaf order: a leaf's scan reads contiguous memory.
    tree.leafPoints.resize(3 * tree.indices.size());
    for (std::size_t s = 0; s < tree.indices.size(); ++s)
        std::copy_n(xyz + 3 * std::size_t(tree.indices[s]), 3, tree.leafPoints.data() + 3 * s);
    return tree;
}

namespace {

// A neighbour as one 64-bit key that orders as (distance, index) does: a squared distance
// is never negative (nor -0), so its bits order as the float does; the index breaks ties.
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

// k-NN for m <= kLanes: the k best as kLanes sorted keys (UINT64_MAX past those found),
// into which a taken point is merged without a branch: lane i becomes
// max(lane i-1, min(lane i, key)), which shifts the lanes above the key's place up by one
// and drops the largest. The insertion sort's loop mispredicted its exit at every point
// taken; this costs 2 kLanes conditional moves (1.03 -> 0.86 s for the 1M bunny's queries).
template <std::size_t kLanes>
std::size_t knnByKeys(const PointTree& tree, const float query[3], std::size_t m,
                      std::uint32_t* indices, float* sqDistances) {
    std::uint64_t keys[kLanes];
    std::fill_n(keys, kLanes, UINT64_MAX);
    std::size_t found = 0;
    // Until m are found, any finite distance is taken; then what is below the m-th key.
    std::uint64_t worst = neighbourKey(std::numeric_limits<float>::infinity(), 0);
    float bound = std::numeric_limits<float>::infinity();
    const std::uint32_t* slots = tree.indices.data();
    traverse(
        tree, query, [&] { return bound; },
        [&](std::uint32_t slot, float d) {
            const std::uint64_t key = neighbourKey(d, slots[slot]);
            if (!(key < worst)) return;
            for (std::size_t i = kLanes - 1; i > 0; --i) {
                const std::uint64_t below = keys[i] < key ? keys[i] : key;
                keys[i] = keys[i - 1] > below ? keys[i - 1] : below;
            }
            keys[0] = keys[0] < key ? keys[0] : key;
            if (found < m) ++found;
            if (found == m) worst = keys[m - 1], bound = keyDistance(worst);
        });
    for (std::size_t i = 0; i < found; ++i) {
        indices[i] = static_cast<std::uint32_t>(keys[i]);
        sqDistances[i] = keyDistance(keys[i]);
    }
    return found;
}

// k-NN for any m: the k best kept in the output arrays by insertion.
std::size_t knnByInsertion(const PointTree& tree, const float query[3], std::size_t m,
                           std::uint32_t* indices, float* sqDistances) {
    std::size_t found = 0;
    float worst = std::numeric_limits<float>::infinity();
    const std::uint32_t* slots = tree.indices.data();
    traverse(
        tree, query, [&] { return worst; },
        [&](std::uint32_t slot, float d) {
            const std::uint32_t index = slots[slot];
            if (!(d < worst) && !(d == worst && found == m && index < indices[m - 1])) return;
            std::size_t pos = found < m ? found++ : m - 1;
            while (pos > 0 && (sqDistances[pos - 1] > d ||
                               (sqDistances[pos - 1] == d && indices[pos - 1] > index))) {
                sqDistances[pos] = sqDistances[pos - 1];
                indices[pos] = indices[pos - 1];
                --pos;
            }
            sqDistances[pos] = d;
            indices[pos] = index;
            if (found == m) worst = sqDistances[m - 1];
        });
    return found;
}

}  // namespace

std::size_t knnSearch(const PointTree& tree, const float query[3], std::size_t k,
                      std::uint32_t* indices, float* sqDistances) {
    const std::size_t m = std::min(k, tree.size());
    if (m == 0) return 0;
    // The result is ordered by (distance, index), and of points at the k-th distance the
    // lowest indices are taken, so that it depends on the points and their order only,
    // never on the tree's shape: a tile of a cloud (bde-tile) finds what the whole cloud
    // finds. (Only coinciding points, at distance 0, are taken in found order: they are
    // the same point to every use of them.) Both ways of keeping the k best give that
    // same answer. The keys are quicker up to 16; a 32-lane merge, for k of 24 and 32,
    // was 15-20% slower than the insertion.
    if (m <= 16) return knnByKeys<16>(tree, query, m, indices, sqDistances);
    return knnByInsertion(tree, query, m, indices, sqDistances);
}

void radiusSearch(const PointTree& tree, const float query[3], float radius,
                  std::vector<Neighbor>& out) {
    out.clear();
    if (tree.size() == 0 || !(radius > 0)) return;
    const float r2 = radius * radius;
    const std::uint32_t* slots = tree.indices.data();
    traverse(
        tree, query, [r2] { return r2; },
        [&](std::uint32_t slot, float d) {
            if (d < r2) out.push_back({slots[slot], d});
        });
    std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) {
        return a.sqDistance < b.sqDistance || (a.sqDistance == b.sqDistance && a.index < b.index);
    });
}

float medianNeighbourDistance(const PointTree& tree, const float* xyz, std::size_t n,
                              std::size_t step) {
    std::vector<float> nearest;
    for (std::size_t i = 0; i < n && tree.size() >= 2; i += std::max<std::size_t>(1, step)) {
        std::uint32_t idx[2];
        float d2[2];
        // The first neighbour of an indexed point is itself (or a duplicate, at 0).
        if (knnSearch(tree, xyz + 3 * i, 2, idx, d2) == 2) nearest.push_back(std::sqrt(d2[1]));
    }
    if (nearest.empty()) return 0;
    std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(nearest.size() / 2),
                     nearest.end());
    return nearest[nearest.size() / 2];
}

}  // namespace bde::kdtree

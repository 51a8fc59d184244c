// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// SAH k-d tree over surfels. The cost model, split candidates (the bounds of the
// primitives' boxes), termination rules and traversal follow Physically Based Rendering
// (Pharr & Humphreys, 2nd/3rd ed., section 4.4, KdTreeAccel), as the thesis's tree did.
// The build differs in one way: the edges of all three axes are sorted once and split
// into the children in order at every node (Wald & Havran, "On building fast kd-trees for
// ray tracing, and on doing that in O(N log N)", 2006), instead of sorted again per node.
#include "bde/kdtree/surfel_tree.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>

#include "bde/core/check.h"
#include "bde/core/error.h"

#include "leaf_records.h"
#include "task_pair.h"
#include "tree_limits.h"

namespace bde::kdtree {

namespace {

constexpr int kMaxDepthLimit = kMaxTreeDepth;

// An edge of a surfel's box along one axis: where its box starts or ends. Starts sort
// before ends at equal positions (pbrt's order), so that touching boxes do not overlap.
struct Edge {
    float t;
    std::uint32_t code;  // surfel << 1 | isEnd
    std::uint32_t surfel() const { return code >> 1; }
    bool isEnd() const { return code & 1; }
    bool operator<(const Edge& o) const { return t < o.t || (t == o.t && code % 2 < o.code % 2); }
};

using EdgeLists = std::array<std::vector<Edge>, 3>;

float surfaceArea(const Eigen::Vector3f& d) {
    return 2.0f * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x());
}

// The top levels of the build run in parallel: the subtree above a split is built by an
// OpenMP task into arrays of its own (with its own classification flags), then spliced in
// after the subtree below, so the layout (and so the tree) is the same for any thread
// count.
constexpr int kParallelDepth = 4;
constexpr std::size_t kParallelMinSurfels = 20000;

// Progress of a build: the root holds kBuildUnits of work, each split hands its
// children shares in proportion to their surfels, and a leaf's share is done when it is
// made (so a subtree counts in proportion to its size, as its build time does).
constexpr double kBuildUnits = 1099511627776.0;  // 2^40: a leaf's share is never below 1

struct Builder {
    const SahOptions& o;
    std::size_t surfelCount;
    std::vector<KdNode> nodes;
    std::vector<std::uint32_t> indices;
    std::vector<std::uint8_t> side;  // per surfel: 1 below the split, 2 above, 3 both
    ProgressMeter* meter = nullptr;

    // Appends a subtree built separately, moving its links and leaf offsets.
    void splice(const Builder& sub) {
        const std::size_t nodeBase = nodes.size(), indexBase = indices.size();
        detail::nodeField(nodeBase + sub.nodes.size());
        detail::referenceOffset(indexBase + sub.indices.size());
        for (const KdNode& n : sub.nodes)
            nodes.push_back(
                n.isLeaf()
                    ? KdNode::leaf(static_cast<std::uint32_t>(n.offset() + indexBase), n.count())
                    : KdNode::interior(n.axis(), n.split(),
                                       static_cast<std::uint32_t>(n.aboveChild() + nodeBase)));
        indices.insert(indices.end(), sub.indices.begin(), sub.indices.end());
    }

    void makeLeaf(const std::vector<Edge>& edges) {
        const std::size_t offset = indices.size();
        for (const Edge& e : edges)
            if (!e.isEnd()) indices.push_back(e.surfel());
        const std::size_t count = indices.size() - offset;
        nodes.push_back(KdNode::leaf(detail::referenceOffset(offset), detail::nodeField(count)));
    }

    void makeLeaf(const std::vector<Edge>& edges, double share) {
        makeLeaf(edges);
        meter->add(std::size_t(share));
    }

    void build(const Eigen::AlignedBox3f& box, EdgeLists& edges, int depth, int badRefines,
               double share) {
        const std::size_t n = edges[0].size() / 2;
        const Eigen::Vector3f d = box.sizes();
        const float totalArea = surfaceArea(d);
        // A progress that threw (kept until the region ends): the rest become leaves.
        if (n <= o.maxLeaf || depth >= o.maxDepth || !(totalArea > 0.0f) || meter->stopped()) {
            makeLeaf(edges[0], share);
            return;
        }
        // ---- choose the split: every box edge inside the node, on every axis
        const float invArea = 1.0f / totalArea;
        float bestCost = std::numeric_limits<float>::infinity();
        int bestAxis = -1;
        std::size_t bestOffset = 0;
        for (int axis = 0; axis < 3; ++axis) {
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            const float lo = box.min()[axis], hi = box.max()[axis];
            std::size_t below = 0, above = n;
            const std::vector<Edge>& list = edges[axis];
            for (std::size_t i = 0; i < list.size(); ++i) {
                if (list[i].isEnd()) --above;
                const float t = list[i].t;
                if (t > lo && t < hi) {
                    const float belowArea = 2 * (d[a1] * d[a2] + (t - lo) * (d[a1] + d[a2]));
                    const float aboveArea = 2 * (d[a1] * d[a2] + (hi - t) * (d[a1] + d[a2]));
                    const float bonus = (below == 0 || above == 0) ? o.emptyBonus : 0.0f;
                    const float cost =
                        o.traversalCost + o.intersectCost * (1 - bonus) * invArea *
                                              (belowArea * float(below) + aboveArea * float(above));
                    if (cost < bestCost) {
                        bestCost = cost;
                        bestAxis = axis;
                        bestOffset = i;
                    }
                }
                if (!list[i].isEnd()) ++below;
            }
        }
        const float oldCost = o.intersectCost * float(n);
        if (bestCost > oldCost) ++badRefines;
        if ((bestCost > 4 * oldCost && n < 16) || bestAxis < 0 || badRefines >= o.badRefines) {
            makeLeaf(edges[0], share);
            return;
        }
        // ---- classify: starts before the split go below, ends after it go above
        const std::vector<Edge>& split = edges[bestAxis];
        for (std::size_t i = 0; i < split.size(); ++i) side[split[i].surfel()] = 0;
        std::size_t belowCount = 0, aboveCount = 0;
        for (std::size_t i = 0; i < bestOffset; ++i)
            if (!split[i].isEnd()) side[split[i].surfel()] |= 1, ++belowCount;
        for (std::size_t i = bestOffset + 1; i < split.size(); ++i)
            if (split[i].isEnd()) side[split[i].surfel()] |= 2, ++aboveCount;
        const float tSplit = split[bestOffset].t;
        // ---- the children's edge lists, still sorted: a stable filter of each axis, into
        // lists of their final size (growing them cost a tenth of the build)
        EdgeLists belowEdges, aboveEdges;
        for (int axis = 0; axis < 3; ++axis) {
            belowEdges[axis].reserve(2 * belowCount);
            aboveEdges[axis].reserve(2 * aboveCount);
        }
        for (int axis = 0; axis < 3; ++axis) {
            for (const Edge& e : edges[axis]) {
                const std::uint8_t s = side[e.surfel()];
                if (s & 1) belowEdges[axis].push_back(e);
                if (s & 2) aboveEdges[axis].push_back(e);
            }
            std::vector<Edge>().swap(edges[axis]);  // the parent's lists are done
        }
        Eigen::AlignedBox3f belowBox = box, aboveBox = box;
        belowBox.max()[bestAxis] = tSplit;
        aboveBox.min()[bestAxis] = tSplit;
        const double belowShare = share * double(belowEdges[0].size()) /
                                  double(belowEdges[0].size() + aboveEdges[0].size());
        const double aboveShare = share - belowShare;
        const std::size_t self = nodes.size();
        nodes.emplace_back();
        if (depth < kParallelDepth && n >= kParallelMinSurfels && omp_in_parallel()) {
            Builder above{o, surfelCount, {}, {}, std::vector<std::uint8_t>(surfelCount, 0), meter};
            detail::bothAtOnce(
                [&] { above.build(aboveBox, aboveEdges, depth + 1, badRefines, aboveShare); },
                [&] { build(belowBox, belowEdges, depth + 1, badRefines, belowShare); });
            const std::uint32_t aboveChild = detail::nodeField(nodes.size());
            splice(above);
            nodes[self] = KdNode::interior(bestAxis, tSplit, aboveChild);
            return;
        }
        build(belowBox, belowEdges, depth + 1, badRefines, belowShare);
        const std::uint32_t aboveChild = detail::nodeField(nodes.size());
        build(aboveBox, aboveEdges, depth + 1, badRefines, aboveShare);
        nodes[self] = KdNode::interior(bestAxis, tSplit, aboveChild);
    }
};

// The part of the ray's [tMin, tMax] inside the box; false if none.
bool clipToBox(const Eigen::AlignedBox3f& box, const Ray& ray, float& tMin, float& tMax) {
    for (int a = 0; a < 3; ++a) {
        const float o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0f) {
            if (o < box.min()[a] || o > box.max()[a]) return false;
            continue;
        }
        const float inv = 1.0f / d;
        float t0 = (box.min()[a] - o) * inv, t1 = (box.max()[a] - o) * inv;
        if (t0 > t1) std::swap(t0, t1);
        tMin = std::max(tMin, t0);
        tMax = std::min(tMax, t1);
        if (tMin > tMax) return false;
    }
    return true;
}

// Front-to-back traversal (pbrt's KdTreeAccel::Intersect). `leaf(begin, end, tFar)`
// tests a leaf's surfels and returns true to stop; `tFar()` is the closest hit so far.
template <typename Leaf, typename Far>
void traverse(const SurfelTree& tree, const Ray& ray, float tMin, float tMax, Leaf leaf, Far tFar) {
    if (tree.nodes.empty() || !clipToBox(tree.bounds, ray, tMin, tMax)) return;
    // Far children still to visit, with their ray interval (pbrt's "todo" list).
    struct PendingNode {
        std::uint32_t node;
        float tMin, tMax;
    } pending[kMaxDepthLimit + 4];
    int top = 0;
    const float invDir[3] = {1.0f / ray.direction.x(), 1.0f / ray.direction.y(),
                             1.0f / ray.direction.z()};
    std::uint32_t node = 0;
    const KdNode* nodes = tree.nodes.data();
    for (;;) {
        if (tFar() < tMin) break;  // a hit before this node: nothing further can be closer
        const KdNode n = nodes[node];
        if (!n.isLeaf()) {
            const int axis = n.axis();
            const float split = n.split(), o = ray.origin[axis], d = ray.direction[axis];
            const bool belowFirst = o < split || (o == split && d <= 0);
            const std::uint32_t first = belowFirst ? node + 1 : n.aboveChild();
            const std::uint32_t second = belowFirst ? n.aboveChild() : node + 1;
            if (d == 0.0f) {  // parallel to the plane: one side only
                node = first;
                continue;
            }
            const float tPlane = (split - o) * invDir[axis];
            if (tPlane > tMax || tPlane <= 0) {
                node = first;
            } else if (tPlane < tMin) {
                node = second;
            } else {
                pending[top++] = {second, tPlane, tMax};
                node = first;
                tMax = tPlane;
            }
            continue;
        }
        if (leaf(n.offset(), n.offset() + n.count())) return;
        if (top == 0) break;
        --top;
        node = pending[top].node;
        tMin = pending[top].tMin;
        tMax = pending[top].tMax;
    }
}

}  // namespace

SurfelTree buildSurfelTree(const SurfelView& surfels, const SahOptions& options,
                           const Progress& progress) {
    if (options.maxLeaf < 1) throw UsageError("the leaf size must be at least 1");
    if (!(options.intersectCost > 0) || !(options.traversalCost > 0) ||
        !std::isfinite(options.intersectCost) || !std::isfinite(options.traversalCost))
        throw UsageError("intersection and traversal costs must be positive and finite");
    if (!(options.emptyBonus >= 0 && options.emptyBonus <= 1))
        throw UsageError("the empty bonus must be in [0, 1]");
    if (options.maxDepth > kMaxDepthLimit)
        throw UsageError("the maximum depth must be at most " + std::to_string(kMaxDepthLimit));
    if (surfels.shape == SurfelShape::Disc && surfels.count > 0 && !surfels.normals)
        throw UsageError("disc surfels need normals");
    detail::checkCount(surfels.count, kMaxSurfels, "surfels", "a k-d tree");

    SurfelTree tree;
    tree.options = options;
    const std::size_t n = surfels.count;
    if (tree.options.maxDepth < 0)
        tree.options.maxDepth =
            n == 0 ? 0 : static_cast<int>(std::lround(8 + 1.3 * std::log2(double(n))));
    tree.options.maxDepth = std::min(tree.options.maxDepth, kMaxDepthLimit);

    // ---- every surfel's box edges, sorted once per axis
    EdgeLists edges;
    for (auto& e : edges) e.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3f c = surfels.center(i);
        if (!c.allFinite() || !std::isfinite(surfels.radius(i))) continue;
        const Eigen::AlignedBox3f b = surfels.bounds(i);
        tree.bounds.extend(b);
        const std::uint32_t code = static_cast<std::uint32_t>(i) << 1;
        for (int a = 0; a < 3; ++a) {
            edges[a].push_back({b.min()[a], code});
            edges[a].push_back({b.max()[a], code | 1});
        }
    }
    // Sorting the edges takes about a quarter of the build (2M surfels, 2 cores).
    const Progress sorting = progressPart(progress, 0, 0.25);
    if (sorting) sorting(0.0);
    for (int a = 0; a < 3; ++a) {
        std::sort(edges[a].begin(), edges[a].end());
        if (sorting) sorting((a + 1) / 3.0);
    }
    if (edges[0].empty()) {
        tree.nodes.push_back(KdNode::leaf(0, 0));
        return tree;
    }
    ProgressMeter meter(progressPart(progress, 0.25, 1), std::size_t(kBuildUnits));
    Builder builder{tree.options, n, {}, {}, std::vector<std::uint8_t>(n, 0), &meter};
    std::exception_ptr failure;
    // The master thread starts the build (and so reports its progress); the team takes
    // the tasks.
#pragma omp parallel
#pragma omp master
    {
        try {
            builder.build(tree.bounds, edges, 0, 0, kBuildUnits);
        } catch (...) {
            failure = std::current_exception();
        }
    }
    if (failure) std::rethrow_exception(failure);
    meter.rethrowIfStopped();
    tree.nodes = std::move(builder.nodes);
    tree.indices = std::move(builder.indices);
    attachSurfels(tree, surfels);
    meter.finish();
    return tree;
}

void attachSurfels(SurfelTree& tree, const SurfelView& surfels) {
    static_assert(SurfelTree::kLeafRecord == detail::kRecordFloats);
    tree.leafSurfels = detail::packRecords(tree.indices, surfels);
    tree.shape = surfels.shape;
}

SahStatistics statistics(const SurfelTree& tree, std::size_t surfelCount) {
    SahStatistics s;
    s.nodes = tree.nodes.size();
    if (tree.nodes.empty()) return s;
    const float rootArea = surfaceArea(tree.bounds.sizes());
    struct Item {
        std::uint32_t node;
        Eigen::AlignedBox3f box;
        std::size_t depth;
    };
    std::vector<Item> stack = {{0, tree.bounds, 0}};  // depth in levels below the root
    std::size_t filled = 0;
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        s.depth = std::max(s.depth, it.depth);
        const KdNode& n = tree.nodes[it.node];
        const double p = rootArea > 0 ? surfaceArea(it.box.sizes()) / rootArea : 1.0;
        if (n.isLeaf()) {
            ++s.leaves;
            s.emptyLeaves += n.count() == 0;
            s.largestLeaf = std::max<std::size_t>(s.largestLeaf, n.count());
            filled += n.count();
            s.sahCost += p * tree.options.intersectCost * n.count();
            continue;
        }
        s.sahCost += p * tree.options.traversalCost;
        Eigen::AlignedBox3f below = it.box, above = it.box;
        below.max()[n.axis()] = n.split();
        above.min()[n.axis()] = n.split();
        stack.push_back({it.node + 1, below, it.depth + 1});
        stack.push_back({n.aboveChild(), above, it.depth + 1});
    }
    const std::size_t nonEmpty = s.leaves - s.emptyLeaves;
    s.meanLeaf = nonEmpty ? double(filled) / double(nonEmpty) : 0.0;
    s.bytesPerSurfel = surfelCount ? double(tree.nodes.size() * sizeof(KdNode) +
                                            tree.indices.size() * sizeof(std::uint32_t)) /
                                         double(surfelCount)
                                   : 0.0;
    return s;
}

namespace {

template <SurfelShape kShape>
std::optional<Hit> closestHitOf(const SurfelTree& tree, const Ray& ray, float tMin, float tMax,
                                std::uint32_t ignore) {
    float best = tMax;
    std::uint32_t hit = UINT32_MAX;
    const float* records = tree.leafSurfels.data();
    traverse(
        tree, ray, tMin, tMax,
        [&](std::uint32_t begin, std::uint32_t end) {
            detail::closestInRecords<kShape>(records + SurfelTree::kLeafRecord * begin,
                                             records + SurfelTree::kLeafRecord * end, ray, tMin,
                                             ignore, best, hit);
            return false;
        },
        [&] { return best; });
    if (hit == UINT32_MAX) return std::nullopt;
    return Hit{best, hit};
}

template <SurfelShape kShape>
bool anyHitOf(const SurfelTree& tree, const Ray& ray, float tMin, float tMax,
              std::uint32_t ignore) {
    bool found = false;
    const float* records = tree.leafSurfels.data();
    traverse(
        tree, ray, tMin, tMax,
        [&](std::uint32_t begin, std::uint32_t end) {
            found = detail::anyInRecords<kShape>(records + SurfelTree::kLeafRecord * begin,
                                                 records + SurfelTree::kLeafRecord * end, ray, tMin,
                                                 tMax, ignore);
            return found;
        },
        [&] { return tMax; });
    return found;
}

}  // namespace

std::optional<Hit> closestHit(const SurfelTree& tree, const Ray& ray, float tMin, float tMax,
                              std::uint32_t ignore) {
    BDE_DCHECK(tMin >= 0);
    BDE_DCHECK(tree.leafSurfels.size() == SurfelTree::kLeafRecord * tree.indices.size());
    return tree.shape == SurfelShape::Disc
               ? closestHitOf<SurfelShape::Disc>(tree, ray, tMin, tMax, ignore)
               : closestHitOf<SurfelShape::Sphere>(tree, ray, tMin, tMax, ignore);
}

bool anyHit(const SurfelTree& tree, const Ray& ray, float tMin, float tMax, std::uint32_t ignore) {
    BDE_DCHECK(tree.leafSurfels.size() == SurfelTree::kLeafRecord * tree.indices.size());
    return tree.shape == SurfelShape::Disc
               ? anyHitOf<SurfelShape::Disc>(tree, ray, tMin, tMax, ignore)
               : anyHitOf<SurfelShape::Sphere>(tree, ray, tMin, tMax, ignore);
}

std::optional<Hit> closestHitBruteForce(const SurfelView& surfels, const Ray& ray, float tMin,
                                        float tMax, std::uint32_t ignore) {
    float best = tMax;
    std::uint32_t hit = UINT32_MAX;
    for (std::size_t i = 0; i < surfels.count; ++i) {
        // Left out as both trees leave it out: a non-finite centre or radius.
        if (i == ignore || !surfels.center(i).allFinite() || !std::isfinite(surfels.radius(i)))
            continue;
        const float t = intersectSurfel(surfels, i, ray, tMin, best);
        if (t >= 0 && t < best) {
            best = t;
            hit = static_cast<std::uint32_t>(i);
        }
    }
    if (hit == UINT32_MAX) return std::nullopt;
    return Hit{best, hit};
}

}  // namespace bde::kdtree

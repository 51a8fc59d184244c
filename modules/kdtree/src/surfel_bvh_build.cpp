// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The build of the binned-SAH BVH over surfels (see surfel_bvh.h; its traversal is
// surfel_bvh_trace.cpp). It works on an array of primitive references (each surfel's box
// and index, 32 bytes, Embree's PrimRef layout) partitioned in place, so that every level
// reads memory in order; a binary node's surfels are the range of that array it covers.
#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <type_traits>

#include "bde/core/check.h"
#include "bde/core/error.h"
#include "bde/core/huge_pages.h"
#include "bde/kdtree/surfel_bvh.h"

#include "bvh_shared.h"
#include "task_pair.h"
#include "tree_limits.h"

namespace bde::kdtree {

namespace {

using detail::kInf;
using detail::kMaxBinaryDepth;

// Four floats in one SSE register on x86-64 (GCC's and Clang's vector extension, so
// the same code builds elsewhere); lane 3 is unused.
using Vec4 = float __attribute__((vector_size(16)));
inline Vec4 vmin(Vec4 a, Vec4 b) { return a < b ? a : b; }
inline Vec4 vmax(Vec4 a, Vec4 b) { return a > b ? a : b; }
inline Vec4 splat(float f) { return Vec4{f, f, f, f}; }

// A surfel's box and its index (Embree's PrimRef): the lower corner with the index in
// the fourth float, the upper corner, each loaded as one Vec4.
struct alignas(16) PrimRef {  // standard layout: offsetof and byte copies are defined
    float lo[3];
    std::uint32_t surfel;
    float hi[3];
    std::uint32_t pad;
    // Each corner with the word after it (16 bytes of this struct, not of the 12-byte
    // array), that word's lane then zeroed: the index's bits read as a float are a
    // denormal, and denormals in the build's additions and min/max took half its time
    // (a 2M-surfel build 0.90 s with them, 0.50 s without, the same tree).
    Vec4 lower() const { return load(offsetof(PrimRef, lo)); }
    Vec4 upper() const { return load(offsetof(PrimRef, hi)); }
    Vec4 load(std::size_t offset) const {
        Vec4 v;
        std::memcpy(&v, reinterpret_cast<const unsigned char*>(this) + offset, 16);
        v[3] = 0.0f;
        return v;
    }
    Vec4 centre2() const { return lower() + upper(); }  // twice the box centre
};
static_assert(std::is_standard_layout_v<PrimRef> && sizeof(PrimRef) == 32);

// An axis-aligned box as two Vec4 corners. Trivial, so that the build's node array is
// not written before it is used; Box::empty() is the box that grows from nothing.
struct Box {
    Vec4 lo, hi;
    static Box empty() { return {splat(kInf), splat(-kInf)}; }
    void grow(Vec4 l, Vec4 h) { lo = vmin(lo, l), hi = vmax(hi, h); }
    void grow(const Box& b) { grow(b.lo, b.hi); }
    float halfArea() const {
        const Vec4 d = hi - lo;
        return d[0] < 0 ? 0.0f : d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
    }
};

// A node of the binary hierarchy the build makes first: a leaf (count > 0) holds
// references [first, first + count); an interior node its two children's slots.
struct BinaryNode {
    Box box;
    std::uint32_t first, count;
    std::uint32_t left, right;
};
static_assert(std::is_trivially_default_constructible_v<BinaryNode>);

// Bins per axis: 16 for large nodes (Wald 2007 found 16 to 32 as good as a full
// sweep); fewer for small ones, whose bins would cost more to clear and sweep than the
// surfels do to bin.
constexpr int kMaxBins = 16;
int binsFor(std::size_t n) { return int(std::min<std::size_t>(kMaxBins, 4 + n / 8)); }

constexpr std::size_t kTaskMinRefs = 4096;     // smaller subtrees are built by one task
constexpr std::size_t kProgressChunk = 16384;  // a finished subtree this small reports

// The bins of the box centres: bin = (centre - lowest centre) x scale, per axis.
struct Binning {
    int bins;
    Vec4 origin, scale;
    Binning(const Box& centres, std::size_t n) : bins(binsFor(n)), origin(centres.lo) {
        const Vec4 extent = centres.hi - centres.lo;
        for (int a = 0; a < 4; ++a)
            scale[a] = a < 3 && extent[a] > 0 ? float(bins) * (1 - 1e-6f) / extent[a] : 0.0f;
    }
    Vec4 position(const PrimRef& p) const { return (p.centre2() - origin) * scale; }
    // Clamped before the conversion: a centre past float's range (a box of 1e38 plus
    // 1e38) gives infinity or NaN here, whose conversion to int is undefined.
    int bin(Vec4 position, int axis) const {
        const float f = position[axis];
        return f > 0 ? int(std::min(f, float(bins - 1))) : 0;
    }
    int bin(const PrimRef& p, int axis) const { return bin(position(p), axis); }
};

struct Split {
    int axis = -1, bin = 0;
    float cost = kInf;
    Box left = Box::empty(), right = Box::empty();
    std::uint32_t leftCount = 0;
};

// The surfels' boxes gathered per bin (the first `bins` of each axis are used).
struct BinCounts {
    Box box[3][kMaxBins];
    std::uint32_t count[3][kMaxBins];
    explicit BinCounts(int bins) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < bins; ++b) box[a][b] = Box::empty(), count[a][b] = 0;
    }
    void add(const PrimRef& p, const Binning& binning) {
        const Vec4 lo = p.lower(), hi = p.upper(), position = binning.position(p);
        for (int a = 0; a < 3; ++a) {
            const int b = binning.bin(position, a);
            box[a][b].grow(lo, hi);
            ++count[a][b];
        }
    }
    void merge(const BinCounts& o, int bins) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < bins; ++b)
                box[a][b].grow(o.box[a][b]), count[a][b] += o.count[a][b];
    }
};

// Every reference binned. Two sets of bins are filled alternately, so that neighbouring
// surfels (usually in the same bins) do not wait on each other's stores.
BinCounts binAll(const PrimRef* begin, const PrimRef* end, const Binning& binning) {
    BinCounts bins(binning.bins), odd(binning.bins);
    const PrimRef* p = begin;
    for (; p + 1 < end; p += 2) bins.add(p[0], binning), odd.add(p[1], binning);
    if (p < end) bins.add(*p, binning);
    bins.merge(odd, binning.bins);
    return bins;
}

// The best plane between bins on any axis, by the SAH's sum of area x count.
Split bestSplit(const PrimRef* begin, const PrimRef* end, const Binning& binning) {
    const BinCounts bins = binAll(begin, end, binning);
    const std::uint32_t n = static_cast<std::uint32_t>(end - begin);
    const int last = binning.bins - 1;
    Split best;
    for (int a = 0; a < 3; ++a) {
        if (binning.scale[a] == 0) continue;
        float aboveCost[kMaxBins];  // the part above each plane, right to left
        Box above = Box::empty();
        std::uint32_t aboveCount = 0;
        for (int b = last; b > 0; --b) {
            above.grow(bins.box[a][b]);
            aboveCount += bins.count[a][b];
            aboveCost[b] = above.halfArea() * float(aboveCount);
        }
        Box below = Box::empty();
        std::uint32_t belowCount = 0;
        for (int b = 1; b <= last; ++b) {
            below.grow(bins.box[a][b - 1]);
            belowCount += bins.count[a][b - 1];
            if (belowCount == 0 || belowCount == n) continue;
            const float cost = below.halfArea() * float(belowCount) + aboveCost[b];
            if (cost < best.cost) {
                best.cost = cost;
                best.axis = a;
                best.bin = b;
                best.left = below;
                best.leftCount = belowCount;
            }
        }
    }
    if (best.axis >= 0)
        for (int b = best.bin; b <= last; ++b) best.right.grow(bins.box[best.axis][b]);
    return best;
}

// Moves the references of bins below split.bin before the others (Hoare's scheme: each
// reference is looked at once) and gathers the two sides' centre bounds on the way.
std::size_t partition(PrimRef* first, PrimRef* last, const Binning& binning, const Split& split,
                      Box& leftCentres, Box& rightCentres) {
    PrimRef* l = first;
    PrimRef* r = last;
    Box below = Box::empty(), above = Box::empty();  // locals stay in registers
    const auto isLeft = [&](const PrimRef& p) { return binning.bin(p, split.axis) < split.bin; };
    for (;;) {
        while (l < r && isLeft(*l)) below.grow(l->centre2(), l->centre2()), ++l;
        while (l < r && !isLeft(r[-1])) --r, above.grow(r->centre2(), r->centre2());
        if (l >= r) break;
        std::swap(*l, r[-1]);
        below.grow(l->centre2(), l->centre2());
        ++l, --r;
        above.grow(r->centre2(), r->centre2());
    }
    leftCentres = below;
    rightCentres = above;
    return std::size_t(l - first);
}

Box centreBounds(const PrimRef* begin, const PrimRef* end) {
    Box c = Box::empty();
    for (const PrimRef* p = begin; p != end; ++p) c.grow(p->centre2(), p->centre2());
    return c;
}

struct BvhBuilder {
    const BvhOptions& o;
    std::vector<PrimRef>& refs;
    BinaryNode* nodes;
    ProgressMeter* meter;
    std::atomic<std::uint32_t> used{1};  // slots taken; slot 0 is the root

    void makeLeaf(BinaryNode& node, std::size_t begin, std::size_t end) const {
        node.first = static_cast<std::uint32_t>(begin);
        node.count = static_cast<std::uint32_t>(end - begin);
        node.left = node.right = 0;
        if (end - begin > kProgressChunk) meter->add(end - begin);  // else its subtree's
    }

    // Builds the subtree over refs [begin, end) into node slot `self` (its box set), the
    // box centres of those refs within `centres`.
    void build(std::uint32_t self, std::size_t begin, std::size_t end, const Box& centres,
               int depth) {
        BinaryNode& node = nodes[self];
        const std::size_t n = end - begin;
        // A progress that threw (kept until the region ends): the rest become leaves.
        if (n == 1 || meter->stopped()) return makeLeaf(node, begin, end);
        PrimRef* first = refs.data() + begin;
        PrimRef* last = refs.data() + end;
        std::size_t middle;
        Box left, right, leftCentres = Box::empty(), rightCentres = Box::empty();
        const Binning binning(centres, n);
        const Split split = depth < kMaxBinaryDepth ? bestSplit(first, last, binning) : Split{};
        if (split.axis >= 0) {
            // The SAH against a leaf: traversal + intersections weighted by the children's
            // areas over this node's (Goldsmith & Salmon; MacDonald & Booth).
            const float splitCost = o.traversalCost + o.intersectCost * split.cost /
                                                          std::max(node.box.halfArea(), 1e-30f);
            if (n <= o.maxLeaf && o.intersectCost * float(n) <= splitCost)
                return makeLeaf(node, begin, end);
            middle = begin + partition(first, last, binning, split, leftCentres, rightCentres);
            BDE_CHECK(middle - begin == split.leftCount);
            left = split.left;
            right = split.right;
        } else {
            // Every centre in one place (or too deep): halve the range as it is.
            if (n <= o.maxLeaf) return makeLeaf(node, begin, end);
            middle = begin + n / 2;
            left = right = Box::empty();
            for (std::size_t i = begin; i < middle; ++i)
                left.grow(refs[i].lower(), refs[i].upper());
            for (std::size_t i = middle; i < end; ++i) right.grow(refs[i].lower(), refs[i].upper());
            leftCentres = centreBounds(first, first + (middle - begin));
            rightCentres = centreBounds(first + (middle - begin), last);
        }
        const std::uint32_t children = used.fetch_add(2, std::memory_order_relaxed);
        node.first = node.count = 0;
        node.left = children;
        node.right = children + 1;
        nodes[children].box = left;
        nodes[children + 1].box = right;
        const std::size_t parentRefs = n;
        const auto buildLeft = [&] {
            buildReporting(children, begin, middle, leftCentres, depth + 1, parentRefs);
        };
        const auto buildRight = [&] {
            buildReporting(children + 1, middle, end, rightCentres, depth + 1, parentRefs);
        };
        if (n < kTaskMinRefs || !omp_in_parallel()) {
            buildLeft();
            buildRight();
            return;
        }
        detail::bothAtOnce(buildRight, buildLeft);
    }

    // build, then the progress of a subtree of at most kProgressChunk surfels whose parent
    // has more (one atomic addition per chunk, not per leaf).
    void buildReporting(std::uint32_t self, std::size_t begin, std::size_t end, const Box& centres,
                        int depth, std::size_t parentRefs) {
        build(self, begin, end, centres, depth);
        const std::size_t n = end - begin;
        if (n <= kProgressChunk && parentRefs > kProgressChunk) meter->add(n);
    }
};

// A leaf's references [first, first + count) and the group its records start at.
struct LeafRange {
    std::uint32_t first, count, group;
};

constexpr std::uint32_t groupsFor(std::uint32_t count) {
    return (count + SurfelBvh::kGroup - 1) / SurfelBvh::kGroup;
}

// Collapses the binary hierarchy into four-wide nodes, depth first, so that the result
// depends only on the binary tree's shape (not on the order its slots were taken in).
// Each leaf is given the next groups of records, in the same order.
struct Collapser {
    const BinaryNode* binary;
    std::vector<BvhNode>& out;
    std::vector<LeafRange>& leaves;
    std::uint32_t groups = 0;

    std::uint32_t emit(std::uint32_t root) {
        const std::uint32_t self = static_cast<std::uint32_t>(out.size());
        out.emplace_back();
        // Open the interior child of largest area until there are four.
        std::array<std::uint32_t, 4> lanes{};
        int count = 0;
        if (binary[root].count > 0) {
            lanes[count++] = root;
        } else {
            lanes[count++] = binary[root].left;
            lanes[count++] = binary[root].right;
        }
        while (count < 4) {
            int widest = -1;
            float widestArea = -1;
            for (int l = 0; l < count; ++l) {
                const BinaryNode& b = binary[lanes[l]];
                if (b.count == 0 && b.box.halfArea() > widestArea)
                    widest = l, widestArea = b.box.halfArea();
            }
            if (widest < 0) break;
            const BinaryNode& b = binary[lanes[widest]];
            lanes[widest] = b.left;
            lanes[count++] = b.right;
        }
        std::uint32_t child[4] = {0, 0, 0, 0}, leafCount[4] = {0, 0, 0, 0};
        for (int l = 0; l < count; ++l) {
            const BinaryNode& b = binary[lanes[l]];
            if (b.count > 0) {
                leaves.push_back({b.first, b.count, groups});
                child[l] = groups;
                leafCount[l] = b.count;
                groups += groupsFor(b.count);
            } else {
                child[l] = emit(lanes[l]);  // may move `out`: write the node afterwards
            }
        }
        BvhNode& node = out[self];
        for (int l = 0; l < 4; ++l) {
            const Box empty = Box::empty();
            const Box& box = l < count ? binary[lanes[l]].box : empty;
            for (int a = 0; a < 3; ++a) node.lower[a][l] = box.lo[a], node.upper[a][l] = box.hi[a];
            node.child[l] = child[l];
            node.count[l] = leafCount[l];
        }
        return self;
    }
};

// The records of every leaf, field by field in groups (see SurfelBvh::records); the
// lanes past a leaf's end get a NaN centre and no surfel.
std::vector<float> packGroups(const std::vector<LeafRange>& leaves, std::uint32_t groups,
                              const std::vector<std::uint32_t>& indices,
                              const SurfelView& surfels) {
    constexpr std::uint32_t G = SurfelBvh::kGroup;
    std::vector<float> records;
    reserveHugePages(records, SurfelBvh::kGroupFloats * groups);
    records.resize(SurfelBvh::kGroupFloats * groups);
#pragma omp parallel for schedule(static)
    for (std::size_t l = 0; l < leaves.size(); ++l) {
        const LeafRange& leaf = leaves[l];
        for (std::uint32_t k = 0; k < G * groupsFor(leaf.count); ++k) {
            float* g = records.data() + SurfelBvh::kGroupFloats * (leaf.group + k / G) + k % G;
            std::uint32_t s = UINT32_MAX;
            if (k < leaf.count) {
                s = indices[leaf.first + k];
                const float r = surfels.radius(s);
                for (int a = 0; a < 3; ++a) g[a * G] = surfels.centers[3 * std::size_t(s) + a];
                g[3 * G] = r * r;
                if (surfels.normals)
                    for (int a = 0; a < 3; ++a)
                        g[(4 + a) * G] = surfels.normals[3 * std::size_t(s) + a];
            } else {
                for (int a = 0; a < 3; ++a) g[a * G] = std::numeric_limits<float>::quiet_NaN();
            }
            std::memcpy(g + 7 * G, &s, 4);
        }
    }
    return records;
}

// The box of every surfel with a finite centre and radius, in the surfels' order.
std::vector<PrimRef> primitiveReferences(const SurfelView& surfels) {
    std::vector<PrimRef> refs;
    reserveHugePages(refs, surfels.count);
    refs.resize(surfels.count);
    std::size_t invalid = 0;
#pragma omp parallel for schedule(static) reduction(+ : invalid)
    for (std::size_t i = 0; i < surfels.count; ++i) {
        PrimRef& p = refs[i];
        p.surfel = static_cast<std::uint32_t>(i);
        p.pad = 0;
        if (!surfels.center(i).allFinite() || !std::isfinite(surfels.radius(i))) {
            p.surfel = UINT32_MAX;
            ++invalid;
            continue;
        }
        const Eigen::AlignedBox3f b = surfels.bounds(i);
        for (int a = 0; a < 3; ++a) p.lo[a] = b.min()[a], p.hi[a] = b.max()[a];
    }
    if (invalid > 0)
        refs.erase(std::remove_if(refs.begin(), refs.end(),
                                  [](const PrimRef& p) { return p.surfel == UINT32_MAX; }),
                   refs.end());
    return refs;
}

// The box around all references and the box around their (doubled) centres; min and
// max are exact, so the threads' order of merging cannot change them.
void boundsOf(const std::vector<PrimRef>& refs, Box& all, Box& centres) {
#pragma omp parallel
    {
        Box a = Box::empty(), c = Box::empty();
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < refs.size(); ++i) {
            a.grow(refs[i].lower(), refs[i].upper());
            c.grow(refs[i].centre2(), refs[i].centre2());
        }
#pragma omp critical(bde_bvh_bounds)
        {
            all.grow(a);
            centres.grow(c);
        }
    }
}

void checkOptions(const BvhOptions& o) {
    if (o.maxLeaf < 1) throw UsageError("the leaf size must be at least 1");
    if (!(o.intersectCost > 0) || !(o.traversalCost > 0) || !std::isfinite(o.intersectCost) ||
        !std::isfinite(o.traversalCost))
        throw UsageError("intersection and traversal costs must be positive and finite");
}

}  // namespace

SurfelBvh buildSurfelBvh(const SurfelView& surfels, const BvhOptions& options,
                         const Progress& progress) {
    checkOptions(options);
    if (surfels.shape == SurfelShape::Disc && surfels.count > 0 && !surfels.normals)
        throw UsageError("disc surfels need normals");
    detail::checkCount(surfels.count, kMaxSurfels, "surfels", "a surfel BVH");
    SurfelBvh bvh;
    bvh.options = options;
    bvh.shape = surfels.shape;
    std::vector<PrimRef> refs = primitiveReferences(surfels);
    if (refs.empty()) return bvh;
    Box rootBox = Box::empty(), centres = Box::empty();
    boundsOf(refs, rootBox, centres);
    bvh.bounds = {Eigen::Vector3f(rootBox.lo[0], rootBox.lo[1], rootBox.lo[2]),
                  Eigen::Vector3f(rootBox.hi[0], rootBox.hi[1], rootBox.hi[2])};
    // At most 2n - 1 binary nodes; the slots past the ones taken are never touched.
    std::unique_ptr<BinaryNode[]> binary(new BinaryNode[2 * refs.size()]);
    adviseHugePages(binary.get(), 2 * refs.size() * sizeof(BinaryNode));
    binary[0].box = rootBox;
    ProgressMeter meter(progress, refs.size());
    BvhBuilder builder{bvh.options, refs, binary.get(), &meter};
    std::exception_ptr failure;
#pragma omp parallel
#pragma omp master
    {
        try {
            builder.buildReporting(0, 0, refs.size(), centres, 0, SIZE_MAX);
        } catch (...) {
            failure = std::current_exception();
        }
    }
    if (failure) std::rethrow_exception(failure);
    meter.rethrowIfStopped();
    // Each four-wide node takes the place of at least one interior binary node (of
    // used / 2), so reserving that many grows the array once.
    reserveHugePages(bvh.nodes, builder.used / 2 + 1);
    std::vector<LeafRange> leaves;
    Collapser collapser{binary.get(), bvh.nodes, leaves};
    collapser.emit(0);
    reserveHugePages(bvh.indices, refs.size());
    bvh.indices.resize(refs.size());
    for (std::size_t k = 0; k < refs.size(); ++k) bvh.indices[k] = refs[k].surfel;
    bvh.records = packGroups(leaves, collapser.groups, bvh.indices, surfels);
    meter.finish();
    return bvh;
}

BvhStatistics statistics(const SurfelBvh& bvh) {
    BvhStatistics s;
    s.nodes = bvh.nodes.size();
    if (bvh.nodes.empty()) return s;
    const auto halfArea = [](const Eigen::Vector3f& d) {
        return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
    };
    const double rootArea = std::max(1e-30f, halfArea(bvh.bounds.sizes()));
    struct Item {
        std::uint32_t node;
        std::size_t depth;
    };
    std::vector<Item> stack = {{0, 1}};
    std::size_t listed = 0;
    s.sahCost = bvh.options.traversalCost;  // the root is always visited
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        s.depth = std::max(s.depth, it.depth);
        const BvhNode& n = bvh.nodes[it.node];
        for (int l = 0; l < 4; ++l) {
            const Eigen::Vector3f lo(n.lower[0][l], n.lower[1][l], n.lower[2][l]);
            const Eigen::Vector3f hi(n.upper[0][l], n.upper[1][l], n.upper[2][l]);
            if (!(lo.array() <= hi.array()).all()) continue;  // unused
            const double p = halfArea(hi - lo) / rootArea;
            if (n.count[l] > 0) {
                ++s.leaves;
                listed += n.count[l];
                s.largestLeaf = std::max<std::size_t>(s.largestLeaf, n.count[l]);
                s.sahCost += p * bvh.options.intersectCost * n.count[l];
            } else {
                s.sahCost += p * bvh.options.traversalCost;
                stack.push_back({n.child[l], it.depth + 1});
            }
        }
    }
    s.meanLeaf = s.leaves ? double(listed) / double(s.leaves) : 0.0;
    s.bytesPerSurfel = bvh.indices.empty() ? 0.0
                                           : double(bvh.nodes.size() * sizeof(BvhNode) +
                                                    bvh.indices.size() * sizeof(std::uint32_t)) /
                                                 double(bvh.indices.size());
    return s;
}

}  // namespace bde::kdtree

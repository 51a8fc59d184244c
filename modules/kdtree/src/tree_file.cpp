// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Layout, all little endian:
//   char[8]  magic "BDEKDTR\0"      u32 version (1)       u32 sizeof(KdNode) (8)
//   u32 shape (0 disc, 1 sphere)    u32 reserved (0)
//   u64 surfel count  u64 node count  u64 index count  u64 surfel hash
//   f32 bounds min xyz, max xyz     f32 uniform radius (NaN: per point)
//   f32 intersect cost, traversal cost, empty bonus   u32 max leaf  i32 max depth
//   i32 bad refines
//   KdNode[node count]  u32[index count]
//   u64 FNV-1a checksum of every byte before it
// Like nanoflann's saveIndex, the header carries the type sizes, and the loader checks
// every field before trusting the arrays (it also walks the nodes, so that a file with a
// valid checksum but bad links still cannot send a traversal out of bounds).
#include "bde/kdtree/tree_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "bde/core/checksum.h"
#include "bde/core/error.h"

namespace bde::kdtree {

namespace {

constexpr char kMagic[8] = {'B', 'D', 'E', 'K', 'D', 'T', 'R', '\0'};
constexpr std::uint32_t kVersion = 1;

#pragma pack(push, 1)
struct Header {
    char magic[8];
    std::uint32_t version, nodeSize, shape, reserved;
    std::uint64_t surfelCount, nodeCount, indexCount, surfelHash;
    float bounds[6];
    float uniformRadius;
    float intersectCost, traversalCost, emptyBonus;
    std::uint32_t maxLeaf;
    std::int32_t maxDepth, badRefines;
};
#pragma pack(pop)

// The fields every tree file fills alike; kind 0/1 is a disc/sphere surfel tree, 2 a
// point tree. The kind-specific fields are the caller's.
Header baseHeader(std::uint32_t kind, std::uint64_t count, std::uint64_t hash,
                  const Eigen::AlignedBox3f& bounds) {
    Header h{};
    std::memcpy(h.magic, kMagic, 8);
    h.version = kVersion;
    h.nodeSize = sizeof(KdNode);
    h.shape = kind;
    h.surfelCount = count;
    h.surfelHash = hash;
    for (int a = 0; a < 3; ++a) {
        h.bounds[a] = bounds.isEmpty() ? 0.0f : bounds.min()[a];
        h.bounds[3 + a] = bounds.isEmpty() ? 0.0f : bounds.max()[a];
    }
    return h;
}

// Header, nodes, indices, then the checksum of all of it: the file either kind writes.
std::string fileBytes(Header h, const std::vector<KdNode>& nodes,
                      const std::vector<std::uint32_t>& indices) {
    h.nodeCount = nodes.size();
    h.indexCount = indices.size();
    std::string out(reinterpret_cast<const char*>(&h), sizeof h);
    out.append(reinterpret_cast<const char*>(nodes.data()), nodes.size() * sizeof(KdNode));
    out.append(reinterpret_cast<const char*>(indices.data()),
               indices.size() * sizeof(std::uint32_t));
    const std::uint64_t sum = fnv1a(out.data(), out.size());
    out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    return out;
}

}  // namespace

std::uint64_t hashSurfels(const SurfelView& s) {
    std::uint64_t h = fnv1a(s.centers, 3 * s.count * sizeof(float));
    if (s.shape == SurfelShape::Disc && s.normals)
        h = fnv1a(s.normals, 3 * s.count * sizeof(float), h);
    if (s.radii)
        h = fnv1a(s.radii, s.count * sizeof(float), h);
    else
        h = fnv1a(&s.uniformRadius, sizeof(float), h);
    return h;
}

std::string encodeSurfelTree(const SurfelTree& tree, const TreeFileInfo& info) {
    Header h = baseHeader(info.shape == SurfelShape::Disc ? 0 : 1, info.surfelCount,
                          info.surfelHash, tree.bounds);
    h.uniformRadius = info.uniformRadius;
    h.intersectCost = tree.options.intersectCost;
    h.traversalCost = tree.options.traversalCost;
    h.emptyBonus = tree.options.emptyBonus;
    h.maxLeaf = tree.options.maxLeaf;
    h.maxDepth = tree.options.maxDepth;
    h.badRefines = tree.options.badRefines;
    return fileBytes(h, tree.nodes, tree.indices);
}

void checkTreeMatches(const TreeFileInfo& info, const SurfelView& surfels,
                      const std::string& name) {
    auto fail = [&](const std::string& what) {
        throw InputError(ErrorLocation{name, -1, -1, "cloud"}, what);
    };
    if (info.surfelCount != surfels.count)
        fail("built over " + std::to_string(info.surfelCount) + " surfels, the cloud has " +
             std::to_string(surfels.count) + " (rebuild it with bde-kdbuild)");
    if ((info.shape == SurfelShape::Disc) != (surfels.shape == SurfelShape::Disc))
        fail(std::string("built for ") + (info.shape == SurfelShape::Disc ? "disc" : "sphere") +
             " surfels, the scene uses " +
             (surfels.shape == SurfelShape::Disc ? "discs" : "spheres"));
    if (info.surfelHash != hashSurfels(surfels))
        fail(
            "built over a different cloud (positions, normals or radii differ); rebuild it with "
            "bde-kdbuild");
    // The surfels are the tree's; its bounds must then hold every centre (a file whose
    // bounds were changed would send rays past surfels).
    if (!info.bounds.isEmpty())
        for (std::size_t i = 0; i < surfels.count; ++i)
            if (!info.bounds.contains(surfels.center(i)))
                throw InputError(ErrorLocation{name, -1, -1, "bounds"},
                                 "the tree's bounds leave out surfel " + std::to_string(i));
}

namespace {

// What both kinds of tree file share once checked: the header and the two arrays.
struct DecodedTree {
    Header h;
    std::vector<KdNode> nodes;
    std::vector<std::uint32_t> indices;
};

// Checks everything but the kind-specific fields: magic, version, node size, the kind
// (shape 0/1: surfel tree, 2: point tree), sizes, checksum, links, depth, indices.
DecodedTree decodeTree(std::string_view bytes, const std::string& name, bool pointTree,
                       int maxDepth) {
    auto fail = [&](const std::string& field, const std::string& what) -> void {
        throw InputError(ErrorLocation{name, -1, -1, field}, what);
    };
    Header h;
    if (bytes.size() < sizeof h + 8)
        fail("header",
             "file of " + std::to_string(bytes.size()) + " bytes is too short for a BDE tree file");
    std::memcpy(&h, bytes.data(), sizeof h);
    if (std::memcmp(h.magic, kMagic, 8) != 0)
        fail("magic", "not a BDE tree file (expected magic BDEKDTR)");
    if (h.version != kVersion)
        fail("version", "tree file version " + std::to_string(h.version) + ", expected " +
                            std::to_string(kVersion) + " (rebuild it with bde-kdbuild)");
    if (h.nodeSize != sizeof(KdNode))
        fail("node size", std::to_string(h.nodeSize) + "-byte nodes, expected " +
                              std::to_string(sizeof(KdNode)));
    if (h.shape > 2) fail("shape", "unknown tree kind " + std::to_string(h.shape));
    if (pointTree && h.shape != 2)
        fail("kind", "this is a surfel tree (for bde-render --tree), not a point tree");
    if (!pointTree && h.shape == 2)
        fail("kind", "this is a point tree (for bde-normals --tree), not a surfel tree");
    // Counts against the size, in a form that cannot overflow.
    const std::uint64_t body = bytes.size() - sizeof h - 8;
    if (h.nodeCount > body / sizeof(KdNode) ||
        h.indexCount > (body - h.nodeCount * sizeof(KdNode)) / sizeof(std::uint32_t) ||
        h.nodeCount * sizeof(KdNode) + h.indexCount * sizeof(std::uint32_t) != body)
        fail("counts", std::to_string(h.nodeCount) + " nodes and " + std::to_string(h.indexCount) +
                           " indices do not fill the file's " + std::to_string(body) +
                           " bytes (truncated or extended?)");
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (fnv1a(bytes.data(), bytes.size() - 8) != stored)
        fail("checksum", "checksum mismatch: the file is corrupt");
    if (h.nodeCount == 0) fail("counts", "a tree has at least one node");

    DecodedTree tree;
    tree.h = h;
    tree.nodes.resize(h.nodeCount);
    tree.indices.resize(h.indexCount);
    std::memcpy(tree.nodes.data(), bytes.data() + sizeof h, h.nodeCount * sizeof(KdNode));
    std::memcpy(tree.indices.data(), bytes.data() + sizeof h + h.nodeCount * sizeof(KdNode),
                h.indexCount * sizeof(std::uint32_t));
    // ---- structure: links point forward inside the array, leaves inside the indices
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const KdNode& n = tree.nodes[i];
        if (n.isLeaf()) {
            if (std::uint64_t(n.offset()) + n.count() > h.indexCount)
                fail("node " + std::to_string(i), "leaf indices out of range");
        } else if (n.aboveChild() <= i + 1 || n.aboveChild() >= h.nodeCount ||
                   i + 1 >= h.nodeCount || !std::isfinite(n.split())) {
            fail("node " + std::to_string(i), "bad child link or split");
        }
    }
    // Depth: links only point forward, so one pass finds every node's deepest path; the
    // traversal stack is sized for trees no deeper than the builder makes.
    std::vector<int> depth(tree.nodes.size(), 0);
    depth[0] = 1;
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const KdNode& n = tree.nodes[i];
        if (n.isLeaf() || depth[i] == 0) continue;
        if (depth[i] > maxDepth)
            fail("node " + std::to_string(i), "tree deeper than " + std::to_string(maxDepth));
        const int next = depth[i] + 1;
        depth[i + 1] = std::max(depth[i + 1], next);
        depth[n.aboveChild()] = std::max(depth[n.aboveChild()], next);
    }
    for (std::uint32_t s : tree.indices)
        if (s >= h.surfelCount) fail("indices", "surfel index out of range");
    return tree;
}

// What a surfel tree's file claims beyond its structure, checked because a checksum only
// proves that nobody changed the bytes by accident: the bounds hold every split (each
// inside its node's box), and every surfel appears in some leaf.
void checkSurfelTreeClaims(const DecodedTree& d, const std::string& name) {
    auto fail = [&](const std::string& field, const std::string& what) {
        throw InputError(ErrorLocation{name, -1, -1, field}, what);
    };
    const Header& h = d.h;
    const Eigen::Vector3f lo(h.bounds[0], h.bounds[1], h.bounds[2]),
        hi(h.bounds[3], h.bounds[4], h.bounds[5]);
    if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any())
        fail("bounds", "the tree's bounds are not a box");
    if (h.surfelCount > h.indexCount)
        fail("indices", "fewer indices than surfels: some surfel is in no leaf");
    std::vector<Eigen::AlignedBox3f> box(d.nodes.size());
    std::vector<bool> reached(d.nodes.size(), false), seen(h.surfelCount, false);
    box[0] = Eigen::AlignedBox3f(lo, hi);
    reached[0] = true;
    for (std::size_t i = 0; i < d.nodes.size(); ++i) {  // links point forward only
        if (!reached[i]) continue;
        const KdNode& n = d.nodes[i];
        if (n.isLeaf()) {
            for (std::uint32_t k = 0; k < n.count(); ++k) seen[d.indices[n.offset() + k]] = true;
            continue;
        }
        const int a = n.axis();
        const float split = n.split();
        if (split < box[i].min()[a] || split > box[i].max()[a])
            fail("node " + std::to_string(i),
                 "split outside its node's box (the bounds or the splits were changed)");
        box[i + 1] = box[n.aboveChild()] = box[i];
        box[i + 1].max()[a] = split;
        box[n.aboveChild()].min()[a] = split;
        reached[i + 1] = reached[n.aboveChild()] = true;
    }
    const auto missing = std::find(seen.begin(), seen.end(), false);
    if (missing != seen.end())
        fail("indices", "surfel " + std::to_string(missing - seen.begin()) + " is in no leaf");
}

}  // namespace

SurfelTree decodeSurfelTree(std::string_view bytes, const std::string& name, TreeFileInfo& info) {
    DecodedTree d = decodeTree(bytes, name, false, kMaxTreeDepth);
    checkSurfelTreeClaims(d, name);
    const Header& h = d.h;
    SurfelTree tree;
    tree.nodes = std::move(d.nodes);
    tree.indices = std::move(d.indices);
    tree.bounds = Eigen::AlignedBox3f(Eigen::Vector3f(h.bounds[0], h.bounds[1], h.bounds[2]),
                                      Eigen::Vector3f(h.bounds[3], h.bounds[4], h.bounds[5]));
    tree.options.intersectCost = h.intersectCost;
    tree.options.traversalCost = h.traversalCost;
    tree.options.emptyBonus = h.emptyBonus;
    tree.options.maxLeaf = h.maxLeaf;
    tree.options.maxDepth = h.maxDepth;
    tree.options.badRefines = h.badRefines;
    info.shape = h.shape == 0 ? SurfelShape::Disc : SurfelShape::Sphere;
    info.surfelCount = h.surfelCount;
    info.surfelHash = h.surfelHash;
    info.uniformRadius = h.uniformRadius;
    info.bounds = tree.bounds;
    return tree;
}

std::uint64_t hashPoints(const float* xyz, std::size_t n) {
    return fnv1a(xyz, 3 * n * sizeof(float));
}

std::string encodePointTree(const PointTree& tree, std::size_t pointCount,
                            std::uint64_t pointHash) {
    Header h = baseHeader(2, pointCount, pointHash, tree.bounds);
    h.maxDepth = static_cast<std::int32_t>(tree.depth);
    return fileBytes(h, tree.nodes, tree.indices);
}

PointTree decodePointTree(std::string_view bytes, const std::string& name,
                          PointTreeFileInfo& info) {
    DecodedTree d = decodeTree(bytes, name, true, int(kMaxPointTreeDepth));
    PointTree tree;
    tree.nodes = std::move(d.nodes);
    tree.indices = std::move(d.indices);
    tree.depth = static_cast<std::size_t>(std::max(0, d.h.maxDepth));
    if (tree.depth > kMaxPointTreeDepth)
        throw InputError(ErrorLocation{name, -1, -1, "depth"},
                         "point tree deeper than its search stack");
    info.pointCount = d.h.surfelCount;
    info.pointHash = d.h.surfelHash;
    return tree;
}

void attachPoints(PointTree& tree, const PointTreeFileInfo& info, const float* xyz, std::size_t n,
                  const std::string& name) {
    auto fail = [&](const std::string& what) {
        throw InputError(ErrorLocation{name, -1, -1, "cloud"}, what);
    };
    if (info.pointCount != n)
        fail("built over " + std::to_string(info.pointCount) + " points, the cloud has " +
             std::to_string(n) + " (rebuild it with bde-kdbuild --points)");
    if (info.pointHash != hashPoints(xyz, n))
        fail(
            "built over a different cloud (positions differ); rebuild it with bde-kdbuild "
            "--points");
    tree.leafPoints.resize(3 * tree.indices.size());
    tree.bounds = Eigen::AlignedBox3f();
    for (std::size_t s = 0; s < tree.indices.size(); ++s) {
        std::copy_n(xyz + 3 * std::size_t(tree.indices[s]), 3, tree.leafPoints.data() + 3 * s);
        tree.bounds.extend(
            Eigen::Map<const Eigen::Vector3f>(xyz + 3 * std::size_t(tree.indices[s])));
    }
}

}  // namespace bde::kdtree

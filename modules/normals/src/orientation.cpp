// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Normal orientation. The consistent one follows Hoppe et al. 1992 (section 3.3): a
// minimum spanning tree of the k-NN graph under the cost 1 - |n_i . n_j| (which prefers
// propagating across nearly parallel tangent planes), traversed from a seed whose sign is
// known. Prim's algorithm grows the tree and orients each point as it is reached, so no
// separate traversal is needed. The graph is Hoppe's Riemannian graph without the
// extra Euclidean-MST edges: the symmetrised k-NN graph.
#include "bde/normals/orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "bde/kdtree/point_tree.h"

namespace bde::normals {

void orientTowardsViewpoint(const float* xyz, std::size_t n, float* normals,
                            const Eigen::Vector3f& viewpoint) {
    for (std::size_t i = 0; i < n; ++i) {
        float* nrm = normals + 3 * i;
        const float* p = xyz + 3 * i;
        const float dot = nrm[0] * (viewpoint.x() - p[0]) + nrm[1] * (viewpoint.y() - p[1]) +
                          nrm[2] * (viewpoint.z() - p[2]);
        if (dot < 0)
            for (int a = 0; a < 3; ++a) nrm[a] = -nrm[a];
    }
}

namespace {

bool usable(const float* xyz, const float* normals, std::size_t i) {
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(xyz[3 * i + a]) || !std::isfinite(normals[3 * i + a])) return false;
    return true;
}

}  // namespace

std::size_t orientByMinimumSpanningTree(const float* xyz, std::size_t n, float* normals,
                                        const MstOptions& options) {
    if (n == 0) return 0;
    // Everything below works in the k-d tree's leaf order ("slots"): neighbours then have
    // nearby slot numbers, so the graph, the normals and the flags are read with few cache
    // misses (the same trick as the normal estimation's query order).
    std::vector<std::uint8_t> ok(n);
    std::vector<float> finite(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        ok[i] = usable(xyz, normals, i);
        for (int a = 0; a < 3; ++a) finite[3 * i + a] = ok[i] ? xyz[3 * i + a] : NAN;
    }
    const kdtree::PointTree tree = kdtree::buildPointTree(finite.data(), n);
    std::vector<float>().swap(finite);
    const std::size_t m = tree.size();
    if (m == 0) return 0;
    std::vector<std::uint32_t> slotOf(n, UINT32_MAX);
    for (std::size_t s = 0; s < m; ++s) slotOf[tree.indices[s]] = static_cast<std::uint32_t>(s);
    std::vector<float> nrm(3 * m);  // normals in slot order
    for (std::size_t s = 0; s < m; ++s)
        std::copy_n(normals + 3 * std::size_t(tree.indices[s]), 3, &nrm[3 * s]);

    // ---- the k-NN graph, symmetrised, as compressed rows
    const std::size_t k = options.k + 1;  // the point finds itself first
    std::vector<std::uint32_t> knn(m * k, UINT32_MAX);
    const long count = static_cast<long>(m);
#pragma omp parallel
    {
        std::vector<float> d(k);
#pragma omp for schedule(dynamic, 4096)
        for (long s = 0; s < count; ++s) {
            std::uint32_t* row = &knn[std::size_t(s) * k];
            const std::size_t found =
                kdtree::knnSearch(tree, &tree.leafPoints[3 * std::size_t(s)], k, row, d.data());
            for (std::size_t j = 0; j < found; ++j) row[j] = slotOf[row[j]];
        }
    }
    std::vector<std::size_t> offsets(m + 1, 0);
    auto forEachEdge = [&](auto&& f) {
        for (std::size_t s = 0; s < m; ++s)
            for (std::size_t j = 0; j < k; ++j) {
                const std::uint32_t v = knn[s * k + j];
                if (v != UINT32_MAX && v != s) f(static_cast<std::uint32_t>(s), v);
            }
    };
    forEachEdge([&](std::uint32_t a, std::uint32_t b) { ++offsets[a + 1], ++offsets[b + 1]; });
    for (std::size_t s = 0; s < m; ++s) offsets[s + 1] += offsets[s];
    std::vector<std::uint32_t> adjacent(offsets[m]);
    {
        std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
        forEachEdge([&](std::uint32_t a, std::uint32_t b) {
            adjacent[fill[a]++] = b;
            adjacent[fill[b]++] = a;
        });
    }
    std::vector<std::uint32_t>().swap(knn);

    // ---- seeds: points farthest from the centroid first
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t s = 0; s < m; ++s)
        centroid += Eigen::Vector3d(tree.leafPoints[3 * s], tree.leafPoints[3 * s + 1],
                                    tree.leafPoints[3 * s + 2]);
    centroid /= double(m);
    auto away = [&](std::size_t s) -> Eigen::Vector3d {
        return Eigen::Vector3d(tree.leafPoints[3 * s], tree.leafPoints[3 * s + 1],
                               tree.leafPoints[3 * s + 2]) -
               centroid;
    };
    std::vector<std::pair<float, std::uint32_t>> seeds(m);
    for (std::size_t s = 0; s < m; ++s)
        seeds[s] = {-float(away(s).squaredNorm()), static_cast<std::uint32_t>(s)};
    std::sort(seeds.begin(), seeds.end());

    // ---- Prim's algorithm, orienting as it goes. The priority queue is a bucket queue
    // over sqrt(cost) (about the angle between the normals, 0.02 degree per bucket): O(1)
    // per edge where a binary heap pays log E, and ties within a bucket do not matter for
    // orientation.
    constexpr int kBuckets = 4096;
    struct Candidate {
        std::uint32_t vertex, from;
    };
    std::vector<std::vector<Candidate>> buckets(kBuckets);
    int lowest = kBuckets;  // no bucket below this one holds anything
    std::size_t queued = 0;
    std::vector<std::uint8_t> done(m, 0);
    auto normalOf = [&](std::size_t s) { return Eigen::Map<Eigen::Vector3f>(&nrm[3 * s]); };
    auto visit = [&](std::uint32_t v) {
        done[v] = 1;
        const Eigen::Vector3f nv = normalOf(v);
        for (std::size_t e = offsets[v]; e < offsets[v + 1]; ++e) {
            const std::uint32_t w = adjacent[e];
            if (done[w]) continue;
            const float cost = std::max(0.0f, 1.0f - std::abs(nv.dot(normalOf(w))));
            const int b = std::min(kBuckets - 1, static_cast<int>(std::sqrt(cost) * kBuckets));
            buckets[b].push_back({w, v});
            lowest = std::min(lowest, b);
            ++queued;
        }
    };
    std::size_t parts = 0;
    for (const auto& [key, seed] : seeds) {
        if (done[seed]) continue;
        ++parts;
        // The farthest point from the centroid: its outward normal points away from it.
        if (normalOf(seed).cast<double>().dot(away(seed)) < 0) normalOf(seed) = -normalOf(seed);
        visit(seed);
        while (queued > 0) {
            while (buckets[lowest].empty()) ++lowest;
            const Candidate c = buckets[lowest].back();
            buckets[lowest].pop_back();
            --queued;
            if (done[c.vertex]) continue;
            if (normalOf(c.vertex).dot(normalOf(c.from)) < 0)
                normalOf(c.vertex) = -normalOf(c.vertex);
            visit(c.vertex);
        }
        lowest = kBuckets;
    }
    for (std::size_t s = 0; s < m; ++s)
        std::copy_n(&nrm[3 * s], 3, normals + 3 * std::size_t(tree.indices[s]));
    return parts;
}

}  // namespace bde::normals

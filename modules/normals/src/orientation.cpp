// SPDX-License-Identifier: BSD-3-Clause
// Normal orientation. The consistent one follows Hoppe et al. 1992 (section 3.3): a
// minimum spanning tree of the k-NN graph under the cost 1 - |n_i . n_j| (which prefers
// propagating across nearly parallel tangent planes), traversed from a seed whose sign is
// known. Prim's algorithm grows the tree and orients each point as it is reached, so no
// separate traversal is needed.
#include "bde/normals/orientation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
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
    // ---- the symmetric k-NN graph as compressed rows
    const kdtree::PointTree tree = kdtree::buildPointTree(xyz, n);
    const std::size_t k = options.k + 1;  // the point finds itself first
    std::vector<std::uint32_t> knn(n * k, UINT32_MAX);
    const long count = static_cast<long>(n);
#pragma omp parallel
    {
        std::vector<float> d(k);
#pragma omp for schedule(dynamic, 4096)
        for (long i = 0; i < count; ++i)
            if (usable(xyz, normals, std::size_t(i)))
                kdtree::knnSearch(tree, xyz + 3 * i, k, &knn[std::size_t(i) * k], d.data());
    }
    std::vector<std::size_t> offsets(n + 1, 0);
    auto forEachEdge = [&](auto&& f) {
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < k; ++j) {
                const std::uint32_t v = knn[i * k + j];
                if (v == UINT32_MAX || v == i || !usable(xyz, normals, v)) continue;
                f(static_cast<std::uint32_t>(i), v);
            }
    };
    forEachEdge([&](std::uint32_t a, std::uint32_t b) { ++offsets[a + 1], ++offsets[b + 1]; });
    for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
    std::vector<std::uint32_t> adjacent(offsets[n]);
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
    std::size_t valid = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (usable(xyz, normals, i)) {
            centroid += Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
            ++valid;
        }
    if (valid == 0) return 0;
    centroid /= double(valid);
    auto away = [&](std::size_t i) -> Eigen::Vector3d {  // a value, not an expression of a temporary
        return Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]) - centroid;
    };

    // ---- Prim's algorithm with a lazy heap, orienting as it goes
    std::vector<std::uint8_t> done(n, 0);
    for (std::size_t i = 0; i < n; ++i) done[i] = !usable(xyz, normals, i);
    struct Candidate {
        float cost;
        std::uint32_t vertex, from;
        bool operator<(const Candidate& o) const { return cost > o.cost; }  // min-heap
    };
    std::priority_queue<Candidate> heap;
    auto normalOf = [&](std::size_t i) { return Eigen::Map<Eigen::Vector3f>(normals + 3 * i); };
    auto visit = [&](std::uint32_t v) {
        done[v] = 1;
        const Eigen::Vector3f nv = normalOf(v);
        for (std::size_t e = offsets[v]; e < offsets[v + 1]; ++e) {
            const std::uint32_t w = adjacent[e];
            if (!done[w]) heap.push({1.0f - std::abs(nv.dot(normalOf(w))), w, v});
        }
    };
    std::vector<std::uint32_t> seeds;
    for (std::size_t i = 0; i < n; ++i)
        if (!done[i]) seeds.push_back(static_cast<std::uint32_t>(i));
    std::sort(seeds.begin(), seeds.end(), [&](std::uint32_t a, std::uint32_t b) {
        return away(a).squaredNorm() > away(b).squaredNorm();
    });
    std::size_t parts = 0;
    for (std::uint32_t seed : seeds) {
        if (done[seed]) continue;
        ++parts;
        // The farthest point from the centroid: its outward normal points away from it.
        if (normalOf(seed).cast<double>().dot(away(seed)) < 0) normalOf(seed) = -normalOf(seed);
        visit(seed);
        while (!heap.empty()) {
            const Candidate c = heap.top();
            heap.pop();
            if (done[c.vertex]) continue;
            if (normalOf(c.vertex).dot(normalOf(c.from)) < 0) normalOf(c.vertex) = -normalOf(c.vertex);
            visit(c.vertex);
        }
    }
    return parts;
}

}  // namespace bde::normals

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

// Everything below works in the k-d tree's leaf order ("slots"): neighbours then have
// nearby slot numbers, so the graph, the normals and the flags are read with few cache
// misses (the same trick as the normal estimation's query order).
struct Slots {
    // The tree over the usable points (its indices: slot -> point): the caller's, or built.
    const kdtree::PointTree* shared = nullptr;
    kdtree::PointTree built;
    std::vector<std::uint32_t> slotOf;  // point -> slot (UINT32_MAX: not usable)
    std::vector<float> normals;         // 3 per slot
    const kdtree::PointTree& tree() const { return shared ? *shared : built; }
    std::size_t size() const { return tree().size(); }
    Eigen::Map<Eigen::Vector3f> normal(std::size_t s) {
        return Eigen::Map<Eigen::Vector3f>(&normals[3 * s]);
    }
    Eigen::Vector3d position(std::size_t s) const {
        const float* p = &tree().leafPoints[3 * s];
        return Eigen::Vector3d(p[0], p[1], p[2]);
    }
};

// The slots of the usable points. The caller's tree (over every finite point of xyz) is
// theirs when every point it indexes has a normal; otherwise one is built over the usable.
Slots slotsOf(const float* xyz, std::size_t n, const float* normals,
              const kdtree::PointTree* shared) {
    Slots slots;
    std::size_t usableCount = 0;
    for (std::size_t i = 0; i < n; ++i) usableCount += usable(xyz, normals, i);
    if (shared && shared->size() == usableCount) {
        slots.shared = shared;
    } else {
        std::vector<float> finite(3 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const bool ok = usable(xyz, normals, i);
            for (int a = 0; a < 3; ++a) finite[3 * i + a] = ok ? xyz[3 * i + a] : NAN;
        }
        slots.built = kdtree::buildPointTree(finite.data(), n);
    }
    const std::size_t m = slots.size();
    slots.slotOf.assign(n, UINT32_MAX);
    slots.normals.resize(3 * m);
    for (std::size_t s = 0; s < m; ++s) {
        const std::uint32_t point = slots.tree().indices[s];
        slots.slotOf[point] = static_cast<std::uint32_t>(s);
        std::copy_n(normals + 3 * std::size_t(point), 3, &slots.normals[3 * s]);
    }
    return slots;
}

// The symmetrised k-NN graph over the slots as compressed rows: the neighbours of slot s
// are adjacent[offsets[s] .. offsets[s + 1]).
struct Graph {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> adjacent;
};

// The queries take about 40% of the graph's time, symmetrising the rest (2M points).
Graph knnGraph(const Slots& slots, std::size_t neighbours, const Progress& progress) {
    constexpr long kChunk = 4096;
    ProgressMeter meter(progressPart(progress, 0, 0.4), slots.size());
    const std::size_t m = slots.size(), k = neighbours + 1;  // the point finds itself first
    std::vector<std::uint32_t> knn(m * k, UINT32_MAX);
    const long count = static_cast<long>(m);
#pragma omp parallel
    {
        std::vector<float> d(k);
#pragma omp for schedule(dynamic, kChunk)
        for (long s = 0; s < count; ++s) {
            if (s % kChunk == kChunk - 1) meter.add(kChunk);
            if (meter.stopped()) continue;  // the progress threw: the rest is skipped
            std::uint32_t* row = &knn[std::size_t(s) * k];
            const std::size_t found = kdtree::knnSearch(
                slots.tree(), &slots.tree().leafPoints[3 * std::size_t(s)], k, row, d.data());
            for (std::size_t j = 0; j < found; ++j) row[j] = slots.slotOf[row[j]];
        }
    }
    auto forEachEdge = [&](auto&& f) {
        for (std::size_t s = 0; s < m; ++s)
            for (std::size_t j = 0; j < k; ++j) {
                const std::uint32_t v = knn[s * k + j];
                if (v != UINT32_MAX && v != s) f(static_cast<std::uint32_t>(s), v);
            }
    };
    meter.finish();  // before the rows are used: throws what the progress threw
    Graph g;
    g.offsets.assign(m + 1, 0);
    forEachEdge([&](std::uint32_t a, std::uint32_t b) { ++g.offsets[a + 1], ++g.offsets[b + 1]; });
    if (progress) progress(0.7);
    for (std::size_t s = 0; s < m; ++s) g.offsets[s + 1] += g.offsets[s];
    g.adjacent.resize(g.offsets[m]);
    std::vector<std::size_t> fill(g.offsets.begin(), g.offsets.end() - 1);
    forEachEdge([&](std::uint32_t a, std::uint32_t b) {
        g.adjacent[fill[a]++] = b;
        g.adjacent[fill[b]++] = a;
    });
    if (progress) progress(1.0);
    return g;
}

// Prim's algorithm over the graph, orienting each point as it is reached. The priority
// queue is a bucket queue over sqrt(cost) (about the angle between the normals, 0.02
// degree per bucket): O(1) per edge where a binary heap pays log E, and ties within a
// bucket do not matter for orientation.
class PrimOrientation {
  public:
    PrimOrientation(Slots& slots, const Graph& graph, const Progress& progress)
        : slots_(slots),
          graph_(graph),
          done_(slots.size(), 0),
          buckets_(kBuckets),
          meter_(progress, slots.size()) {}

    bool reached(std::uint32_t s) const { return done_[s] != 0; }

    // Grows the tree of one connected part from `seed` (already oriented).
    void growFrom(std::uint32_t seed) {
        visit(seed);
        while (queued_ > 0) {
            while (buckets_[lowest_].empty()) ++lowest_;
            const Candidate c = buckets_[lowest_].back();
            buckets_[lowest_].pop_back();
            --queued_;
            if (done_[c.vertex]) continue;
            if (slots_.normal(c.vertex).dot(slots_.normal(c.from)) < 0)
                slots_.normal(c.vertex) = -slots_.normal(c.vertex);
            visit(c.vertex);
        }
        lowest_ = kBuckets;
    }

  private:
    static constexpr int kBuckets = 4096;
    struct Candidate {
        std::uint32_t vertex, from;
    };
    // Marks v reached and queues its unreached neighbours at cost 1 - |n_v . n_w|.
    void visit(std::uint32_t v) {
        done_[v] = 1;
        meter_.reached(++visited_);
        const Eigen::Vector3f nv = slots_.normal(v);
        for (std::size_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
            const std::uint32_t w = graph_.adjacent[e];
            if (done_[w]) continue;
            const float cost = std::max(0.0f, 1.0f - std::abs(nv.dot(slots_.normal(w))));
            const int b = std::min(kBuckets - 1, static_cast<int>(std::sqrt(cost) * kBuckets));
            buckets_[b].push_back({w, v});
            lowest_ = std::min(lowest_, b);
            ++queued_;
        }
    }

    Slots& slots_;
    const Graph& graph_;
    std::vector<std::uint8_t> done_;
    std::vector<std::vector<Candidate>> buckets_;
    int lowest_ = kBuckets;  // no bucket below this one holds anything
    std::size_t queued_ = 0;
    ProgressMeter meter_;
    std::size_t visited_ = 0;
};

}  // namespace

std::size_t orientByMinimumSpanningTree(const float* xyz, std::size_t n, float* normals,
                                        const MstOptions& options) {
    if (n == 0) return 0;
    Slots slots = slotsOf(xyz, n, normals, options.tree);
    const std::size_t m = slots.size();
    if (m == 0) return 0;
    // The graph takes about two thirds of the time, Prim's walk the rest (2M points).
    const Graph graph = knnGraph(slots, options.k, progressPart(options.progress, 0, 0.65));
    // Seeds: the points farthest from the centroid first; each starts a part not yet
    // reached, its normal turned away from the centroid (the outward side there).
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t s = 0; s < m; ++s) centroid += slots.position(s);
    centroid /= double(m);
    std::vector<std::pair<float, std::uint32_t>> seeds(m);
    for (std::size_t s = 0; s < m; ++s)
        seeds[s] = {-float((slots.position(s) - centroid).squaredNorm()), std::uint32_t(s)};
    std::sort(seeds.begin(), seeds.end());
    PrimOrientation prim(slots, graph, progressPart(options.progress, 0.65, 1));
    std::size_t parts = 0;
    for (const auto& [key, seed] : seeds) {
        if (prim.reached(seed)) continue;
        ++parts;
        if (slots.normal(seed).cast<double>().dot(slots.position(seed) - centroid) < 0)
            slots.normal(seed) = -slots.normal(seed);
        prim.growFrom(seed);
    }
    for (std::size_t s = 0; s < m; ++s)
        std::copy_n(&slots.normals[3 * s], 3, normals + 3 * std::size_t(slots.tree().indices[s]));
    if (options.progress) options.progress(1.0);
    return parts;
}

}  // namespace bde::normals

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "knn_bench.h"

#include <omp.h>

#include <functional>
#include <map>
#include <memory>

#include <flann/flann.hpp>
#include <nanoflann.hpp>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "bde/core/error.h"
#include "bde/kdtree/point_tree.h"

#include "bench_clouds.h"

namespace bde::bench {

namespace {

// nanoflann reads the cloud through this adaptor (its examples/utils.h pattern).
struct CloudAdaptor {
    const float* xyz;
    std::size_t n;
    std::size_t kdtree_get_point_count() const { return n; }
    float kdtree_get_pt(std::size_t i, std::size_t d) const { return xyz[3 * i + d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};
using NanoTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                        CloudAdaptor, 3, std::uint32_t>;

// One library under test: build() makes its tree, query(threads) runs every point as a
// query and returns the sum of all k-th distances (the same for every exact library).
struct Contender {
    std::string name;
    std::function<void()> build;
    std::function<double(int)> query;
};

// Every library's tree over one cloud, and the buffers their queries fill.
struct KnnLibraries {
    const float* xyz;
    std::size_t n, k;
    std::vector<std::uint32_t> idx;
    std::vector<float> dist;
    kdtree::PointTree ours;
    flann::Matrix<float> flannData;
    std::unique_ptr<flann::Index<flann::L2_Simple<float>>> flannIndex;
    std::vector<int> flannIdx;
    CloudAdaptor adaptor;
    std::unique_ptr<NanoTree> nano;
    pcl::PointCloud<pcl::PointXYZ>::Ptr pclCloud{new pcl::PointCloud<pcl::PointXYZ>};
    pcl::KdTreeFLANN<pcl::PointXYZ> pclTree;

    KnnLibraries(const PointCloud& cloud, std::size_t neighbours)
        : xyz(cloud.positions.data()),
          n(cloud.size()),
          k(neighbours),
          idx(n * k),
          dist(n * k),
          flannData(const_cast<float*>(xyz), n, 3),
          flannIdx(n * k),
          adaptor{xyz, n} {
        for (std::size_t i = 0; i < n; ++i)
            pclCloud->push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
    }
    KnnLibraries(const KnnLibraries&) = delete;  // nanoflann's tree holds &adaptor

    double kthSum() const {
        double s = 0;
        for (std::size_t i = 0; i < n; ++i) s += dist[i * k + k - 1];
        return s;
    }
};

std::vector<Contender> knnContenders(KnnLibraries& l) {
    const float* xyz = l.xyz;
    const std::size_t n = l.n, k = l.k;
    return {
        {"bde", [&l] { l.ours = kdtree::buildPointTree(l.xyz, l.n); },
         [&l, xyz, n, k](int threads) {
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
             for (std::size_t i = 0; i < n; ++i)
                 kdtree::knnSearch(l.ours, xyz + 3 * i, k, &l.idx[i * k], &l.dist[i * k]);
             return l.kthSum();
         }},
        {"flann",
         [&l] {
             l.flannIndex = std::make_unique<flann::Index<flann::L2_Simple<float>>>(
                 l.flannData, flann::KDTreeSingleIndexParams(10));
             l.flannIndex->buildIndex();
         },
         [&l, n, k](int threads) {
             // One batched call: FLANN pays an OpenMP region per call (see PITFALLS).
             flann::SearchParams params(-1);
             params.cores = threads;
             flann::Matrix<int> mi(l.flannIdx.data(), n, k);
             flann::Matrix<float> md(l.dist.data(), n, k);
             l.flannIndex->knnSearch(l.flannData, mi, md, static_cast<int>(k), params);
             return l.kthSum();
         }},
        {"nanoflann",
         [&l] {
             l.nano = std::make_unique<NanoTree>(3, l.adaptor,
                                                 nanoflann::KDTreeSingleIndexAdaptorParams(10));
             l.nano->buildIndex();
         },
         [&l, xyz, n, k](int threads) {
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
             for (std::size_t i = 0; i < n; ++i) {
                 nanoflann::KNNResultSet<float, std::uint32_t> rs(k);
                 rs.init(&l.idx[i * k], &l.dist[i * k]);
                 l.nano->findNeighbors(rs, xyz + 3 * i, nanoflann::SearchParams());
             }
             return l.kthSum();
         }},
        {"pcl", [&l] { l.pclTree.setInputCloud(l.pclCloud); },
         [&l, n, k](int threads) {
#pragma omp parallel num_threads(threads)
             {
                 std::vector<int> pi(k);
                 std::vector<float> pd(k);
#pragma omp for schedule(dynamic, 4096)
                 for (std::size_t i = 0; i < n; ++i) {
                     l.pclTree.nearestKSearch((*l.pclCloud)[i], static_cast<int>(k), pi, pd);
                     std::copy(pd.begin(), pd.end(),
                               l.dist.begin() + static_cast<std::ptrdiff_t>(i * k));
                 }
             }
             return l.kthSum();
         }},
    };
}

// Every library's build and queries on one cloud, interleaved; `name` prefixes the labels
// of every cloud but the random one (whose labels stay those of the first benchmark).
std::vector<Result> knnOnCloud(const std::string& name, const PointCloud& cloud,
                               const KnnBenchOptions& o) {
    KnnLibraries libraries(cloud, o.k);
    std::vector<Contender> contenders = knnContenders(libraries);
    const std::size_t n = cloud.size(), k = o.k;

    // Interleaved repetitions: machine drift hits every library alike.
    std::map<std::string, std::vector<double>> buildTimes;
    std::map<std::pair<std::string, int>, std::vector<double>> queryTimes;
    std::map<std::string, double> answers;
    for (int r = 0; r < o.repeat; ++r)
        for (auto& c : contenders) {
            auto t0 = bde::Clock::now();
            c.build();
            buildTimes[c.name].push_back(secondsSince(t0));
            for (int t : o.threads) {
                auto t1 = bde::Clock::now();
                answers[c.name] = c.query(t);
                queryTimes[{c.name, t}].push_back(secondsSince(t1));
            }
        }
    for (const auto& [name, sum] : answers)
        if (sum != answers["bde"])
            throw InternalError(
                "knn bench: " + name + " disagrees with bde (sum of k-th distances " +
                std::to_string(sum) + " vs " + std::to_string(answers["bde"]) + ")");

    std::vector<Result> results;
    const std::string prefix = name == "random" ? "" : name + "_";
    char note[128];
    std::snprintf(note, sizeof note, "%zu points in %s order, k=%zu, same answers; bde's %s", n,
                  name == "random" ? "random" : "scan", k, kdtree::knnKernelName(k));
    for (const auto& c : contenders) {
        if (c.name == "bde") continue;
        results.push_back({"knn", prefix + "build", median(buildTimes["bde"]), c.name,
                           median(buildTimes[c.name]), note});
        for (int t : o.threads)
            results.push_back({"knn", prefix + "query_t" + std::to_string(t),
                               median(queryTimes[{"bde", t}]), c.name,
                               median(queryTimes[{c.name, t}]), note});
    }
    return results;
}

}  // namespace

std::vector<Result> runKnnBench(const KnnBenchOptions& o) {
    std::vector<Result> results;
    for (const std::string& name : o.clouds)
        for (Result& r : knnOnCloud(name, benchCloud(name, o.points, o.dataDir), o))
            results.push_back(std::move(r));
    return results;
}

}  // namespace bde::bench

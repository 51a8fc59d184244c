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

// Every library's build and queries on one cloud, interleaved; `name` prefixes the labels
// of every cloud but the random one (whose labels stay those of the first benchmark).
std::vector<Result> knnOnCloud(const std::string& name, const PointCloud& cloud,
                               const KnnBenchOptions& o) {
    const float* xyz = cloud.positions.data();
    const std::size_t n = cloud.size(), k = o.k;
    std::vector<std::uint32_t> idx(n * k);
    std::vector<float> dist(n * k);
    auto kthSum = [&] {
        double s = 0;
        for (std::size_t i = 0; i < n; ++i) s += dist[i * k + k - 1];
        return s;
    };

    kdtree::PointTree ours;
    std::unique_ptr<flann::Index<flann::L2_Simple<float>>> flannIndex;
    flann::Matrix<float> flannData(const_cast<float*>(xyz), n, 3);
    std::vector<int> flannIdx(n * k);
    CloudAdaptor adaptor{xyz, n};
    std::unique_ptr<NanoTree> nano;
    pcl::PointCloud<pcl::PointXYZ>::Ptr pclCloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (std::size_t i = 0; i < n; ++i)
        pclCloud->push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
    pcl::KdTreeFLANN<pcl::PointXYZ> pclTree;

    std::vector<Contender> contenders = {
        {"bde", [&] { ours = kdtree::buildPointTree(xyz, n); },
         [&](int threads) {
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
             for (std::size_t i = 0; i < n; ++i)
                 kdtree::knnSearch(ours, xyz + 3 * i, k, &idx[i * k], &dist[i * k]);
             return kthSum();
         }},
        {"flann",
         [&] {
             flannIndex = std::make_unique<flann::Index<flann::L2_Simple<float>>>(
                 flannData, flann::KDTreeSingleIndexParams(10));
             flannIndex->buildIndex();
         },
         [&](int threads) {
             // One batched call: FLANN pays an OpenMP region per call (see PITFALLS).
             flann::SearchParams params(-1);
             params.cores = threads;
             flann::Matrix<int> mi(flannIdx.data(), n, k);
             flann::Matrix<float> md(dist.data(), n, k);
             flannIndex->knnSearch(flannData, mi, md, static_cast<int>(k), params);
             return kthSum();
         }},
        {"nanoflann",
         [&] {
             nano = std::make_unique<NanoTree>(3, adaptor,
                                               nanoflann::KDTreeSingleIndexAdaptorParams(10));
             nano->buildIndex();
         },
         [&](int threads) {
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads)
             for (std::size_t i = 0; i < n; ++i) {
                 nanoflann::KNNResultSet<float, std::uint32_t> rs(k);
                 rs.init(&idx[i * k], &dist[i * k]);
                 nano->findNeighbors(rs, xyz + 3 * i, nanoflann::SearchParams());
             }
             return kthSum();
         }},
        {"pcl", [&] { pclTree.setInputCloud(pclCloud); },
         [&](int threads) {
#pragma omp parallel num_threads(threads)
             {
                 std::vector<int> pi(k);
                 std::vector<float> pd(k);
#pragma omp for schedule(dynamic, 4096)
                 for (std::size_t i = 0; i < n; ++i) {
                     pclTree.nearestKSearch((*pclCloud)[i], static_cast<int>(k), pi, pd);
                     std::copy(pd.begin(), pd.end(),
                               dist.begin() + static_cast<std::ptrdiff_t>(i * k));
                 }
             }
             return kthSum();
         }},
    };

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
    std::snprintf(note, sizeof note, "%zu points in %s order, k=%zu, same answers", n,
                  name == "random" ? "random" : "scan", k);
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

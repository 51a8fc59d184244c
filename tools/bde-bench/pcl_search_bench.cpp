// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-bench knn, second part: bde::pcl::Search (BDE's point tree behind PCL's searcher
// interface) against pcl::search::KdTree inside PCL's own algorithms, run as a PCL
// program runs them: Euclidean cluster extraction and single-threaded normal estimation.
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include "bde/core/timing.h"
#include "bde/kdtree/point_tree.h"
#include "bde/pcl/conversions.h"
#include "bde/pcl/search.h"

#include "bench_clouds.h"
#include "knn_bench.h"

namespace bde::bench {

namespace {

using Cloud = ::pcl::PointCloud<::pcl::PointXYZ>;
using SearchPtr = ::pcl::search::Search<::pcl::PointXYZ>::Ptr;

// Seconds of one Euclidean clustering (the searcher's tree built inside) and the count.
double timeClusters(const Cloud::Ptr& cloud, const SearchPtr& tree, double tolerance,
                    std::size_t& clusters) {
    const auto start = Clock::now();
    ::pcl::EuclideanClusterExtraction<::pcl::PointXYZ> ec;
    ec.setClusterTolerance(tolerance);
    ec.setMinClusterSize(1);
    ec.setInputCloud(cloud);
    ec.setSearchMethod(tree);
    std::vector<::pcl::PointIndices> out;
    ec.extract(out);
    clusters = out.size();
    return secondsSince(start);
}

double timeNormals(const Cloud::Ptr& cloud, const SearchPtr& tree, std::size_t k) {
    const auto start = Clock::now();
    ::pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);
    ne.setKSearch(int(k));
    ::pcl::PointCloud<::pcl::Normal> out;
    ne.compute(out);
    return secondsSince(start);
}

}  // namespace

std::vector<Result> runPclSearchBench(const KnnBenchOptions& o) {
    const PointCloud surface = wavySurface(o.points);
    Cloud::Ptr cloud(new Cloud);
    bde::pcl::toPcl(surface, *cloud);
    const auto kdtree = [] { return std::make_shared<::pcl::search::KdTree<::pcl::PointXYZ>>(); };
    const auto ours = [] { return std::make_shared<bde::pcl::Search<::pcl::PointXYZ>>(); };
    // Three spacings: the surface is one cluster, each point's query finds about 30.
    const kdtree::PointTree tree = kdtree::buildPointTree(surface.positions.data(), surface.size());
    const double tolerance =
        3.0 * kdtree::medianNeighbourDistance(tree, surface.positions.data(), surface.size(), 97);
    std::vector<double> cOurs, cPcl, nOurs, nPcl;
    std::size_t ourClusters = 0, theirClusters = 0;
    for (int r = 0; r < o.repeat; ++r) {  // interleaved
        cOurs.push_back(timeClusters(cloud, ours(), tolerance, ourClusters));
        cPcl.push_back(timeClusters(cloud, kdtree(), tolerance, theirClusters));
        nOurs.push_back(timeNormals(cloud, ours(), o.k));
        nPcl.push_back(timeNormals(cloud, kdtree(), o.k));
    }
    char note[200];
    std::snprintf(note, sizeof note,
                  "%zu points, pcl::EuclideanClusterExtraction, tolerance %.2g, one thread: %zu "
                  "clusters (PCL's KdTree: %zu)",
                  cloud->size(), tolerance, ourClusters, theirClusters);
    std::vector<Result> results;
    results.push_back(
        {"knn", "pcl_search_clusters", median(cOurs), "pcl_kdtree", median(cPcl), note});
    std::snprintf(note, sizeof note,
                  "%zu points, pcl::NormalEstimation k=%zu, one thread, searcher built inside",
                  cloud->size(), o.k);
    results.push_back(
        {"knn", "pcl_search_normals", median(nOurs), "pcl_kdtree", median(nPcl), note});
    return results;
}

}  // namespace bde::bench

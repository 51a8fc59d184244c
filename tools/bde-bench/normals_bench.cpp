// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "normals_bench.h"

#include <map>

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>

#include "bde/core/error.h"
#include "bde/normals/compare.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"
#include "bde/pcl/normal_estimation.h"

#include "bench_clouds.h"

namespace bde::bench {

namespace {

// One timed compute() of a PCL-style estimator (PCL's own, or BDE's drop-in) on `cloud`;
// both build their search tree inside compute().
template <typename Estimator>
double timeCompute(Estimator& ne, const ::pcl::PointCloud<::pcl::PointXYZ>::Ptr& cloud, std::size_t k,
                   int threads, ::pcl::PointCloud<::pcl::Normal>& out) {
    ne.setInputCloud(cloud);
    ne.setKSearch(static_cast<int>(k));
    ne.setNumberOfThreads(static_cast<unsigned>(threads));
    const auto start = bde::Clock::now();
    ne.compute(out);
    return secondsSince(start);
}

std::vector<float> normalsOf(const ::pcl::PointCloud<::pcl::Normal>& cloud) {
    std::vector<float> out;
    for (const auto& p : cloud.points) out.insert(out.end(), {p.normal_x, p.normal_y, p.normal_z});
    return out;
}

}  // namespace

std::vector<Result> runNormalsBench(const NormalsBenchOptions& o) {
    PointCloud cloud = wavySurface(o.points);
    const std::size_t n = cloud.size();
    ::pcl::PointCloud<::pcl::PointXYZ>::Ptr pclCloud(new ::pcl::PointCloud<::pcl::PointXYZ>);
    for (std::size_t i = 0; i < n; ++i)
        pclCloud->push_back(
            {cloud.positions[3 * i], cloud.positions[3 * i + 1], cloud.positions[3 * i + 2]});

    std::vector<Result> results;
    normals::NormalResult ours;
    for (int threads : o.threads) {
        std::vector<double> tOurs, tPcl, tBridge;
        ::pcl::PointCloud<::pcl::Normal> theirs, bridged;
        for (int r = 0; r < o.repeat; ++r) {  // interleaved
            normals::NormalOptions options;
            options.k = o.k;
            options.threads = threads;
            auto start = bde::Clock::now();
            ours = normals::estimateNormals(cloud.positions.data(), n, options);
            tOurs.push_back(secondsSince(start));
            ::pcl::NormalEstimationOMP<::pcl::PointXYZ, ::pcl::Normal> pclNe;
            tPcl.push_back(timeCompute(pclNe, pclCloud, o.k, threads, theirs));
            bde::pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> bridgeNe;
            tBridge.push_back(timeCompute(bridgeNe, pclCloud, o.k, threads, bridged));
        }
        const std::vector<float> pn = normalsOf(theirs), bn = normalsOf(bridged);
        normals::AngleStatistics s = normals::compareNormals(ours.normals.data(), pn.data(), n);
        char note[160];
        std::snprintf(note, sizeof note,
                      "%zu points, k=%zu (tree build included); vs PCL mean %.5f max %.3f deg", n,
                      o.k, s.meanDegrees, s.maxDegrees);
        results.push_back({"normals", "estimate_t" + std::to_string(threads), median(tOurs), "pcl",
                           median(tPcl), note});
        s = normals::compareNormals(bn.data(), pn.data(), n);
        std::snprintf(note, sizeof note,
                      "bde::pcl::NormalEstimation on the ::pcl::PointCloud (copy in and out "
                      "included); vs PCL mean %.5f deg",
                      s.meanDegrees);
        results.push_back({"normals", "pcl_dropin_t" + std::to_string(threads), median(tBridge),
                           "pcl", median(tPcl), note});
    }
    // Consistent orientation: nobody to run beside it here (PCL has none).
    std::vector<double> tMst;
    for (int r = 0; r < o.repeat; ++r) {
        std::vector<float> normals = ours.normals;
        auto start = bde::Clock::now();
        normals::orientByMinimumSpanningTree(cloud.positions.data(), n, normals.data());
        tMst.push_back(secondsSince(start));
    }
    char note[120];
    std::snprintf(note, sizeof note,
                  "%zu points, k=10 graph, all threads; PCL has no consistent orientation", n);
    results.push_back({"normals", "orient_mst", median(tMst), "", 0.0, note});
    return results;
}

}  // namespace bde::bench

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The plug-in bde-normals-pcl.so: PCL's NormalEstimationOMP and FLANN's neighbours for
// bde-normals, which loads it only when they are asked for (pcl_peer.h).
#include "pcl_peer.h"

#include <cmath>

#include <flann/flann.hpp>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>

namespace bde::tool {

namespace {

void computePclNormals(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                       std::vector<float>& normals, std::vector<float>& curvature) {
    // Only the finite points go to PCL (its search asserts on NaN and aborts the process);
    // the others get NaN, as BDE gives them.
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<std::size_t> original;
    cloud->reserve(xyz.size() / 3);
    for (std::size_t i = 0; i < xyz.size(); i += 3)
        if (std::isfinite(xyz[i]) && std::isfinite(xyz[i + 1]) && std::isfinite(xyz[i + 2])) {
            cloud->push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
            original.push_back(i / 3);
        }
    normals.assign(xyz.size(), NAN);
    curvature.assign(xyz.size() / 3, NAN);
    if (cloud->size() < 3) return;
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(static_cast<unsigned>(threads));
    ne.setInputCloud(cloud);
    if (k > 0)
        ne.setKSearch(static_cast<int>(std::min(k, cloud->size())));
    else
        ne.setRadiusSearch(radius);
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);
    for (std::size_t j = 0; j < out.size(); ++j) {
        const pcl::Normal& p = out.points[j];
        std::copy_n(&p.normal_x, 3, &normals[3 * original[j]]);
        curvature[original[j]] = p.curvature;
    }
}

void computeFlannNeighbours(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                            std::vector<std::size_t>& offsets,
                            std::vector<std::uint32_t>& neighbours) {
    const std::size_t n = xyz.size() / 3;
    offsets.assign(1, 0);
    neighbours.clear();
    if (n == 0) return;  // FLANN's index crashes on no points
    flann::Matrix<float> data(const_cast<float*>(xyz.data()), n, 3);
    flann::Index<flann::L2_Simple<float>> index(data, flann::KDTreeSingleIndexParams(10));
    index.buildIndex();
    flann::SearchParams params(-1);
    params.cores = threads;
    if (k > 0) {
        std::vector<int> idx(n * k);
        std::vector<float> d(n * k);
        flann::Matrix<int> mi(idx.data(), n, k);
        flann::Matrix<float> md(d.data(), n, k);
        index.knnSearch(data, mi, md, static_cast<int>(k), params);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < k; ++j)
                if (idx[i * k + j] >= 0 && (radius <= 0 || d[i * k + j] < radius * radius))
                    neighbours.push_back(static_cast<std::uint32_t>(idx[i * k + j]));
            offsets.push_back(neighbours.size());
        }
        return;
    }
    std::vector<std::vector<int>> idx;
    std::vector<std::vector<float>> d;
    index.radiusSearch(data, idx, d, radius * radius, params);
    for (std::size_t i = 0; i < n; ++i) {
        for (int j : idx[i]) neighbours.push_back(static_cast<std::uint32_t>(j));
        offsets.push_back(neighbours.size());
    }
}

}  // namespace

}  // namespace bde::tool

// The plug-in's one entry point (see pcl_peer.h).
extern "C" __attribute__((visibility("default"))) const bde::tool::PclPeer bde_normals_pcl_peer = {
    &bde::tool::computePclNormals, &bde::tool::computeFlannNeighbours};

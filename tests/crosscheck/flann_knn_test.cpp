// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The point tree against FLANN's exact KDTreeSingleIndex and PCL's KdTreeFLANN: the same
// neighbours (ties at the k-th distance aside) and bit-identical squared distances, on
// random clouds and on the real clouds of data/.
#include <algorithm>
#include <random>

#include <flann/flann.hpp>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "bde/io/cloud_io.h"
#include "bde/kdtree/point_tree.h"

#include "test_support.h"

namespace bde::kdtree {
namespace {

// Compares one answer: equal distances rank by rank, and the same index set below the
// k-th distance (at it, ties may choose different points).
void expectSameNeighbours(const std::vector<std::uint32_t>& ours, const std::vector<float>& ourD,
                          const std::vector<int>& theirs, const std::vector<float>& theirD) {
    ASSERT_EQ(ours.size(), theirs.size());
    ASSERT_EQ(ourD, theirD);
    if (ourD.empty()) return;
    const float kth = ourD.back();
    std::vector<long> a, b;
    for (std::size_t j = 0; j < ours.size(); ++j) {
        if (ourD[j] < kth) a.push_back(ours[j]);
        if (theirD[j] < kth) b.push_back(theirs[j]);
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
}

void crossCheck(const std::vector<float>& xyz, const std::string& what) {
    SCOPED_TRACE(what);
    const std::size_t n = xyz.size() / 3;
    PointTree tree = buildPointTree(xyz.data(), n);
    // FLANN reads the same array as a row-major n x 3 matrix: no copy.
    flann::Matrix<float> data(const_cast<float*>(xyz.data()), n, 3);
    flann::Index<flann::L2_Simple<float>> flannIndex(data, flann::KDTreeSingleIndexParams(10));
    flannIndex.buildIndex();
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (std::size_t i = 0; i < n; ++i)
        cloud->push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
    pcl::KdTreeFLANN<pcl::PointXYZ> pclTree;
    pclTree.setInputCloud(cloud);

    std::mt19937 rng(5);
    for (int t = 0; t < 200; ++t) {
        const std::size_t qi = rng() % n;
        float q[3] = {xyz[3 * qi], xyz[3 * qi + 1], xyz[3 * qi + 2]};
        if (t % 3 == 0) q[0] += 0.001f;  // off the cloud as well as on it
        for (std::size_t k : {1u, 8u, 16u}) {
            std::size_t m = std::min(k, n);
            std::vector<std::uint32_t> idx(m);
            std::vector<float> d(m);
            ASSERT_EQ(knnSearch(tree, q, k, idx.data(), d.data()), m);

            std::vector<int> fIdx(m);
            std::vector<float> fD(m);
            flann::Matrix<float> query(q, 1, 3);
            flann::Matrix<int> fi(fIdx.data(), 1, m);
            flann::Matrix<float> fd(fD.data(), 1, m);
            flannIndex.knnSearch(query, fi, fd, static_cast<int>(m), flann::SearchParams(-1));
            expectSameNeighbours(idx, d, fIdx, fD);

            std::vector<int> pIdx;
            std::vector<float> pD;
            pclTree.nearestKSearch(pcl::PointXYZ(q[0], q[1], q[2]), static_cast<int>(m), pIdx, pD);
            expectSameNeighbours(idx, d, pIdx, pD);
        }
        // Radius: the same sets as PCL (which passes radius^2 to FLANN).
        const float r = 0.02f * float(t % 5 + 1) * (tree.bounds.sizes().maxCoeff() + 1e-6f);
        std::vector<Neighbor> found;
        radiusSearch(tree, q, r, found);
        std::vector<int> pIdx;
        std::vector<float> pD;
        pclTree.radiusSearch(pcl::PointXYZ(q[0], q[1], q[2]), r, pIdx, pD);
        std::vector<long> a, b(pIdx.begin(), pIdx.end());
        for (const auto& f : found) a.push_back(f.index);
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        EXPECT_EQ(a, b) << "radius " << r;
    }
}

TEST(PointTreeMatchesFlannAndPcl, OnRandomClouds) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<float> uniform, clustered, duplicated, planar, single = {0.5f, 0.25f, 0.125f};
    for (int i = 0; i < 5000; ++i) {
        uniform.insert(uniform.end(), {u(rng), u(rng), u(rng)});
        clustered.insert(clustered.end(),
                         {float(i % 3) + 0.01f * u(rng), 0.01f * u(rng), float(i % 2)});
        duplicated.insert(duplicated.end(), {float(i % 5), 0, float(i % 7)});
        planar.insert(planar.end(), {u(rng), u(rng), 0});
    }
    crossCheck(uniform, "uniform");
    crossCheck(clustered, "clustered");
    crossCheck(duplicated, "duplicated");
    crossCheck(planar, "planar");
    crossCheck(single, "single point");
}

TEST(PointTreeMatchesFlannAndPcl, OnRealClouds) {
    for (const char* name : {"bun0.pcd", "lamppost.pcd", "milk_color.pcd",
                             "table_scene_mug_stereo_textured.pcd", "bun_zipper_res3.ply"}) {
        PointCloud cloud = io::readCloud(test::dataPath(name));  // NaN points dropped
        crossCheck(cloud.positions, name);
    }
}

}  // namespace
}  // namespace bde::kdtree

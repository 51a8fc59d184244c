// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde::pcl::Search against PCL's own pcl::search::KdTree (FLANN): the same answers query
// by query, and the same results from PCL algorithms that take a searcher, run once with
// each (Euclidean cluster extraction, PCL's normal estimation, region growing).
#include <pcl/features/normal_3d.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/region_growing.h>

#include "bde/io/cloud_io.h"
#include "bde/pcl/conversions.h"
#include "bde/pcl/search.h"

#include "test_support.h"
#include "tied_neighbourhoods.h"

namespace bde {
namespace {

using Cloud = ::pcl::PointCloud<::pcl::PointXYZ>;

Cloud::Ptr load(const char* name) {
    Cloud::Ptr cloud(new Cloud);
    pcl::toPcl(io::readCloud(test::dataPath(name)), *cloud);  // NaN points dropped
    return cloud;
}

std::vector<float> xyzOf(const Cloud& cloud) {
    std::vector<float> xyz;
    for (const auto& p : cloud) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    return xyz;
}

TEST(PclSearch, AnswersEveryQueryAsPclsKdTree) {
    const Cloud::Ptr cloud = load("bun_zipper.ply");
    ::pcl::search::KdTree<::pcl::PointXYZ> theirs;
    pcl::Search<::pcl::PointXYZ> ours;
    theirs.setInputCloud(cloud);
    ours.setInputCloud(cloud);
    const std::vector<bool> tied = test::tiedNeighbourhoods(xyzOf(*cloud), 10);
    ::pcl::Indices a, b;
    std::vector<float> da, db;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < cloud->size(); i += 13) {
        const auto& q = (*cloud)[i];
        ASSERT_EQ(theirs.nearestKSearch(q, 10, a, da), ours.nearestKSearch(q, 10, b, db));
        if (!tied[i]) {
            ASSERT_EQ(a, b) << "point " << i;
            ASSERT_EQ(da, db) << "point " << i;
            ++compared;
        }
        theirs.radiusSearch(q, 0.003, a, da);
        ours.radiusSearch(q, 0.003, b, db);
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        ASSERT_EQ(a, b) << "radius, point " << i;
    }
    EXPECT_GT(compared, cloud->size() / 13 * 9 / 10);
    // A query with NaN finds nothing; max_nn keeps the closest.
    ::pcl::PointXYZ nan(std::nanf(""), 0, 0);
    EXPECT_EQ(ours.nearestKSearch(nan, 5, b, db), 0);
    EXPECT_EQ(ours.radiusSearch((*cloud)[0], 0.01, b, db, 3), 3);
    EXPECT_TRUE(std::is_sorted(db.begin(), db.end()));
}

TEST(PclSearch, OverIndicesReturnsCloudIndices) {
    const Cloud::Ptr cloud = load("bun_zipper_res3.ply");
    ::pcl::IndicesPtr odd(new ::pcl::Indices);
    for (int i = 1; i < int(cloud->size()); i += 2) odd->push_back(i);
    ::pcl::search::KdTree<::pcl::PointXYZ> theirs;
    pcl::Search<::pcl::PointXYZ> ours;
    theirs.setInputCloud(cloud, odd);
    ours.setInputCloud(cloud, odd);
    ::pcl::Indices a, b;
    std::vector<float> da, db;
    for (int i : {0, 2, 100, 1000}) {
        theirs.radiusSearch((*cloud)[i], 0.01, a, da);
        ours.radiusSearch((*cloud)[i], 0.01, b, db);
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        EXPECT_EQ(a, b) << i;
        for (int j : b) EXPECT_EQ(j % 2, 1);
    }
}

// The clusters as sorted index lists, sorted: comparable whatever order they come in.
std::vector<::pcl::Indices> canonical(std::vector<::pcl::PointIndices> clusters) {
    std::vector<::pcl::Indices> out;
    for (auto& c : clusters) {
        std::sort(c.indices.begin(), c.indices.end());
        out.push_back(c.indices);
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(PclSearch, EuclideanClustersAreExactlyPcls) {
    const Cloud::Ptr cloud = load("table_scene_mug_stereo_textured.pcd");
    auto clusters = [&](const ::pcl::search::Search<::pcl::PointXYZ>::Ptr& tree) {
        ::pcl::EuclideanClusterExtraction<::pcl::PointXYZ> ec;
        ec.setClusterTolerance(0.01);
        ec.setMinClusterSize(50);
        ec.setInputCloud(cloud);
        ec.setSearchMethod(tree);
        std::vector<::pcl::PointIndices> out;
        ec.extract(out);
        return canonical(out);
    };
    const auto theirs = clusters(std::make_shared<::pcl::search::KdTree<::pcl::PointXYZ>>());
    const auto ours = clusters(std::make_shared<pcl::Search<::pcl::PointXYZ>>());
    EXPECT_GT(theirs.size(), 2u);
    EXPECT_EQ(ours, theirs);
}

// PCL's own estimators given our searcher: the same neighbours in the same order, so
// the same bits (tied neighbourhoods aside), with one thread and with OpenMP.
TEST(PclSearch, PclsNormalEstimationGivesTheSameBitsOnIt) {
    const Cloud::Ptr cloud = load("bun_zipper.ply");
    const std::vector<bool> tied = test::tiedNeighbourhoods(xyzOf(*cloud), 16);
    auto normals = [&](auto& ne, const ::pcl::search::Search<::pcl::PointXYZ>::Ptr& tree) {
        ne.setInputCloud(cloud);
        ne.setSearchMethod(tree);
        ne.setKSearch(16);
        ::pcl::PointCloud<::pcl::Normal> out;
        ne.compute(out);
        return out;
    };
    ::pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> single;
    ::pcl::NormalEstimationOMP<::pcl::PointXYZ, ::pcl::Normal> omp(2);
    const auto theirs = normals(single, std::make_shared<::pcl::search::KdTree<::pcl::PointXYZ>>());
    const auto ours = normals(single, std::make_shared<pcl::Search<::pcl::PointXYZ>>());
    const auto oursOmp = normals(omp, std::make_shared<pcl::Search<::pcl::PointXYZ>>());
    ASSERT_EQ(ours.size(), theirs.size());
    std::size_t same = 0, compared = 0;
    for (std::size_t i = 0; i < theirs.size(); ++i) {
        if (tied[i]) continue;
        ++compared;
        const auto &a = theirs[i], &b = ours[i], &c = oursOmp[i];
        same += a.normal_x == b.normal_x && a.normal_y == b.normal_y && a.normal_z == b.normal_z &&
                a.curvature == b.curvature && b.normal_x == c.normal_x &&
                b.curvature == c.curvature;
    }
    EXPECT_EQ(same, compared);
}

TEST(PclSearch, RegionGrowingIsExactlyPcls) {
    const Cloud::Ptr cloud = load("bun_zipper.ply");
    ::pcl::PointCloud<::pcl::Normal>::Ptr normals(new ::pcl::PointCloud<::pcl::Normal>);
    ::pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setKSearch(16);
    ne.compute(*normals);
    auto regions = [&](const ::pcl::search::Search<::pcl::PointXYZ>::Ptr& tree) {
        ::pcl::RegionGrowing<::pcl::PointXYZ, ::pcl::Normal> rg;
        rg.setMinClusterSize(30);
        rg.setSearchMethod(tree);
        rg.setNumberOfNeighbours(20);
        rg.setInputCloud(cloud);
        rg.setInputNormals(normals);
        rg.setSmoothnessThreshold(float(6.0 / 180.0 * M_PI));
        rg.setCurvatureThreshold(0.05f);
        std::vector<::pcl::PointIndices> out;
        rg.extract(out);
        return canonical(out);
    };
    const auto theirs = regions(std::make_shared<::pcl::search::KdTree<::pcl::PointXYZ>>());
    const auto ours = regions(std::make_shared<pcl::Search<::pcl::PointXYZ>>());
    EXPECT_GT(theirs.size(), 2u);
    EXPECT_EQ(ours, theirs);
}

}  // namespace
}  // namespace bde

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Our normals against PCL's NormalEstimation (same k, r = 0, centroid centring: the same
// maths) on the real clouds, and against the Stanford bunny's mesh normals, with PCL's
// error at the same k as the bar to clear.
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "bde/io/cloud_io.h"
#include "bde/kdtree/point_tree.h"
#include "bde/normals/compare.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

#include "test_support.h"
#include "tied_neighbourhoods.h"

namespace bde::normals {
namespace {

struct PclNormals {
    std::vector<float> normals, curvature;
};

PclNormals pclNormals(const std::vector<float>& xyz, int k) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (std::size_t i = 0; i < xyz.size(); i += 3)
        cloud->push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setKSearch(k);
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);
    PclNormals r;
    for (const auto& p : out.points) {
        r.normals.insert(r.normals.end(), {p.normal_x, p.normal_y, p.normal_z});
        r.curvature.push_back(p.curvature);
    }
    return r;
}

TEST(NormalsMatchPcl, OnTheRealClouds) {
    for (const char* name :
         {"bun0.pcd", "lamppost.pcd", "milk_color.pcd", "noisy_slice_displaced.pcd",
          "table_scene_mug_stereo_textured.pcd", "bun_zipper_res3.ply"}) {
        SCOPED_TRACE(name);
        PointCloud cloud = io::readCloud(test::dataPath(name));
        const std::size_t n = cloud.size();
        NormalOptions o;
        o.k = 16;
        NormalResult ours = estimateNormals(cloud.positions.data(), n, o);
        PclNormals theirs = pclNormals(cloud.positions, 16);
        // Leave out the points with tied neighbourhoods (NaN them in both).
        const std::vector<bool> tied = test::tiedNeighbourhoods(cloud.positions, 16);
        std::size_t ties = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (tied[i]) {
                ++ties;
                for (int a = 0; a < 3; ++a)
                    ours.normals[3 * i + a] = theirs.normals[3 * i + a] = NAN;
            }
        EXPECT_LT(ties, n / 10) << "too many ties for a meaningful comparison";
        AngleStatistics s = compareNormals(ours.normals.data(), theirs.normals.data(), n);
        EXPECT_GE(s.compared, (n - ties) * 99 / 100);
        EXPECT_LT(s.meanDegrees, 0.01) << "mean " << s.meanDegrees << " max " << s.maxDegrees;
        double worst = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (!tied[i] && std::isfinite(theirs.curvature[i]) && std::isfinite(ours.curvature[i]))
                worst = std::max(worst, double(std::abs(theirs.curvature[i] - ours.curvature[i])));
        EXPECT_LT(worst, 1e-4);
        std::printf(
            "%s: %zu points, %zu with tied neighbourhoods left out; mean %.5f max %.4f degrees, "
            "curvature within %.2g\n",
            name, n, ties, s.meanDegrees, s.maxDegrees, worst);
    }
}

// Area-weighted face normals at each vertex (outwards, as the mesh is wound).
std::vector<float> meshNormals(const pcl::PolygonMesh& mesh, const std::vector<float>& xyz) {
    std::vector<double> acc(xyz.size(), 0.0);
    for (const auto& poly : mesh.polygons) {
        if (poly.vertices.size() != 3) continue;
        const auto a = poly.vertices[0], b = poly.vertices[1], c = poly.vertices[2];
        Eigen::Vector3d pa(xyz[3 * a], xyz[3 * a + 1], xyz[3 * a + 2]);
        Eigen::Vector3d pb(xyz[3 * b], xyz[3 * b + 1], xyz[3 * b + 2]);
        Eigen::Vector3d pc(xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2]);
        Eigen::Vector3d fn = (pb - pa).cross(pc - pa);  // length: twice the area
        for (auto v : {a, b, c})
            for (int k = 0; k < 3; ++k) acc[3 * v + k] += fn[k];
    }
    std::vector<float> out(xyz.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::size_t v = 0; v < xyz.size() / 3; ++v) {
        Eigen::Vector3d n(acc[3 * v], acc[3 * v + 1], acc[3 * v + 2]);
        if (n.norm() > 0)
            for (int k = 0; k < 3; ++k) out[3 * v + k] = float(n[k] / n.norm());
    }
    return out;
}

TEST(NormalsMatchPcl, BunnyAgainstItsMeshAtLeastAsWellAsPcl) {
    pcl::PolygonMesh mesh;
    ASSERT_EQ(pcl::io::loadPLYFile(test::dataPath("bun_zipper.ply"), mesh), 0);
    PointCloud cloud = io::readCloud(test::dataPath("bun_zipper.ply"));
    ASSERT_EQ(cloud.size(), 35947u);
    const std::size_t n = cloud.size();
    std::vector<float> truth = meshNormals(mesh, cloud.positions);
    NormalOptions o;
    o.k = 16;
    NormalResult ours = estimateNormals(cloud.positions.data(), n, o);
    PclNormals theirs = pclNormals(cloud.positions, 16);
    AngleStatistics sOurs = compareNormals(ours.normals.data(), truth.data(), n);
    AngleStatistics sPcl = compareNormals(theirs.normals.data(), truth.data(), n);
    EXPECT_LE(sOurs.meanDegrees, sPcl.meanDegrees + 1e-3);
    EXPECT_LT(sOurs.meanDegrees, 10.0) << sOurs.meanDegrees;  // a sanity bound
    // Consistent orientation: every normal outwards, as the mesh's (docs/architecture.md).
    orientByMinimumSpanningTree(cloud.positions.data(), n, ours.normals.data());
    AngleStatistics oriented = compareNormals(ours.normals.data(), truth.data(), n);
    EXPECT_EQ(oriented.signDisagreement, 0.0) << oriented.signDisagreement;
    std::printf(
        "bunny k=16: ours mean %.3f median %.3f, PCL mean %.3f; MST sign disagreement %.4f\n",
        sOurs.meanDegrees, sOurs.medianDegrees, sPcl.meanDegrees, oriented.signDisagreement);
}

TEST(NormalsMatchPcl, OnAnalyticSurfaces) {
    // The sphere of the unit tests: PCL shows the same PCA tilt.
    std::vector<float> xyz;
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (std::size_t i = 0; i < 5000; ++i) {
        double y = 1 - 2 * (i + 0.5) / 5000, rr = std::sqrt(1 - y * y), phi = golden * i;
        xyz.insert(xyz.end(), {float(rr * std::cos(phi)), float(y), float(rr * std::sin(phi))});
    }
    NormalResult ours = estimateNormals(xyz.data(), 5000, {});
    PclNormals theirs = pclNormals(xyz, 16);
    EXPECT_LT(compareNormals(ours.normals.data(), theirs.normals.data(), 5000).meanDegrees, 0.01);
}

}  // namespace
}  // namespace bde::normals

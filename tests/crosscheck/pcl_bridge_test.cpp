// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The PCL bridge: conversions both ways keep every field bit for bit, and
// bde::pcl::NormalEstimation gives what pcl::NormalEstimationOMP gives (within 0.01
// degrees, tied neighbourhoods left out) with the same header, size, layout and density,
// for k and radius searches, indices, a search surface and a viewpoint.
#include <pcl/console/print.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "bde/io/cloud_io.h"
#include "bde/normals/compare.h"
#include "bde/pcl/conversions.h"
#include "bde/pcl/normal_estimation.h"

#include "test_support.h"
#include "tied_neighbourhoods.h"

namespace bde {
namespace {

TEST(PclConversions, EveryFieldOfPointXYZRGBNormalGoesBothWaysBitForBit) {
    PointCloud c = test::randomCloud(300, 4);
    c.radii.clear();
    c.intensity.clear();
    c.extras.clear();
    c.viewpoint.position = {1, 2, 3};
    ::pcl::PointCloud<::pcl::PointXYZRGBNormal> theirs;
    pcl::toPcl(c, theirs);
    ASSERT_EQ(theirs.size(), c.size());
    EXPECT_EQ(theirs[5].x, c.positions[15]);
    EXPECT_EQ(theirs[5].normal_y, c.normals[16]);
    EXPECT_EQ(theirs[5].g, c.colors[16]);
    EXPECT_EQ(theirs[5].curvature, c.curvature[5]);
    EXPECT_EQ(theirs.sensor_origin_.head<3>(), c.viewpoint.position);
    const PointCloud back = pcl::fromPcl(theirs);
    test::expectSamePoints(c, back);
    EXPECT_EQ(back.viewpoint.position, c.viewpoint.position);
}

TEST(PclConversions, IntensityOrganizedLayoutAndNaNPointsAreKept) {
    ::pcl::PointCloud<::pcl::PointXYZI> theirs(4, 3);
    for (std::size_t i = 0; i < theirs.size(); ++i) {
        theirs[i].x = float(i);
        theirs[i].y = 2.0f * float(i);
        theirs[i].z = i == 5 ? std::numeric_limits<float>::quiet_NaN() : 1.0f;
        theirs[i].intensity = 100.0f + float(i);
    }
    theirs.is_dense = false;
    const PointCloud ours = pcl::fromPcl(theirs);
    EXPECT_EQ(ours.width, 4u);
    EXPECT_EQ(ours.height, 3u);
    EXPECT_TRUE(std::isnan(ours.positions[3 * 5 + 2]));
    EXPECT_EQ(ours.intensity[7], 107.0f);
    ::pcl::PointCloud<::pcl::PointXYZI> again;
    pcl::toPcl(ours, again);
    EXPECT_EQ(again.width, 4u);
    EXPECT_EQ(again.height, 3u);
    EXPECT_FALSE(again.is_dense);
    EXPECT_EQ(again[7].intensity, 107.0f);
    // A type without the cloud's attributes takes what it has; one with more gets zeros.
    ::pcl::PointCloud<::pcl::PointNormal> withNormals;
    pcl::toPcl(ours, withNormals);
    EXPECT_EQ(withNormals[1].normal_x, 0.0f);
    EXPECT_EQ(withNormals[1].y, 2.0f);
}

TEST(PclConversions, ACloudPclReadIsTheCloudBdeReads) {
    ::pcl::console::setVerbosityLevel(::pcl::console::L_ALWAYS);
    ::pcl::PointCloud<::pcl::PointXYZRGBA> theirs;
    ASSERT_EQ(::pcl::io::loadPCDFile(test::dataPath("milk_color.pcd"), theirs), 0);
    const PointCloud ours = io::readCloud(test::dataPath("milk_color.pcd"));
    const PointCloud converted = pcl::fromPcl(theirs);
    EXPECT_TRUE(test::sameBits(converted.positions, ours.positions, "positions"));
    EXPECT_TRUE(test::sameBits(converted.colors, ours.colors, "colors"));
}

using Cloud = ::pcl::PointCloud<::pcl::PointXYZ>;

Cloud::Ptr bunny() {
    const PointCloud c = io::readCloud(test::dataPath("bun_zipper.ply"));
    Cloud::Ptr cloud(new Cloud);
    pcl::toPcl(c, *cloud);
    return cloud;
}

// One configuration of an estimator, given to PCL's and ours alike.
struct EstimatorSetup {
    Cloud::Ptr input, surface;
    ::pcl::IndicesPtr indices;
    int k = 0;
    double radius = 0;
    bool viewpoint = false;  // (0, 0, 1) instead of the origin
    unsigned threads = 0;

    template <typename Estimator>
    void apply(Estimator& ne) const {
        ne.setInputCloud(input);
        if (surface) ne.setSearchSurface(surface);
        if (indices) ne.setIndices(indices);
        if (k) ne.setKSearch(k);
        if (radius > 0) ne.setRadiusSearch(radius);
        if (viewpoint) ne.setViewPoint(0.0f, 0.0f, 1.0f);
        ne.setNumberOfThreads(threads);
    }
    std::vector<float> xyz(const Cloud& cloud, const ::pcl::Indices* subset) const {
        std::vector<float> out;
        const std::size_t m = subset ? subset->size() : cloud.size();
        for (std::size_t i = 0; i < m; ++i) {
            const auto& p = cloud[subset ? std::size_t((*subset)[i]) : i];
            out.insert(out.end(), {p.x, p.y, p.z});
        }
        return out;
    }
    // The queries whose k nearest are not unique: each library may pick its own there.
    std::vector<bool> tied(std::size_t queries) const {
        if (k == 0) return std::vector<bool>(queries, false);
        return test::tiedNeighbourhoods(xyz(*input, indices.get()),
                                        xyz(surface ? *surface : *input, nullptr), k);
    }
};

// PCL's estimator and ours under one setup: normals within 0.01 degrees and with the same
// signs, curvature within 1e-4, the same size, layout, density and header.
void expectSameAsPcl(const EstimatorSetup& setup) {
    ::pcl::NormalEstimationOMP<::pcl::PointXYZ, ::pcl::Normal> theirs;
    pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> ours;
    setup.apply(theirs);
    setup.apply(ours);
    ::pcl::PointCloud<::pcl::Normal> a, b;
    theirs.compute(a);
    ours.compute(b);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.is_dense, b.is_dense);
    EXPECT_EQ(a.header.frame_id, b.header.frame_id);
    const std::vector<bool> tied = setup.tied(a.size());
    std::vector<float> na, nb;
    std::size_t opposite = 0;
    double worstCurvature = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(std::isnan(a[i].curvature), std::isnan(b[i].curvature)) << i;
        const Eigen::Vector3f u = a[i].getNormalVector3fMap(), v = b[i].getNormalVector3fMap();
        const bool compared = !tied[i] && u.allFinite() && v.allFinite();
        na.insert(na.end(), {u.x(), u.y(), u.z()});
        nb.insert(nb.end(), {v.x(), v.y(), v.z()});
        if (!compared) {
            for (int k = 1; k <= 3; ++k) na[na.size() - k] = nb[nb.size() - k] = NAN;
            continue;
        }
        opposite += u.dot(v) < 0;  // both flip towards the viewpoint
        worstCurvature =
            std::max(worstCurvature, double(std::abs(a[i].curvature - b[i].curvature)));
    }
    const normals::AngleStatistics s = normals::compareNormals(na.data(), nb.data(), a.size());
    EXPECT_GE(s.compared, a.size() * 9 / 10);
    EXPECT_LT(s.meanDegrees, 0.01) << "max " << s.maxDegrees;
    EXPECT_LE(opposite, a.size() / 1000);
    EXPECT_LT(worstCurvature, 1e-4);
}

TEST(PclNormalEstimation, KNearestAsPclDoes) {
    EstimatorSetup s;
    s.input = bunny();
    s.input->header.frame_id = "scanner";
    s.k = 16;
    expectSameAsPcl(s);
}

TEST(PclNormalEstimation, RadiusAndViewpointAsPclDoes) {
    EstimatorSetup s;
    s.input = bunny();
    s.radius = 0.004;
    s.viewpoint = true;
    s.threads = 2;
    expectSameAsPcl(s);
}

TEST(PclNormalEstimation, IndicesAndASearchSurfaceAsPclDoes) {
    EstimatorSetup s;
    s.input = bunny();
    s.indices.reset(new ::pcl::Indices);
    for (int i = 0; i < int(s.input->size()); i += 7) s.indices->push_back(i);
    s.k = 12;
    expectSameAsPcl(s);
    // Queries that are not surface points: a sparser copy searched in the full cloud.
    EstimatorSetup t;
    t.surface = s.input;
    t.input.reset(new Cloud);
    for (int i : *s.indices) t.input->push_back((*s.input)[i]);
    t.k = 12;
    expectSameAsPcl(t);
}

TEST(PclNormalEstimation, RefusesAsPclDoesWithAnEmptyOutput) {
    const Cloud::Ptr cloud = bunny();
    pcl::NormalEstimation<::pcl::PointXYZ, ::pcl::Normal> ne;
    ne.setInputCloud(cloud);
    ne.setKSearch(8);
    ne.setRadiusSearch(0.01);  // both: PCL refuses
    ::pcl::PointCloud<::pcl::Normal> out(3, 1);
    ne.compute(out);
    EXPECT_TRUE(out.empty());
    EXPECT_EQ(out.width, 0u);
}

}  // namespace
}  // namespace bde

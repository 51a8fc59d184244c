// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Every long computation reports how far it is (bde/core/progress.h) and gives the same
// answer, bit for bit, with or without a Progress: normals (tree and brute force), MST
// orientation, spacing radii, the SAH tree, building a render scene (each phase), and
// rendering.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "bde/kdtree/surfel_radius.h"
#include "bde/kdtree/surfel_tree.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "progress_record.h"

namespace bde {
namespace {

using test::expectProgressContract;
using test::ProgressRecord;
using test::recordInto;
using test::reportsMidway;

// A wavy height field of side x side points (not a grid's ties: jittered).
std::vector<float> wavySurface(int side) {
    std::vector<float> xyz;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) {
            const float x = i + 0.31f * std::sin(7.3f * j), y = j + 0.29f * std::cos(5.1f * i);
            xyz.insert(xyz.end(), {x, y, 3 * std::sin(0.2f * x) * std::cos(0.15f * y)});
        }
    return xyz;
}

TEST(Progress, NormalEstimationReportsAndGivesTheSameNormals) {
    const std::vector<float> xyz = wavySurface(200);
    const std::size_t n = xyz.size() / 3;
    for (const auto backend :
         {normals::SearchBackend::KdTree, normals::SearchBackend::BruteForce}) {
        const bool brute = backend == normals::SearchBackend::BruteForce;
        const std::size_t m = brute ? 6000 : n;  // brute force is O(n^2)
        normals::NormalOptions o;
        o.backend = backend;
        const normals::NormalResult quiet = normals::estimateNormals(xyz.data(), m, o);
        ProgressRecord r;
        o.progress = recordInto(r);
        const normals::NormalResult reported = normals::estimateNormals(xyz.data(), m, o);
        expectProgressContract(r, brute ? "brute force" : "tree");
        EXPECT_TRUE(reportsMidway(r));
        EXPECT_EQ(std::memcmp(quiet.normals.data(), reported.normals.data(), 12 * m), 0);
    }
}

TEST(Progress, MinimumSpanningTreeOrientationReportsAndOrientsTheSame) {
    const std::vector<float> xyz = wavySurface(200);
    const std::size_t n = xyz.size() / 3;
    const normals::NormalResult fitted = normals::estimateNormals(xyz.data(), n, {});
    std::vector<float> quiet = fitted.normals, reported = fitted.normals;
    normals::orientByMinimumSpanningTree(xyz.data(), n, quiet.data());
    ProgressRecord r;
    normals::MstOptions o;
    o.progress = recordInto(r);
    normals::orientByMinimumSpanningTree(xyz.data(), n, reported.data(), o);
    expectProgressContract(r, "mst");
    EXPECT_TRUE(reportsMidway(r));
    EXPECT_EQ(quiet, reported);
}

TEST(Progress, SpacingRadiiAndTheSahTreeReportAndBuildTheSame) {
    const std::vector<float> xyz = wavySurface(200);
    const std::size_t n = xyz.size() / 3;
    ProgressRecord radiiRecord, treeRecord;
    kdtree::RadiusOptions ro;
    ro.progress = recordInto(radiiRecord);
    const std::vector<float> radii = kdtree::estimateSurfelRadii(xyz.data(), n, ro);
    expectProgressContract(radiiRecord, "radii");
    EXPECT_TRUE(reportsMidway(radiiRecord));
    EXPECT_EQ(radii, kdtree::estimateSurfelRadii(xyz.data(), n));

    const normals::NormalResult fitted = normals::estimateNormals(xyz.data(), n, {});
    const SurfelView view{xyz.data(), fitted.normals.data(), radii.data(), 0.0f,
                          n,          SurfelShape::Disc};
    const kdtree::SurfelTree quiet = kdtree::buildSurfelTree(view);
    const kdtree::SurfelTree reported = kdtree::buildSurfelTree(view, {}, recordInto(treeRecord));
    expectProgressContract(treeRecord, "SAH tree");
    EXPECT_TRUE(reportsMidway(treeRecord));
    EXPECT_EQ(quiet.indices, reported.indices);
    ASSERT_EQ(quiet.nodes.size(), reported.nodes.size());
    EXPECT_EQ(std::memcmp(quiet.nodes.data(), reported.nodes.data(), 8 * quiet.nodes.size()), 0);
}

// A cloud without normals or radii in a Monte Carlo scene: every phase of building runs.
TEST(Progress, BuildingAndRenderingReportEachPhaseAndRenderTheSameImage) {
    PointCloud cloud;
    cloud.positions = wavySurface(120);
    cloud.width = std::uint32_t(cloud.size());
    SceneDesc scene;
    scene.objects.resize(1);
    scene.camera.position = {60, 60, 150};
    scene.camera.lookAt = {60, 60, 0};
    scene.render.width = 64;
    scene.render.height = 48;
    scene.render.illumination = RenderSettings::Illumination::MonteCarlo;
    scene.render.samples = 4;
    render::BuildReport quietReport, report;
    const render::RenderScene quiet = render::buildRenderScene(scene, {cloud}, quietReport);
    ProgressRecord normalsRecord, radiiRecord, treeRecord, renderRecord;
    const render::BuildProgress phases{recordInto(normalsRecord), recordInto(radiiRecord),
                                       recordInto(treeRecord)};
    const render::RenderScene built =
        render::buildRenderScene(scene, {cloud}, report, nullptr, phases);
    expectProgressContract(normalsRecord, "normals");
    expectProgressContract(radiiRecord, "radii");
    expectProgressContract(treeRecord, "tree");
    EXPECT_EQ(built.normals(), quiet.normals());
    EXPECT_EQ(built.radii(), quiet.radii());

    render::RenderStats stats;
    const Image a = render::renderImage(quiet, scene, stats);
    const Image b = render::renderImage(built, scene, stats, recordInto(renderRecord));
    expectProgressContract(renderRecord, "render");
    EXPECT_TRUE(reportsMidway(renderRecord));
    EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Progress, PhasesThatDoNotHappenAreNeverReported) {
    PointCloud cloud;
    cloud.positions = wavySurface(30);
    cloud.normals.assign(cloud.positions.size(), 0.0f);
    for (std::size_t i = 0; i < cloud.size(); ++i) cloud.normals[3 * i + 2] = 1;
    cloud.radii.assign(cloud.size(), 0.5f);
    cloud.width = std::uint32_t(cloud.size());
    SceneDesc scene;
    scene.objects.resize(1);
    ProgressRecord normalsRecord, radiiRecord;
    render::BuildReport report;
    render::buildRenderScene(scene, {cloud}, report, nullptr,
                             {recordInto(normalsRecord), recordInto(radiiRecord), {}});
    EXPECT_TRUE(normalsRecord.fractions.empty()) << "normals came from the cloud";
    EXPECT_TRUE(radiiRecord.fractions.empty()) << "radii came from the cloud";
}

}  // namespace
}  // namespace bde

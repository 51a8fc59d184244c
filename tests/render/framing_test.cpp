// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// BDE's one framing rule (render::frameCamera): a box framed tightly, and an organized
// scan seen from its own depth camera, so that a render at the sensor's size puts every
// point at its own column and row.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"
#include "bde/render/camera.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "depth_image.h"
#include "test_support.h"

namespace bde::render {
namespace {

const std::string kTable = test::dataPath("table_scene_mug_stereo_textured.pcd");

TEST(Framing, ABoxFitsEveryCornerTightly) {
    const Eigen::AlignedBox3f box(Eigen::Vector3f(-1, -0.5f, -0.2f),
                                  Eigen::Vector3f(3, 1.5f, 0.6f));
    CameraDesc base;
    base.angleY = 40;
    PointCloud unposed, posed;
    posed.viewpoint.orientation = Eigen::Quaternionf(0, 1, 0, 0);
    for (const PointCloud* scan : {&unposed, &posed}) {
        const CameraDesc c = frameCamera(base, box, 640, 480, scan);
        const Camera camera(c, 640, 480);
        const Eigen::Vector3f f = (c.lookAt - c.position).normalized();
        const Eigen::Vector3f r = f.cross(c.up).normalized(), u = r.cross(f);
        const float tanX = std::tan(camera.angleX() * float(M_PI) / 360),
                    tanY = std::tan(camera.angleY() * float(M_PI) / 360);
        float widest = 0;
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3f v =
                box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k)) - c.position;
            const float depth = v.dot(f);
            EXPECT_GT(depth, c.hither);
            EXPECT_LT(depth, c.yon);
            const float x = std::abs(v.dot(r)) / (depth * tanX),
                        y = std::abs(v.dot(u)) / (depth * tanY);
            EXPECT_LE(x, 1.0f);
            EXPECT_LE(y, 1.0f);
            widest = std::max({widest, x, y});
        }
        EXPECT_NEAR(widest, 1 / 1.05f, 1e-3f);  // the 5% margin, no more
    }
    // A posed sensor: seen along its +z with its -y up.
    const CameraDesc c = frameCamera(base, box, 640, 480, &posed);
    EXPECT_TRUE((c.lookAt - c.position).normalized().isApprox(Eigen::Vector3f(0, 0, -1), 1e-5f));
    EXPECT_TRUE(c.up.isApprox(Eigen::Vector3f(0, 1, 0), 1e-5f));
}

// The largest angle (radians, small) between the ray through the centre of a point's own pixel
// and the direction to the point, over the valid points of a grid.
double worstRayAngle(const PointCloud& grid, const CameraDesc& c, int width, int height) {
    const Camera camera(c, width, height);
    const double sx = double(width) / grid.width, sy = double(height) / grid.height;
    double worst = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (isInvalidPoint(grid, i)) continue;
        const float px = float(sx * (i % grid.width + 0.5)),
                    py = float(sy * (i / grid.width + 0.5));
        const Eigen::Vector3f toPoint = (grid.position(i) - c.position).normalized();
        // The sine, which floats keep where the cosine is 1 to their precision.
        worst = std::max(worst, double(camera.ray(px, py).direction.cross(toPoint).norm()));
    }
    return worst;
}

TEST(Framing, EachPointOfASensorsImageIsOnTheRayOfItsOwnPixel) {
    // Off-centre principal point, unequal focal lengths, a pose: the lens shift and both
    // angles carry them all.
    Pinhole lens{150.0, 160.0, 71.3, 42.8, 160, 100, {}};
    const Viewpoint pose{
        {0.5f, 1, -2},
        Eigen::Quaternionf(Eigen::AngleAxisf(0.9f, Eigen::Vector3f(0, 1, 0.3f).normalized()))};
    lens.pose = pose;
    PointCloud grid = test::depthImage(lens, 5);
    grid.pinhole = grid.fitPinhole();
    ASSERT_TRUE(grid.pinhole);
    const CameraDesc c = frameCamera({}, grid.bounds(), 160, 100, &grid);
    EXPECT_TRUE(c.position.isApprox(pose.position));
    EXPECT_TRUE(c.up.isApprox(pose.orientation * Eigen::Vector3f(0, -1, 0), 1e-5f));
    EXPECT_NE(c.shift.x(), 0);
    EXPECT_NE(c.shift.y(), 0);
    // A hundredth of a pixel, at most, off its own pixel's centre.
    EXPECT_LT(worstRayAngle(grid, c, 160, 100), 0.01 / lens.fx);
    // At twice the size the rays still pass through the points.
    EXPECT_LT(worstRayAngle(grid, frameCamera({}, grid.bounds(), 320, 200, &grid), 320, 200),
              0.01 / lens.fx);
    // An image of another aspect shows all of the sensor's image.
    const CameraDesc wide = frameCamera({}, grid.bounds(), 400, 100, &grid);
    const Camera camera(wide, 400, 100);
    const Eigen::Vector3f forward = (wide.lookAt - wide.position).normalized();
    const Eigen::Vector3f right = forward.cross(wide.up).normalized();
    const float tanX = std::tan(camera.angleX() * float(M_PI) / 360),
                tanY = std::tan(camera.angleY() * float(M_PI) / 360);
    const float larger = 2 * tanX;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (isInvalidPoint(grid, i)) continue;
        const Eigen::Vector3f d = grid.position(i) - wide.position;
        const float depth = d.dot(forward);
        EXPECT_LE(std::abs(d.dot(right) / depth - wide.shift.x() * larger), tanX * 1.0001f);
        EXPECT_LE(std::abs(d.dot(wide.up) / depth - wide.shift.y() * larger), tanY * 1.0001f);
    }
}

TEST(Framing, TheBundledTableScanIsSeenFromItsCamera) {
    // Read as every tool reads it: invalid points dropped, the pinhole fitted before.
    io::ReadReport report;
    const PointCloud cloud = io::readCloud(kTable, {}, &report);
    ASSERT_FALSE(cloud.isOrganized());
    ASSERT_TRUE(cloud.pinhole && report.pinhole);
    EXPECT_EQ(cloud.pinhole->width, 640u);
    EXPECT_NEAR(cloud.pinhole->fx, 964.36, 0.01);
    EXPECT_NEAR(cloud.pinhole->cy, 223.36, 0.01);  // 16 rows above the centre
    // A streamed read (bde-info) fits the same.
    struct Ignore : io::ChunkConsumer {
        void begin(const io::StreamInfo&) override {}
        void chunk(const PointCloud&) override {}
    } ignore;
    const io::ReadReport streamed = io::streamCloud(kTable, {}, ignore, 50000);
    ASSERT_TRUE(streamed.pinhole);
    EXPECT_EQ(streamed.pinhole->fx, report.pinhole->fx);
    EXPECT_EQ(streamed.pinhole->cy, report.pinhole->cy);
    const CameraDesc c = frameCamera({}, cloud.bounds(), 640, 480, &cloud);
    EXPECT_EQ(c.position, Eigen::Vector3f::Zero());
    EXPECT_TRUE((c.lookAt - c.position).normalized().isApprox(Eigen::Vector3f(0, 0, 1)));
    EXPECT_TRUE(c.up.isApprox(Eigen::Vector3f(0, -1, 0)));
    // An orthographic camera frames the box, along the depth camera's axes too.
    CameraDesc orthographic;
    orthographic.model = CameraDesc::Model::Orthographic;
    const CameraDesc o = frameCamera(orthographic, cloud.bounds(), 640, 480, &cloud);
    EXPECT_TRUE((o.lookAt - o.position).normalized().isApprox(Eigen::Vector3f(0, 0, 1)));
    EXPECT_TRUE(o.up.isApprox(Eigen::Vector3f(0, -1, 0), 1e-5f));
}

TEST(Framing, AnUnlitRenderOfTheTableScanAtItsSizeIsItsDepthImage) {
    io::ReadOptions keep;
    keep.keepInvalid = true;
    const PointCloud grid = io::readCloud(kTable, keep);
    ASSERT_TRUE(grid.isOrganized());
    SceneDesc scene = sceneOfCloud(kTable, SurfelShape::Disc, std::nullopt);
    scene.render.width = int(grid.width);
    scene.render.height = int(grid.height);
    scene.render.illumination = RenderSettings::Illumination::Unlit;
    scene.render.threads = 2;
    const std::vector<PointCloud> clouds{io::readCloud(kTable)};
    BuildReport built;
    const RenderScene surfels = buildRenderScene(scene, clouds, built);
    scene.camera = automaticCamera(scene, surfels, clouds);
    RenderStats stats;
    ImagePasses passes;
    renderImage(surfels, scene, stats, {}, &passes);
    // A valid point is where it should be when a pixel within one of its own shows its
    // distance (to 1%): the surfel in front there is the point's own, or one beside it.
    std::size_t valid = 0, placed = 0;
    const int w = int(grid.width), h = int(grid.height);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (isInvalidPoint(grid, i)) continue;
        ++valid;
        const float distance = grid.position(i).norm();
        const int col = int(i % grid.width), row = int(i / grid.width);
        bool found = false;
        for (int y = std::max(0, row - 1); y <= std::min(h - 1, row + 1) && !found; ++y)
            for (int x = std::max(0, col - 1); x <= std::min(w - 1, col + 1) && !found; ++x)
                found =
                    std::abs(passes.depth[std::size_t(y) * w + x] - distance) < 0.01f * distance;
        placed += found;
    }
    EXPECT_GT(double(placed) / double(valid), 0.99) << placed << " of " << valid;
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Rendering a crop of the image (what bde-render --crop and --tile do): every pixel and
// every pass of the crop equals the whole render's bit for bit, for both cameras, each
// illumination, adaptive sampling and the emission split, and crops that do not fit the
// image, or would be denoised alone, are refused.
#include <algorithm>

#include "bde/core/error.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "render_support.h"

namespace bde::render {
namespace {

constexpr int kWidth = 37, kHeight = 29;  // not multiples of the renderer's 16-pixel tiles

// A floor of discs (z = 0, [-1, 1]^2, facing +z) under a small emissive lamp facing down,
// seen obliquely so that the floor, the lamp and the background all show.
std::vector<PointCloud> floorAndLamp() {
    PointCloud floor;
    for (int i = -20; i <= 20; ++i)
        for (int j = -20; j <= 20; ++j) {
            floor.positions.insert(floor.positions.end(), {i * 0.05f, j * 0.05f, 0.0f});
            floor.normals.insert(floor.normals.end(), {0.0f, 0.0f, 1.0f});
        }
    floor.width = std::uint32_t(floor.positions.size() / 3);
    PointCloud lamp;
    lamp.positions = {0.0f, 0.0f, 0.6f};
    lamp.normals = {0.0f, 0.0f, -1.0f};
    lamp.radii = {0.15f};
    lamp.width = 1;
    return {floor, lamp};
}

SceneDesc sceneFor(CameraDesc::Model model, RenderSettings::Illumination illumination) {
    SceneDesc scene;
    scene.objects.resize(2);
    Material lamp;
    lamp.diffuse = Eigen::Vector3f::Zero();
    lamp.emission = Eigen::Vector3f::Constant(4);
    scene.objects[1].material = lamp;
    scene.camera.position = {0.3f, -1.6f, 1.2f};
    scene.camera.lookAt = {0, 0, 0.2f};
    scene.camera.angleY = 50;
    scene.camera.model = model;
    scene.camera.orthoWidth = 2.5f;
    scene.lights.push_back({{0.5f, 0.5f, 1.0f}, {1, 1, 1}});
    RenderSettings& r = scene.render;
    r.width = kWidth;
    r.height = kHeight;
    r.illumination = illumination;
    r.antialias = true;
    r.samples = 6;
    r.maxDepth = 2;
    r.sampleEmitters = true;
    r.adaptive = true;
    r.minSamples = 2;
    r.noiseThreshold = 0.2f;
    r.threads = 2;
    return scene;
}

struct Rendered {
    Image image;
    ImagePasses passes;
};

Rendered renderOf(const RenderScene& built, const SceneDesc& scene) {
    Rendered out;
    RenderStats stats;
    out.image = renderImage(built, scene, stats, {}, &out.passes);
    return out;
}

// Value v of pixel (x, y) of a whole image's channel equals value v of the crop's pixel.
template <class T>
void expectCropOf(const std::vector<T>& whole, const std::vector<T>& crop, const PixelRect& r,
                  int values, const char* what) {
    ASSERT_EQ(crop.size(), std::size_t(r.width()) * r.height() * values) << what;
    int differing = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x)
            for (int v = 0; v < values; ++v)
                differing +=
                    whole[(std::size_t(y) * kWidth + x) * values + v] !=
                    crop[(std::size_t(y - r.y0) * r.width() + std::size_t(x - r.x0)) * values + v];
    EXPECT_EQ(differing, 0) << what;
}

void expectCrop(const Rendered& whole, const Rendered& crop, const PixelRect& r) {
    ASSERT_EQ(crop.image.width, r.width());
    ASSERT_EQ(crop.image.height, r.height());
    expectCropOf(whole.image.rgb, crop.image.rgb, r, 3, "image");
    expectCropOf(whole.passes.albedo.rgb, crop.passes.albedo.rgb, r, 3, "albedo");
    expectCropOf(whole.passes.normal.rgb, crop.passes.normal.rgb, r, 3, "normal");
    expectCropOf(whole.passes.emission.rgb, crop.passes.emission.rgb, r, 3, "emission");
    expectCropOf(whole.passes.depth, crop.passes.depth, r, 1, "depth");
    expectCropOf(whole.passes.samples, crop.passes.samples, r, 1, "samples");
    expectCropOf(whole.passes.variance, crop.passes.variance, r, 1, "variance");
}

// The scene exercises what a crop could get wrong: the lamp seen directly, the
// background, and (Monte Carlo) pixels that adaptive sampling stopped early.
void expectEverythingShows(const Rendered& whole, RenderSettings::Illumination illumination) {
    const auto& e = whole.passes.emission.rgb;
    const auto& d = whole.passes.depth;
    const auto& n = whole.passes.samples;
    EXPECT_GT(*std::max_element(e.begin(), e.end()), 1.0f) << "the lamp";
    EXPECT_EQ(*std::max_element(d.begin(), d.end()), ImagePasses::kNoDepth) << "the background";
    EXPECT_LT(*std::min_element(d.begin(), d.end()), 3.0f) << "the floor";
    if (illumination == RenderSettings::Illumination::MonteCarlo) {
        EXPECT_LT(*std::min_element(n.begin(), n.end()), *std::max_element(n.begin(), n.end()))
            << "adaptive stops";
    }
}

TEST(Crop, EveryPixelAndPassOfACropIsTheWholeRendersBitForBit) {
    const std::vector<PointCloud> clouds = floorAndLamp();
    const std::vector<PixelRect> crops = {
        {0, 0, kWidth, kHeight}, {5, 3, 22, 20}, {0, 0, 1, 1}, {36, 28, 37, 29}, {17, 0, 37, 29}};
    for (auto model : {CameraDesc::Model::Perspective, CameraDesc::Model::Orthographic})
        for (auto illumination :
             {RenderSettings::Illumination::MonteCarlo, RenderSettings::Illumination::Hard}) {
            SceneDesc scene = sceneFor(model, illumination);
            BuildReport report;
            const RenderScene built = buildRenderScene(scene, clouds, report);
            const Rendered whole = renderOf(built, scene);
            expectEverythingShows(whole, illumination);
            for (const PixelRect& r : crops) {
                SCOPED_TRACE(::testing::Message()
                             << "model " << int(model) << ", illumination " << int(illumination)
                             << ", crop " << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1);
                scene.render.crop = r;
                scene.render.threads = 1;  // and on another thread count
                expectCrop(whole, renderOf(built, scene), r);
                scene.render.crop.reset();
                scene.render.threads = 2;
            }
        }
}

TEST(Crop, TheBandsOfAnImageTileItExactly) {
    for (int count : {1, 2, 3, 7, 29}) {
        int next = 0;
        for (int i = 0; i < count; ++i) {
            const PixelRect band = imageBand(kWidth, kHeight, i, count);
            EXPECT_EQ(band.x0, 0);
            EXPECT_EQ(band.x1, kWidth);
            EXPECT_EQ(band.y0, next);
            EXPECT_GE(band.height(), kHeight / count);
            EXPECT_LE(band.height(), kHeight / count + 1);
            next = band.y1;
        }
        EXPECT_EQ(next, kHeight) << count << " bands";
    }
}

TEST(Crop, ACropOutsideTheImageOrOneToDenoiseAloneIsRefused) {
    SceneDesc scene =
        sceneFor(CameraDesc::Model::Perspective, RenderSettings::Illumination::MonteCarlo);
    BuildReport report;
    const RenderScene built = buildRenderScene(scene, floorAndLamp(), report);
    RenderStats stats;
    for (const PixelRect& r : {PixelRect{0, 0, kWidth + 1, 4}, PixelRect{-1, 0, 4, 4},
                               PixelRect{3, 3, 3, 9}, PixelRect{0, 5, 4, 2}}) {
        scene.render.crop = r;
        try {
            renderImage(built, scene, stats);
            ADD_FAILURE() << "crop " << r.x0 << "," << r.y0 << "," << r.x1 << "," << r.y1;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("expected x0,y0,x1,y1 with 0 <= x0 < x1 <= 37"),
                      std::string::npos)
                << e.what();
        }
    }
    scene.render.crop = PixelRect{0, 0, 8, 8};
    scene.render.denoise = true;
    try {
        renderImage(built, scene, stats);
        ADD_FAILURE() << "a denoised crop";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("denoise the assembled image"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace bde::render

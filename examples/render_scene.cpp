// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Renders a scene file (docs/scene-xml.md) to an image, as bde-render does without its
// options: read the scene and its clouds, build the surfels and their tree, trace.
//   render_scene SCENE.xml OUT.png
#include <cstdio>
#include <vector>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_xml.h"
#include "bde/render/renderer.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: render_scene SCENE.xml OUT.png\n");
        return 1;
    }
    try {
        bde::SceneDesc scene = bde::io::readScene(argv[1]);
        std::vector<bde::PointCloud> clouds;
        for (const bde::SceneObjectDesc& object : scene.objects)
            clouds.push_back(bde::io::readCloud(object.path));  // paths are resolved
        bde::render::BuildReport report;
        const bde::render::RenderScene built = bde::render::buildRenderScene(scene, clouds, report);
        if (scene.camera.automatic)  // no <camera>: frame the surfels as bde-render does
            scene.camera = bde::render::automaticCamera(scene, built, clouds);
        bde::render::RenderStats stats;
        const bde::Image image = bde::render::renderImage(built, scene, stats);
        bde::io::writeImage(image, argv[2]);  // .png or .pfm
        std::printf("%zu surfels, %dx%d pixels, %zu rays in %.2f s\n", report.surfels, image.width,
                    image.height, stats.rays(), stats.seconds);
    } catch (const bde::Error& e) {
        std::fprintf(stderr, "render_scene: %s\n", e.what());
        return 2;
    }
    return 0;
}

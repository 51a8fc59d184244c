// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bde/render/camera.h"

namespace bde::render {

namespace {

std::string triple(const Eigen::Vector3f& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%g %g %g", v.x(), v.y(), v.z());
    return text;
}

// True when some surfel centre lies between the clipping planes within the field of view
// (its disc could still reach in from outside: this errs on the side of no warning).
bool anySurfelInView(const RenderScene& scene, const SceneDesc& desc) {
    const CameraDesc& c = desc.camera;
    const Camera camera(c, desc.render.width, desc.render.height);
    const Eigen::Vector3f forward = (c.lookAt - c.position).normalized();
    const Eigen::AlignedBox2f image(
        Eigen::Vector2f::Zero(),
        Eigen::Vector2f(float(desc.render.width), float(desc.render.height)));
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const Eigen::Map<const Eigen::Vector3f> p(&scene.positions()[3 * i]);
        const float depth = (p - c.position).dot(forward), r = scene.radii()[i];
        if (depth + r < c.hither || depth - r > c.yon) continue;
        if (camera.orthographic()) return true;  // the splatting pass clips by itself
        // No bounds: the surfel reaches the camera's plane, and could show anywhere.
        const std::optional<Eigen::AlignedBox2f> bounds = camera.imageBounds(p, r);
        if (!bounds || bounds->intersects(image)) return true;
    }
    return false;
}

}  // namespace

std::vector<std::string> sceneWarnings(const RenderScene& scene, const SceneDesc& desc) {
    std::vector<std::string> out;
    const RenderSettings& rs = desc.render;
    const bool emits = std::any_of(scene.materials().begin(), scene.materials().end(),
                                   [](const Material& m) { return m.emission.maxCoeff() > 0; });
    if (rs.illumination == RenderSettings::Illumination::Hard && scene.lights().empty() && !emits &&
        rs.ambient.maxCoeff() <= 0)
        out.push_back(
            "hard illumination with no light, no emission and no ambient: the image "
            "will be black (add a <light>, an l_path file, emission or ambient)");
    if (scene.size() == 0) {
        out.push_back("no surfels to render (every cloud empty, or no normal could be estimated)");
    } else if (!anySurfelInView(scene, desc)) {
        const Eigen::AlignedBox3f box = surfelBounds(scene);
        out.push_back("no surfel is in front of the camera (camera at " +
                      triple(desc.camera.position) + " looking at " + triple(desc.camera.lookAt) +
                      "; the surfels lie in [" + triple(box.min()) + "] .. [" + triple(box.max()) +
                      "])");
    }
    return out;
}

std::vector<std::string> imageWarnings(const Image& image) {
    const bool black =
        std::all_of(image.rgb.begin(), image.rgb.end(), [](float v) { return !(v > 0); });
    if (black && !image.rgb.empty()) return {"every pixel is black"};
    return {};
}

}  // namespace bde::render

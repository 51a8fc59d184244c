// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rendering a built scene into a linear RGB image: unlit (point colours), hard (point
// lights with shadow rays, Phong, ambient, emission) or Monte Carlo path tracing with
// next-event estimation, over OpenMP image tiles; the same seed gives the same image
// whatever the thread count. The light transport is docs/scene-xml.md's.

#include <cstddef>
#include <functional>

#include "bde/core/image.h"
#include "bde/core/scene.h"
#include "bde/render/render_scene.h"

namespace bde::render {

struct RenderStats {
    std::size_t cameraRays = 0, shadowRays = 0, bounceRays = 0;
    double seconds = 0;
    std::size_t rays() const { return cameraRays + shadowRays + bounceRays; }
};

/// Called now and then from the calling thread with the finished fraction in [0, 1].
using Progress = std::function<void(double)>;

/// Renders `scene` with the camera and settings of `desc` (exposure applied). Throws
/// UsageError for settings it cannot honour.
Image renderImage(const RenderScene& scene, const SceneDesc& desc, RenderStats& stats,
                  const Progress& progress = {});

}  // namespace bde::render

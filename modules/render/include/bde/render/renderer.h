// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rendering a built scene into a linear RGB image: unlit (point colours), hard (point
// lights with shadow rays, Phong, ambient, emission) or Monte Carlo path tracing with
// next-event estimation, over OpenMP image tiles; the same seed gives the same image
// whatever the thread count. The light transport is docs/scene-xml.md's.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "bde/core/image.h"
#include "bde/core/progress.h"
#include "bde/core/scene.h"
#include "bde/render/render_scene.h"

namespace bde::render {

struct RenderStats {
    std::size_t cameraRays = 0, shadowRays = 0, bounceRays = 0;
    double seconds = 0;
    std::size_t rays() const { return cameraRays + shadowRays + bounceRays; }
};

/// Renders `scene` with the camera and settings of `desc` (exposure applied), reporting
/// the fraction of image tiles done to `progress`, and fills `passes` (when given) with
/// the first-hit albedo, normal, depth, sample count and variance of every pixel (see
/// ImagePasses). With denoise in montecarlo the image is render::denoise's and
/// passes->noisy the estimate before it.
/// Throws UsageError for settings it cannot honour.
Image renderImage(const RenderScene& scene, const SceneDesc& desc, RenderStats& stats,
                  const Progress& progress = {}, ImagePasses* passes = nullptr);

}  // namespace bde::render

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

/// Ray queries answered by another tracer over the same surfels (bde-bench's Embree
/// discs), so that it traces exactly the renderer's paths. Both calls must return what
/// kdtree::closestHit / anyHit would: the nearest hit in (tMin, tMax) other than surfel
/// `ignore` (UINT32_MAX: none), and whether there is any.
class RayQueries {
  public:
    virtual ~RayQueries();
    virtual std::optional<Hit> closest(const Ray& ray, float tMin, float tMax,
                                       std::uint32_t ignore) const = 0;
    virtual bool occluded(const Ray& ray, float tMin, float tMax, std::uint32_t ignore) const = 0;
};

/// renderImage with every ray traced by `queries` instead of the scene's tree: one
/// virtual call per ray, for measuring, not for production renders.
Image renderImage(const RenderScene& scene, const SceneDesc& desc, const RayQueries& queries,
                  RenderStats& stats, const Progress& progress = {});

}  // namespace bde::render

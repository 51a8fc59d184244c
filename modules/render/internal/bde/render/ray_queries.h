// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The bench's hook into the renderer (built in the tree, never installed): the renderer's
// very paths traced by another tracer, so that bde-bench compares tracers on equal work.

#include <cstdint>
#include <optional>

#include "bde/geometry/surfels.h"
#include "bde/render/renderer.h"

namespace bde::render {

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

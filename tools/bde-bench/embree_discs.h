// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Embree 3's oriented disc points over the same surfels as BDE's tree: the peer that
// bde-bench rays measures against. Owns its device and scene (released however the case
// ends) and answers the renderer's RayQueries, so that it can trace the renderer's paths.

#ifdef BDE_HAVE_EMBREE

#include <memory>

#include <embree3/rtcore.h>

#include "bde/geometry/surfels.h"
#include "bde/render/ray_queries.h"

namespace bde::bench {

class EmbreeDiscs final : public render::RayQueries {
  public:
    /// Builds Embree's BVH over `surfels` (discs); buildSeconds() says how long it took.
    explicit EmbreeDiscs(const SurfelView& surfels);
    double buildSeconds() const { return buildSeconds_; }

    /// Nearest hit in (tMin, tMax), leaving out surfel `ignore` (an intersection filter,
    /// as BDE's tree leaves out the surfel a ray starts on).
    std::optional<Hit> closest(const Ray& ray, float tMin, float tMax,
                               std::uint32_t ignore) const override;
    bool occluded(const Ray& ray, float tMin, float tMax, std::uint32_t ignore) const override;

  private:
    std::unique_ptr<RTCDeviceTy, void (*)(RTCDevice)> device_{nullptr, rtcReleaseDevice};
    std::unique_ptr<RTCSceneTy, void (*)(RTCScene)> scene_{nullptr, rtcReleaseScene};
    double buildSeconds_ = 0;
};

}  // namespace bde::bench

#endif

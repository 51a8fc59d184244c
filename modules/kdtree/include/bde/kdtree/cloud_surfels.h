// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The surfels of a cloud: its positions and normals as discs or spheres, with radii from
// the cloud's own radius field, else one given radius, else estimated from the spacing.
// bde-kdbuild and bde-render make them the same way, so that a saved tree's hash matches.

#include <optional>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/kdtree/surfels.h"

namespace bde::kdtree {

/// A SurfelView over a cloud plus the radii it had to compute. Move-only: the view points
/// into the cloud and into `radii`.
struct CloudSurfels {
    SurfelView view;
    std::vector<float> radii;  ///< estimated radii (empty when the cloud or a number gave them)
    const char* radiusSource = "";  ///< "cloud", "given" or "auto", for reports

    CloudSurfels() = default;
    CloudSurfels(CloudSurfels&&) = default;
    CloudSurfels& operator=(CloudSurfels&&) = default;
    CloudSurfels(const CloudSurfels&) = delete;
    CloudSurfels& operator=(const CloudSurfels&) = delete;
};

/// The surfels of `cloud` (which must outlive the result). `radius`: a fixed radius, or
/// nullopt for auto; a cloud with a radius field uses that instead. Throws InputError
/// naming `name` if discs are asked for and the cloud has no normals.
CloudSurfels surfelsOf(const PointCloud& cloud, SurfelShape shape, std::optional<float> radius,
                       const std::string& name);

}  // namespace bde::kdtree

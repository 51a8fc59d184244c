// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/kdtree/cloud_surfels.h"

#include "bde/core/error.h"
#include "bde/kdtree/surfel_radius.h"

namespace bde::kdtree {

CloudSurfels surfelsOf(const PointCloud& cloud, SurfelShape shape, std::optional<float> radius,
                       const std::string& name) {
    if (shape == SurfelShape::Disc && !cloud.hasNormals() && !cloud.empty())
        throw InputError(ErrorLocation{name, -1, -1, "normals"},
                         "disc surfels need normals and the cloud has none (estimate them with "
                         "bde-normals, or use spheres)");
    if (radius && !(*radius > 0)) throw UsageError("the surfel radius must be positive");
    CloudSurfels s;
    s.view.centers = cloud.positions.data();
    s.view.normals = cloud.hasNormals() ? cloud.normals.data() : nullptr;
    s.view.count = cloud.size();
    s.view.shape = shape;
    if (cloud.hasRadii()) {
        s.view.radii = cloud.radii.data();
        s.radiusSource = "cloud";
    } else if (radius) {
        s.view.uniformRadius = *radius;
        s.radiusSource = "given";
    } else {
        s.radii = estimateSurfelRadii(cloud.positions.data(), cloud.size());
        s.view.radii = s.radii.data();
        s.radiusSource = "auto";
    }
    return s;
}

}  // namespace bde::kdtree

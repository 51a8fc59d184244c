// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The clouds of a scene, read one way for every tool that makes its surfels (bde-render,
// bde-kdbuild), so that a tree built by one fits the scene the other renders.

#include <cstddef>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/core/scene.h"
#include "bde/io/cloud_io.h"

namespace bde::tool {

/// One cloud per scene object, in order, with invalid points dropped; adds their count to
/// `dropped` when given. Each object's reading is its share of `progress`.
inline std::vector<PointCloud> readSceneClouds(const SceneDesc& scene,
                                               std::size_t* dropped = nullptr,
                                               const Progress& progress = {}) {
    std::vector<PointCloud> clouds;
    const double objects = double(scene.objects.size());
    for (const auto& object : scene.objects) {
        io::ReadReport report;
        io::ReadOptions options;
        const double k = double(clouds.size());
        options.progress = progressPart(progress, k / objects, (k + 1) / objects);
        clouds.push_back(io::readCloud(object.path, options, &report));
        if (dropped) *dropped += report.invalidDropped;
    }
    return clouds;
}

}  // namespace bde::tool

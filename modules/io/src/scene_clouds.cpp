// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/scene_clouds.h"

#include <utility>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

namespace bde::io {

std::vector<PointCloud> readSceneClouds(const SceneDesc& scene,
                                        std::vector<std::optional<PointCloud>> given,
                                        std::size_t* dropped, const Progress& progress) {
    if (!given.empty() && given.size() != scene.objects.size())
        throw InternalError("readSceneClouds: one given cloud (or none) per object expected");
    std::vector<PointCloud> clouds;
    const double objects = double(scene.objects.size());
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        ReadReport report;
        if (!given.empty() && given[k]) {
            clouds.push_back(std::move(*given[k]));
            report.invalidDropped = removeInvalidPoints(clouds.back());
        } else {
            ReadOptions options;
            options.progress = progressPart(progress, double(k) / objects, double(k + 1) / objects);
            clouds.push_back(readCloud(scene.objects[k].path, options, &report));
        }
        if (dropped) *dropped += report.invalidDropped;
    }
    return clouds;
}

}  // namespace bde::io

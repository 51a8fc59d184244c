// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The clouds of a scene, read one way by everything that makes its surfels (bde-render,
// bde-kdbuild, Python's bde.render), so that a tree built by one fits the scene another
// renders.

#include <cstddef>
#include <optional>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/core/scene.h"

namespace bde::io {

/// One cloud per object of `scene`, in order, with invalid points dropped (as readCloud
/// drops them), adding their count to `dropped` when given. An object whose entry in
/// `given` holds a cloud (one already in memory, such as a Python scene's) takes that
/// cloud instead of reading its path; `given` is empty or one entry per object. Each
/// object's reading is its share of `progress`. Throws what readCloud throws.
std::vector<PointCloud> readSceneClouds(const SceneDesc& scene,
                                        std::vector<std::optional<PointCloud>> given = {},
                                        std::size_t* dropped = nullptr,
                                        const Progress& progress = {});

}  // namespace bde::io

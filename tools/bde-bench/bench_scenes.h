// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Scenes the render benchmarks share: the demo room, and closed scenes of any size, where
// every path bounces to its last vertex (no ray escapes to the sky).

#include <string>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/scene.h"

namespace bde::bench {

/// The demo room as scenes/cornell_mc.xml (in `scenes`) describes it, with the bunny of
/// `data` given its normals as the demo gives them (bde-normals -k 16 --orient mst); the
/// objects' clouds are appended to `clouds`, in the scene's order.
SceneDesc demoRoom(const std::string& scenes, const std::string& data,
                   std::vector<PointCloud>& clouds);

/// The camera inside a closed sphere shell (radius 1) of n overlapping disc surfels
/// facing inwards (radius twice the spacing), all of them emissive (0.5) and diffuse
/// (0.5), with a point light off the centre: Monte Carlo, depth 4.
SceneDesc closedSphere(std::size_t n, std::vector<PointCloud>& clouds);

/// A closed box room (3 x 2.5 x 4) of about n disc surfels on a jittered grid over its six
/// walls, facing inwards, coloured walls left and right, an emissive patch on the ceiling
/// sampled directly (sample_emitters), the camera inside: Monte Carlo, depth 4.
SceneDesc closedRoom(std::size_t n, std::vector<PointCloud>& clouds);

}  // namespace bde::bench

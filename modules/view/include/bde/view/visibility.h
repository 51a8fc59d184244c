// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Which points a view can show. A W x H image of square points shows at most W x H of
// them, whatever the cloud's size; the rest lose every pixel they cover to a nearer one.
// bde-view finds those few on the CPU (a depth buffer of point ids, as the GPU's depth
// test would resolve it) and hands only them to VTK: Mesa's llvmpipe transforms vertices
// on one thread (about 3 million points a second here), so drawing 10 million points
// would take 3 s a frame, the visible million a third of that.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace bde::view {

/// One cloud's points as the view sees them: world = positions + shift.
struct VisibilityInput {
    const float* positions = nullptr;  ///< 3 * count floats
    std::size_t count = 0;
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
};

/// For every pixel of a width x height image, the nearest point whose pointSize x
/// pointSize pixel square covers its centre, after `worldToClip` (OpenGL clip space:
/// points outside -w <= z <= w are clipped; beyond the sides only their squares are). Ties go to
/// the later point, as a depth test of GL_LEQUAL drawing the clouds in order would. Returns per
/// cloud the ascending indices of the points that win at least one pixel.
std::vector<std::vector<std::uint32_t>> visiblePoints(const std::vector<VisibilityInput>& clouds,
                                                      const Eigen::Matrix4d& worldToClip, int width,
                                                      int height, float pointSize);

}  // namespace bde::view

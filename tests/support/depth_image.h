// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An organized cloud that is exactly a pinhole's depth image, for the tests of the pinhole
// fit and of the framing that uses it.

#include <cmath>

#include "bde/core/point_cloud.h"

namespace bde::test {

/// The image of a wavy surface (depths 1.7 to 2.3) through `lens`, in the frame its pose
/// gives (cloud coordinates = pose applied to the camera's), point i at column i % width
/// and row i / width; every `holeEvery`-th point a hole (NaN), as depth cameras leave them.
inline PointCloud depthImage(const Pinhole& lens, std::size_t holeEvery = 7) {
    PointCloud cloud;
    cloud.width = lens.width;
    cloud.height = lens.height;
    cloud.viewpoint = lens.pose;
    for (std::uint32_t row = 0; row < lens.height; ++row)
        for (std::uint32_t col = 0; col < lens.width; ++col) {
            const double z = 2 + 0.3 * std::sin(0.2 * col) * std::cos(0.3 * row);
            Eigen::Vector3f p(float((col - lens.cx) / lens.fx * z),
                              float((row - lens.cy) / lens.fy * z), float(z));
            p = lens.pose.orientation * p + lens.pose.position;
            if ((row * lens.width + col) % holeEvery == 3) p.setConstant(NAN);
            cloud.positions.insert(cloud.positions.end(), {p.x(), p.y(), p.z()});
        }
    return cloud;
}

}  // namespace bde::test

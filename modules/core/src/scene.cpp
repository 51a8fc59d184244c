// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/scene.h"

#include <algorithm>
#include <string>

#include "bde/core/error.h"

namespace bde {
namespace {

std::optional<float> lerp(const std::optional<float>& a, const std::optional<float>& b, float t) {
    if (a && b) return *a + t * (*b - *a);
    return t < 1 ? a : b;
}

}  // namespace

CameraDesc cameraAtFrame(const std::vector<CameraKey>& path, int frame) {
    if (path.empty()) throw InternalError("cameraAtFrame: no keys");
    if (frame < path.front().frame || frame > path.back().frame)
        throw UsageError("frame " + std::to_string(frame) + ": the camera path runs from frame " +
                         std::to_string(path.front().frame) + " to " +
                         std::to_string(path.back().frame));
    // The last key at or before the frame, and the one after it.
    const auto after = std::upper_bound(path.begin(), path.end(), frame,
                                        [](int f, const CameraKey& k) { return f < k.frame; });
    const CameraKey& a = *(after - 1);
    if (after == path.end() || a.frame == frame) return a.camera;
    const CameraKey& b = *after;
    const float t = float(frame - a.frame) / float(b.frame - a.frame);
    CameraDesc c = a.camera;
    c.position = a.camera.position + t * (b.camera.position - a.camera.position);
    c.lookAt = a.camera.lookAt + t * (b.camera.lookAt - a.camera.lookAt);
    c.up = a.camera.up + t * (b.camera.up - a.camera.up);
    c.hither = a.camera.hither + t * (b.camera.hither - a.camera.hither);
    c.yon = a.camera.yon + t * (b.camera.yon - a.camera.yon);
    c.angleX = lerp(a.camera.angleX, b.camera.angleX, t);
    c.angleY = lerp(a.camera.angleY, b.camera.angleY, t);
    c.orthoWidth = a.camera.orthoWidth + t * (b.camera.orthoWidth - a.camera.orthoWidth);
    c.shift = a.camera.shift + t * (b.camera.shift - a.camera.shift);
    const Eigen::Vector3f view = c.lookAt - c.position;
    if (view.norm() == 0 || c.up.cross(view).norm() == 0)
        throw UsageError("frame " + std::to_string(frame) +
                         ": between the keys the camera looks along its up vector or at "
                         "itself; add a key in between");
    return c;
}

}  // namespace bde

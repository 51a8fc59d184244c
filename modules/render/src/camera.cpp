// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/camera.h"

#include <cmath>

#include "bde/core/error.h"

namespace bde::render {

namespace {
constexpr float kDegrees = float(M_PI) / 180.0f;
}

Camera::Camera(const CameraDesc& desc, int width, int height)
    : desc_(desc), width_(width), height_(height) {
    const Eigen::Vector3f forward = desc.lookAt - desc.position;
    if (forward.norm() == 0) throw UsageError("camera: the point looked at equals the position");
    w_ = forward.normalized();
    u_ = w_.cross(desc.up);
    if (u_.norm() == 0) throw UsageError("camera: the up vector is parallel to the view");
    u_.normalize();
    v_ = u_.cross(w_);
    const float aspect = float(width) / float(height);
    // Given one angle the other follows from the aspect ratio; given both, both hold.
    if (desc.angleX && desc.angleY) {
        tanX_ = std::tan(0.5f * *desc.angleX * kDegrees);
        tanY_ = std::tan(0.5f * *desc.angleY * kDegrees);
    } else if (desc.angleX) {
        tanX_ = std::tan(0.5f * *desc.angleX * kDegrees);
        tanY_ = tanX_ / aspect;
    } else {
        tanY_ = std::tan(0.5f * desc.angleY.value_or(40.0f) * kDegrees);
        tanX_ = tanY_ * aspect;
    }
    angleX_ = 2 * std::atan(tanX_) / kDegrees;
    angleY_ = 2 * std::atan(tanY_) / kDegrees;
    halfWidth_ = 0.5f * desc.orthoWidth;
    halfHeight_ = halfWidth_ / aspect;
}

kdtree::Ray Camera::ray(float px, float py) const {
    const float sx = 2.0f * px / float(width_) - 1.0f;   // -1 left, +1 right
    const float sy = 1.0f - 2.0f * py / float(height_);  // +1 top
    if (desc_.model == CameraDesc::Model::Orthographic)
        return {desc_.position + (sx * halfWidth_) * u_ + (sy * halfHeight_) * v_, w_};
    return {desc_.position, (w_ + (sx * tanX_) * u_ + (sy * tanY_) * v_).normalized()};
}

Eigen::Vector2f Camera::project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f d = p - desc_.position;
    const float sx = d.dot(u_) / halfWidth_, sy = d.dot(v_) / halfHeight_;
    return {(sx + 1) * 0.5f * float(width_), (1 - sy) * 0.5f * float(height_)};
}

void Camera::clip(const kdtree::Ray& ray, float& tMin, float& tMax) const {
    // hither and yon are distances along the viewing direction, so a ray's t range
    // scales with 1 / cos of its angle to it.
    const float c = ray.direction.dot(w_);
    tMin = desc_.hither / c;
    tMax = desc_.yon / c;
}

}  // namespace bde::render

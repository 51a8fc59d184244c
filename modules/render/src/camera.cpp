// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/camera.h"

#include <algorithm>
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

bool Camera::mayBeSeen(const Eigen::Vector3f& p, float r) const {
    const Eigen::Vector3f d = p - desc_.position;
    const float depth = d.dot(w_);
    return std::abs(d.dot(u_)) <= halfWidth_ + r && std::abs(d.dot(v_)) <= halfHeight_ + r &&
           depth >= desc_.hither - r && depth <= desc_.yon + r;
}

std::optional<Eigen::AlignedBox2f> Camera::imageBounds(const Eigen::Vector3f& p, float r) const {
    const Eigen::Vector3f d = p - desc_.position;
    const float x = d.dot(u_), y = d.dot(v_), z = d.dot(w_);
    if (!(z - r > 0)) return std::nullopt;
    Eigen::AlignedBox2f box;
    // The ratios (x +- r) / (z +- r) and (y +- r) / (z +- r) at the box's corners bound
    // those of every point inside it, since z - r > 0.
    for (float dz : {-r, r})
        for (float dx : {-r, r})
            for (float dy : {-r, r}) {
                const float sx = (x + dx) / (z + dz) / tanX_, sy = (y + dy) / (z + dz) / tanY_;
                box.extend(Eigen::Vector2f((sx + 1) * 0.5f * float(width_),
                                           (1 - sy) * 0.5f * float(height_)));
            }
    return box;
}

void Camera::clip(const kdtree::Ray& ray, float& tMin, float& tMax) const {
    // hither and yon are distances along the viewing direction, so a ray's t range
    // scales with 1 / cos of its angle to it.
    const float c = ray.direction.dot(w_);
    tMin = desc_.hither / c;
    tMax = desc_.yon / c;
}

CameraDesc frameCamera(const CameraDesc& base, const Eigen::AlignedBox3f& box, int width,
                       int height, const Viewpoint* sensor) {
    constexpr float kMargin = 1.05f;
    CameraDesc c = base;
    c.automatic = false;
    Eigen::Vector3f forward(0, 0, -1), up(0, 1, 0);
    if (sensor && !sensor->isDefault()) {
        forward = sensor->orientation * Eigen::Vector3f(0, 0, 1);
        up = sensor->orientation * Eigen::Vector3f(0, -1, 0);
    }
    const Eigen::Vector3f right = forward.cross(up).normalized();
    up = right.cross(forward).normalized();
    const Eigen::Vector3f centre =
        box.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Zero()) : Eigen::Vector3f(box.center());
    // Tangents of the half angles as the camera will see them (one angle given: the other
    // from the aspect ratio).
    CameraDesc probe = c;
    probe.position = centre - forward;
    probe.lookAt = centre;
    probe.up = up;
    const Camera camera(probe, width, height);
    const float tanX = std::tan(0.5f * camera.angleX() * kDegrees) / kMargin;
    const float tanY = std::tan(0.5f * camera.angleY() * kDegrees) / kMargin;
    float distance = 0, nearest = 0, farthest = 0;
    for (int corner = 0; corner < 8 && !box.isEmpty(); ++corner) {
        const Eigen::Vector3f rel =
            box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)) - centre;
        // Seen from centre - t forward, a corner is rel.forward + t deep.
        distance = std::max({distance, std::abs(rel.dot(right)) / tanX - rel.dot(forward),
                             std::abs(rel.dot(up)) / tanY - rel.dot(forward)});
        nearest = std::min(nearest, rel.dot(forward));
        farthest = std::max(farthest, rel.dot(forward));
    }
    if (!(distance > 0)) distance = 1;  // one point, or none
    c.position = centre - distance * forward;
    c.lookAt = centre;
    c.up = up;
    c.hither = std::max(1e-4f * distance, 0.5f * (distance + nearest));
    c.yon = 2 * (distance + farthest) + 1e-3f;
    if (c.model == CameraDesc::Model::Orthographic)
        c.orthoWidth = kMargin * 2 * std::max(box.isEmpty() ? 1.0f : box.sizes().maxCoeff(), 1e-6f);
    return c;
}

}  // namespace bde::render

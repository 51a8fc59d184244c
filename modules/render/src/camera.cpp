// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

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
    // The lens shift in the image plane's units: tangents, or world units when
    // orthographic; as fractions of the larger side.
    const bool wide = width >= height;
    const float larger = desc.model == CameraDesc::Model::Orthographic
                             ? 2 * (wide ? halfWidth_ : halfHeight_)
                             : 2 * (wide ? tanX_ : tanY_);
    offsetX_ = desc.shift.x() * larger;
    offsetY_ = desc.shift.y() * larger;
}

Ray Camera::ray(float px, float py) const {
    const float sx = 2.0f * px / float(width_) - 1.0f;   // -1 left, +1 right
    const float sy = 1.0f - 2.0f * py / float(height_);  // +1 top
    if (desc_.model == CameraDesc::Model::Orthographic)
        return {
            desc_.position + (sx * halfWidth_ + offsetX_) * u_ + (sy * halfHeight_ + offsetY_) * v_,
            w_};
    return {desc_.position,
            (w_ + (sx * tanX_ + offsetX_) * u_ + (sy * tanY_ + offsetY_) * v_).normalized()};
}

Eigen::Vector2f Camera::project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f d = p - desc_.position;
    const float sx = (d.dot(u_) - offsetX_) / halfWidth_;
    const float sy = (d.dot(v_) - offsetY_) / halfHeight_;
    return {(sx + 1) * 0.5f * float(width_), (1 - sy) * 0.5f * float(height_)};
}

bool Camera::mayBeSeen(const Eigen::Vector3f& p, float r) const {
    const Eigen::Vector3f d = p - desc_.position;
    const float depth = d.dot(w_);
    return std::abs(d.dot(u_) - offsetX_) <= halfWidth_ + r &&
           std::abs(d.dot(v_) - offsetY_) <= halfHeight_ + r && depth >= desc_.hither - r &&
           depth <= desc_.yon + r;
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
                const float sx = ((x + dx) / (z + dz) - offsetX_) / tanX_;
                const float sy = ((y + dy) / (z + dz) - offsetY_) / tanY_;
                box.extend(Eigen::Vector2f((sx + 1) * 0.5f * float(width_),
                                           (1 - sy) * 0.5f * float(height_)));
            }
    return box;
}

void Camera::clip(const Ray& ray, float& tMin, float& tMax) const {
    // hither and yon are distances along the viewing direction, so a ray's t range
    // scales with 1 / cos of its angle to it.
    const float c = ray.direction.dot(w_);
    tMin = desc_.hither / c;
    tMax = desc_.yon / c;
}

namespace {

// A box's nearest and farthest depth along `forward` from `position` (its corners').
std::pair<float, float> depthRange(const Eigen::AlignedBox3f& box, const Eigen::Vector3f& position,
                                   const Eigen::Vector3f& forward) {
    float nearest = std::numeric_limits<float>::infinity(), farthest = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const float depth =
            (box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)) - position)
                .dot(forward);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    return {nearest, farthest};
}

// From the depth camera itself: its position and axes, its field of view (unless base gives
// one) and principal point (as a lens shift), clipping planes around the box.
CameraDesc fromPinhole(const CameraDesc& base, const Eigen::AlignedBox3f& box, int width,
                       int height, const Pinhole& pinhole) {
    const Viewpoint& pose = pinhole.pose;
    CameraDesc c = base;
    c.automatic = false;
    const Eigen::Vector3f forward = pose.orientation * Eigen::Vector3f(0, 0, 1);
    c.position = pose.position;
    c.up = pose.orientation * Eigen::Vector3f(0, -1, 0);
    const auto [nearest, farthest] = depthRange(box, c.position, forward);
    const float centre = (box.center() - c.position).dot(forward);
    c.lookAt = c.position + (centre > 0 ? centre : 1.0f) * forward;
    c.hither = std::max(1e-4f * farthest, 0.5f * nearest);
    c.yon = 2 * farthest + 1e-3f;
    // The grid spans columns -0.5 .. width - 0.5: tangents of width / 2 fx about the axis.
    const double tanX = pinhole.width / (2 * pinhole.fx), tanY = pinhole.height / (2 * pinhole.fy);
    const auto degrees = [](double tangent) { return float(2 * std::atan(tangent) / kDegrees); };
    if (!base.angleX && !base.angleY) {
        const double aspect = double(width) / height;
        if (std::abs(aspect * pinhole.height / pinhole.width - 1) < 1e-3) {
            c.angleX = degrees(tanX);  // the sensor's own image: both angles hold
            c.angleY = degrees(tanY);
        } else {
            c.angleY = degrees(std::max(tanY, tanX / aspect));  // all of it, pixels square
        }
    }
    // The image centre's tangents off the axis (y up), as fractions of the larger side.
    const Camera camera(c, width, height);
    const double larger = 2 * std::tan(0.5 * (width >= height ? camera.angleX() : camera.angleY()) *
                                       double(kDegrees));
    const double offX = (0.5 * (pinhole.width - 1) - pinhole.cx) / pinhole.fx;
    const double offY = -(0.5 * (pinhole.height - 1) - pinhole.cy) / pinhole.fy;
    c.shift = Eigen::Vector2f(float(offX / larger), float(offY / larger));
    return c;
}

}  // namespace

CameraDesc frameCamera(const CameraDesc& base, const Eigen::AlignedBox3f& box, int width,
                       int height, const PointCloud* scan) {
    if (scan && scan->pinhole && base.model == CameraDesc::Model::Perspective && !box.isEmpty())
        return fromPinhole(base, box, width, height, *scan->pinhole);
    constexpr float kMargin = 1.05f;
    CameraDesc c = base;
    c.automatic = false;
    // The sensor's axes: a depth camera's (an orthographic base), else a viewpoint's.
    Eigen::Vector3f forward(0, 0, -1), up(0, 1, 0);
    const Viewpoint* sensor = !scan                         ? nullptr
                              : scan->pinhole               ? &scan->pinhole->pose
                              : scan->viewpoint.isDefault() ? nullptr
                                                            : &scan->viewpoint;
    if (sensor) {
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

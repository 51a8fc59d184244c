// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The thesis's cameras: a perspective pinhole and an orthographic projection, both as ray
// generators over the image plane (pixel (0, 0) is the top left corner).

#include <optional>

#include <Eigen/Geometry>

#include "bde/core/point_cloud.h"
#include "bde/core/scene.h"
#include "bde/geometry/surfels.h"

namespace bde::render {

class Camera {
  public:
    /// Throws UsageError for a degenerate camera (checked by the scene reader as well).
    Camera(const CameraDesc& desc, int width, int height);

    /// The ray through image position (px, py) in pixels, continuous ([0, width) x
    /// [0, height)); unit direction.
    Ray ray(float px, float py) const;
    /// The ray parameter range between the hither and yon planes for a ray of this camera.
    void clip(const Ray& ray, float& tMin, float& tMax) const;

    /// Orthographic: the image position (pixels) of world point p and the world length of
    /// one pixel, for splatting.
    Eigen::Vector2f project(const Eigen::Vector3f& p) const;
    /// Orthographic: false when a sphere of radius r about p lies wholly outside the view
    /// volume (beside the image, before hither or beyond yon): the thesis's frustum
    /// culling, which the splatting pass applies before it projects a surfel.
    bool mayBeSeen(const Eigen::Vector3f& p, float r) const;
    /// Perspective: a box of image positions (pixels, unclipped) holding the projection of
    /// the sphere of radius r about p (conservatively: of the sphere's bounding box in the
    /// camera's frame), or nullopt when the sphere reaches the camera's plane, from where
    /// it could show anywhere.
    std::optional<Eigen::AlignedBox2f> imageBounds(const Eigen::Vector3f& p, float r) const;
    float pixelSize() const { return 2 * halfWidth_ / float(width_); }
    bool orthographic() const { return desc_.model == CameraDesc::Model::Orthographic; }

    /// Full fields of view in degrees (perspective).
    float angleX() const { return angleX_; }
    float angleY() const { return angleY_; }

  private:
    CameraDesc desc_;
    int width_, height_;
    Eigen::Vector3f w_, u_, v_;  // forward, right, up (orthonormal)
    float tanX_ = 0, tanY_ = 0, angleX_ = 0, angleY_ = 0;
    float halfWidth_ = 0, halfHeight_ = 0;  // orthographic
    float offsetX_ = 0, offsetY_ = 0;       // the lens shift (tangents, or world units)
};

/// The camera that frames a box of a cloud's points: BDE's one framing rule, which
/// bde-render without <camera>, --init, bde-info's suggestion, bde-view's default and the
/// Python module share. Everything of `base` not named here is kept. `scan` is the cloud
/// the box came from, as scanned (not transformed): only its viewpoint and pinhole count.
/// - A scan with a pinhole (an organized depth image, PinholeFit) and a perspective base
///   is seen from its depth camera: where the pinhole's pose puts it, along its +z with
///   its -y up (as depth cameras write their images and pcl_viewer shows them), with its
///   fields of view (both when the image has the sensor's aspect, else the one that shows
///   all of it; base's angles win when given) and its principal point as a lens shift, so
///   that a render at the sensor's size puts each point at its own column and row.
/// - Otherwise the box is framed: seen along the depth camera's +z with its -y up (an
///   orthographic base), or the viewpoint's when the scan has one that is not the
///   default, else from the +z side looking down -z
///   with y up; from the nearest distance on the line through the box's centre at which
///   all 8 corners fit in the field of view (base's angle_y, 40 degrees unless given) with
///   a 5% margin. An unorganized cloud's identity viewpoint says nothing of a sensor (a
///   LAS tile lies wholly in front of its origin too, and would be seen from below).
/// Hither and yon are set around the box.
CameraDesc frameCamera(const CameraDesc& base, const Eigen::AlignedBox3f& box, int width,
                       int height, const PointCloud* scan = nullptr);

}  // namespace bde::render

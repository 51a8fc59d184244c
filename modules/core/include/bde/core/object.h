// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Objects of a scene or cloud file: a name, the thesis's transform and a Phong material.
// Plain values; the points that belong to an object live in PointCloud (by index).

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bde {

/// The thesis's object transform: translate, then rotate about x, y and z (radians), then
/// scale, composed as the thesis's OpenGL calls are: M = T * Rx * Ry * Rz * S, so a point
/// is scaled first and translated last.
struct Transform {
    Eigen::Vector3f translate = Eigen::Vector3f::Zero();
    Eigen::Vector3f rotate = Eigen::Vector3f::Zero();  ///< radians about x, y, z
    Eigen::Vector3f scale = Eigen::Vector3f::Ones();

    /// The object-to-world matrix M = T * Rx * Ry * Rz * S.
    Eigen::Affine3f matrix() const;
    /// True when matrix() is the identity (all defaults).
    bool isIdentity() const;
};

/// Phong material of the thesis (colours are linear RGB in [0, 1]). See docs/scene-xml.md
/// for the BRDF these numbers define.
struct Material {
    Eigen::Vector3f ambient = Eigen::Vector3f::Zero();
    Eigen::Vector3f diffuse = Eigen::Vector3f::Constant(0.8f);
    Eigen::Vector3f specular = Eigen::Vector3f::Zero();
    float phong = 0.0f;                                  ///< Phong exponent
    Eigen::Vector3f emission = Eigen::Vector3f::Zero();  ///< emitted radiance

    bool operator==(const Material& o) const;
};

/// A named part of a cloud with its own transform and material.
struct CloudObject {
    std::string name;
    Transform transform;
    Material material;
};

}  // namespace bde

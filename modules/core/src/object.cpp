// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/object.h"

namespace bde {

Eigen::Affine3f Transform::matrix() const {
    Eigen::Affine3f m = Eigen::Affine3f::Identity();
    m.translate(translate);
    m.rotate(Eigen::AngleAxisf(rotate.x(), Eigen::Vector3f::UnitX()));
    m.rotate(Eigen::AngleAxisf(rotate.y(), Eigen::Vector3f::UnitY()));
    m.rotate(Eigen::AngleAxisf(rotate.z(), Eigen::Vector3f::UnitZ()));
    m.scale(scale);
    return m;
}

bool Transform::isIdentity() const {
    return translate.isZero(0) && rotate.isZero(0) && scale == Eigen::Vector3f::Ones();
}

bool Material::operator==(const Material& o) const {
    return ambient == o.ambient && diffuse == o.diffuse && specular == o.specular &&
           phong == o.phong && emission == o.emission;
}

}  // namespace bde

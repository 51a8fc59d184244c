// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/object.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bde {
namespace {

TEST(Transform, DefaultIsIdentity) {
    Transform t;
    EXPECT_TRUE(t.isIdentity());
    EXPECT_TRUE(t.matrix().matrix().isIdentity(0));
}

TEST(Transform, ScalesThenRotatesThenTranslates) {
    Transform t;
    t.translate = {1, 2, 3};
    t.rotate = {0, 0, float(M_PI / 2)};  // +90 degrees about z: x -> y
    t.scale = {2, 2, 2};
    Eigen::Vector3f p = t.matrix() * Eigen::Vector3f(1, 0, 0);
    EXPECT_NEAR(p.x(), 1.0f, 1e-6f);
    EXPECT_NEAR(p.y(), 4.0f, 1e-6f);
    EXPECT_NEAR(p.z(), 3.0f, 1e-6f);
    EXPECT_FALSE(t.isIdentity());
}

TEST(Transform, RotatesAboutXThenYThenZInTheThesisOrder) {
    // M = T Rx Ry Rz S: Rz acts on the point first.
    Transform t;
    t.rotate = {float(M_PI / 2), 0, float(M_PI / 2)};
    Eigen::Vector3f p = t.matrix() * Eigen::Vector3f(1, 0, 0);
    // Rz: (1,0,0) -> (0,1,0); then Rx: (0,1,0) -> (0,0,1).
    EXPECT_NEAR(p.x(), 0.0f, 1e-6f);
    EXPECT_NEAR(p.y(), 0.0f, 1e-6f);
    EXPECT_NEAR(p.z(), 1.0f, 1e-6f);
}

TEST(Material, DefaultsFollowTheSceneContract) {
    Material m;
    EXPECT_EQ(m.diffuse, Eigen::Vector3f::Constant(0.8f));
    EXPECT_TRUE(m.ambient.isZero(0));
    EXPECT_TRUE(m.specular.isZero(0));
    EXPECT_TRUE(m.emission.isZero(0));
    EXPECT_EQ(m.phong, 0.0f);
}

}  // namespace
}  // namespace bde

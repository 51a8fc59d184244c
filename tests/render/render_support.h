// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the render tests: analytic clouds written as XYZ, bde-render run on a scene
// with PFM output, and the lit plane's closed form (docs/scene-xml.md).
#include <cmath>

#include "bde/io/image_io.h"
#include "bde/render/camera.h"

#include "test_support.h"

namespace bde::render {

using test::TempDir;

inline const std::string kRender = test::toolPath("bde-render");

// A z = 0 plane of discs facing +z on a grid of spacing h over [-half, half]^2.
inline void writePlane(const std::string& path, float half, float h) {
    std::string s;
    const int n = int(std::lround(half / h));
    char line[96];
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            std::snprintf(line, sizeof line, "%.5f %.5f 0 0 0 1\n", i * h, j * h);
            s += line;
        }
    test::writeText(path, s);
}

// Two z = 0 half planes of discs facing +z on a 0.01 grid over [-1, 1]^2: x < 0 into
// left.xyz, x >= 0 into right.xyz (two objects of different materials side by side).
inline void writeHalfPlanes(const TempDir& tmp) {
    std::string left, right;
    char line[64];
    for (int i = -100; i <= 100; ++i)
        for (int j = -100; j <= 100; ++j) {
            std::snprintf(line, sizeof line, "%.3f %.3f 0 0 0 1\n", i * 0.01, j * 0.01);
            (i < 0 ? left : right) += line;
        }
    test::writeText(tmp.file("left.xyz"), left);
    test::writeText(tmp.file("right.xyz"), right);
}

// A Fibonacci sphere of radius r with outward normals.
inline void writeSphere(const std::string& path, std::size_t n, float r) {
    std::string s;
    const double golden = M_PI * (3 - std::sqrt(5.0));
    char line[160];
    for (std::size_t i = 0; i < n; ++i) {
        double y = 1 - 2 * (i + 0.5) / n, rr = std::sqrt(1 - y * y), phi = golden * i;
        double x = rr * std::cos(phi), z = rr * std::sin(phi);
        std::snprintf(line, sizeof line, "%.7f %.7f %.7f %.7f %.7f %.7f\n", r * x, r * y, r * z, x,
                      y, z);
        s += line;
    }
    test::writeText(path, s);
}

inline Image render(const TempDir& tmp, const std::string& xml, const std::string& extra = "") {
    test::writeText(tmp.file("scene.xml"), xml);
    auto r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.pfm") +
                       " -q " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    return io::readPfm(tmp.file("out.pfm"));
}

inline const char* kPlaneCamera =
    R"(<camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="60"/>)";

// The plane's closed form: light of intensity I at (0, 0, 1), albedo a (per channel;
// 0.5 and 1 unless given); a pixel sees p = (x, y, 0) at distance d from the light, so
// L = a I / pi * cos / d^2 = a I / pi / d^3 in each channel.
inline void expectLitPlane(const Image& img, const CameraDesc& cam,
                           const Eigen::Vector3d& albedoTimesIntensity = {0.5, 0.5, 0.5}) {
    Camera camera(cam, img.width, img.height);
    int checked = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            Ray ray = camera.ray(x + 0.5f, y + 0.5f);
            const float t = -ray.origin.z() / ray.direction.z();
            const Eigen::Vector3f p = ray.origin + t * ray.direction;
            const double d = std::sqrt(1.0 + p.x() * p.x() + p.y() * p.y());
            for (int c = 0; c < 3; ++c) {
                const double expected = albedoTimesIntensity[c] / M_PI / (d * d * d);
                ASSERT_NEAR(img.pixel(x, y)[c], expected, 0.02 * expected)
                    << "pixel " << x << "," << y << " channel " << c;
            }
            ++checked;
        }
    EXPECT_EQ(checked, img.width * img.height);
}

inline CameraDesc planeCamera() {
    CameraDesc c;
    c.position = {0, 0, 1};
    c.lookAt = {0, 0, 0};
    c.up = {0, 1, 0};
    c.angleY = 60;
    return c;
}

}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Point lights where the geometry surrounds them: a light inside a closed box lights every
// wall by the inverse-square law (a shadow ray that ran past the light would meet the wall
// behind it and leave the room dark); and of two occluders, the one between a light and
// the floor shadows it while the one beyond the light does not.
#include <algorithm>
#include <cstdio>

#include "render_support.h"

namespace bde::render {
namespace {

using Vec = Eigen::Vector3d;

// Direct radiance of a diffuse point p (unit normal n facing the light's side, albedo
// rho) under a point light of intensity I at l, unoccluded: rho / pi x I cos / d^2.
double directRadiance(const Vec& p, const Vec& n, const Vec& l, double rho, double intensity) {
    const Vec toLight = l - p;
    const double d = toLight.norm();
    return rho / M_PI * intensity * std::max(0.0, n.dot(toLight) / d) / (d * d);
}

// Discs on a square grid of spacing h over the face of the cube [-1, 1]^3 at coordinate
// `axis` = `side`, facing into the cube.
void appendWall(std::string& out, int axis, double side, double h) {
    const int n = int(std::lround(1 / h));
    char line[128];
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            double p[3], normal[3] = {0, 0, 0};
            p[axis] = side;
            p[(axis + 1) % 3] = i * h;
            p[(axis + 2) % 3] = j * h;
            normal[axis] = -side;
            std::snprintf(line, sizeof line, "%.6f %.6f %.6f %g %g %g\n", p[0], p[1], p[2],
                          normal[0], normal[1], normal[2]);
            out += line;
        }
}

// A box of six walls (albedo 0.5, discs 0.02 apart of radius 0.015, which closes them) with
// a point light of intensity 1 inside, off centre; the camera inside, elsewhere.
class LightInsideABox : public ::testing::Test {
  protected:
    static constexpr double kSpacing = 0.02, kAlbedo = 0.5;
    const Vec light{0.3, -0.2, 0.1}, eye{-0.4, 0.3, -0.2};
    TempDir tmp;

    void SetUp() override {
        std::string walls;
        for (int axis = 0; axis < 3; ++axis)
            for (double side : {-1.0, 1.0}) appendWall(walls, axis, side, kSpacing);
        test::writeText(tmp.file("box.xyz"), walls);
    }

    // The camera looking from the eye towards the middle of the wall at `axis` = `side`.
    CameraDesc cameraTowards(int axis, double side) const {
        CameraDesc c;
        c.position = eye.cast<float>();
        Vec target = Vec::Zero();
        target[axis] = side;
        c.lookAt = target.cast<float>();
        Vec up = Vec::Zero();
        up[(axis + 1) % 3] = 1;
        c.up = up.cast<float>();
        c.angleY = 80;
        c.hither = 0.01f;
        c.yon = 10;
        return c;
    }

    Image renderTowards(const CameraDesc& c, const std::string& illumination) const {
        char camera[400];
        std::snprintf(
            camera, sizeof camera,
            R"(<camera p_x="%g" p_y="%g" p_z="%g" d_x="%g" d_y="%g" d_z="%g" up_x="%g" up_y="%g" up_z="%g" angle_y="80" hither="0.01" yon="10"/>)",
            c.position.x(), c.position.y(), c.position.z(), c.lookAt.x(), c.lookAt.y(),
            c.lookAt.z(), c.up.x(), c.up.y(), c.up.z());
        return render(
            tmp,
            std::string("<scene>") + camera +
                R"(<render width="40" height="40" surfel_radius="0.015" samples="4" max_depth="0" illumination=")" +
                illumination +
                R"("/><data d_path="box.xyz"/><material diffuse="0.5 0.5 0.5"/>)"
                R"(<light position="0.3 -0.2 0.1" intensity="1 1 1"/></scene>)");
    }
};

// Every pixel whose ray leaves the box through the middle of a wall (three spacings from
// its edges, where the next wall's discs reach in) is the closed form within 2%.
TEST_F(LightInsideABox, EveryWallIsLitByTheInverseSquareLaw) {
    for (const std::string illumination : {"hard", "montecarlo"})
        for (int axis = 0; axis < 3; ++axis)
            for (double side : {-1.0, 1.0}) {
                SCOPED_TRACE(illumination + " towards the wall at axis " + std::to_string(axis) +
                             " = " + std::to_string(side));
                const CameraDesc c = cameraTowards(axis, side);
                const Image img = renderTowards(c, illumination);
                const Camera camera(c, img.width, img.height);
                int checked = 0;
                for (int y = 0; y < img.height; ++y)
                    for (int x = 0; x < img.width; ++x) {
                        const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
                        // The wall the ray leaves the convex box through: the nearest exit.
                        double t = 1e30;
                        int wall = 0;
                        for (int k = 0; k < 3; ++k) {
                            const double dk = ray.direction[k];
                            if (dk == 0) continue;
                            const double tk = ((dk > 0 ? 1 : -1) - ray.origin[k]) / dk;
                            if (tk < t) t = tk, wall = k;
                        }
                        const Vec p = (ray.origin + float(t) * ray.direction).cast<double>();
                        const double margin = 1 - 3 * kSpacing;
                        if (std::abs(p[(wall + 1) % 3]) > margin ||
                            std::abs(p[(wall + 2) % 3]) > margin)
                            continue;
                        Vec n = Vec::Zero();
                        n[wall] = p[wall] > 0 ? -1 : 1;
                        const double expected = directRadiance(p, n, light, kAlbedo, 1);
                        ASSERT_NEAR(img.pixel(x, y)[0], expected, 0.02 * expected)
                            << "pixel " << x << "," << y << " on the wall at axis " << wall;
                        ++checked;
                    }
                EXPECT_GT(checked, 400);
            }
}

// A floor (z = 0, albedo 0.5) under a light at height 0.5, and two small square patches:
// one between the light and the floor (z = 0.25, over x in [0.3, 0.5]), whose shadow is the
// patch projected from the light (x in [0.6, 1.0]); and one beyond the light (z = 0.75,
// over y in [0.3, 0.5]), which shadows nothing: the line from the floor through the light
// meets it only past the light, at floor points y in [-1.0, -0.6].
TEST(PointLight, AnOccluderBetweenShadowsAndOneBeyondTheLightDoesNot) {
    TempDir tmp;
    std::string s;
    char line[96];
    auto patch = [&](double x0, double y0, double z, double size, double h) {
        const int n = int(std::lround(size / h));
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                std::snprintf(line, sizeof line, "%.5f %.5f %.5f 0 0 1\n", x0 + i * h, y0 + j * h,
                              z);
                s += line;
            }
    };
    patch(-1.2, -1.2, 0, 2.4, 0.01);
    patch(0.3, -0.1, 0.25, 0.2, 0.01);
    patch(-0.1, 0.3, 0.75, 0.2, 0.01);
    test::writeText(tmp.file("scene.xyz"), s);
    const Image img = render(
        tmp,
        std::string("<scene>") +
            R"(<camera p_x="0" p_y="0" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="42"/>)"
            R"(<render width="64" height="64" surfel_radius="0.0075" illumination="hard"/>)"
            R"(<data d_path="scene.xyz"/><material diffuse="0.5 0.5 0.5"/>)"
            R"(<light position="0 0 0.5" intensity="1 1 1"/></scene>)");
    CameraDesc c;
    c.position = {0, 0, 3};
    c.lookAt = {0, 0, 0};
    c.up = {0, 1, 0};
    c.angleY = 42;
    const Camera view(c, img.width, img.height);
    const Vec light(0, 0, 0.5), up(0, 0, 1);
    const double m = 0.03;  // margin: a disc radius and a pixel around every edge
    auto inside = [&](const Vec& p, double x0, double x1, double y0, double y1) {
        return p.x() > x0 - m && p.x() < x1 + m && p.y() > y0 - m && p.y() < y1 + m;
    };
    int shadowed = 0, litBeyond = 0, lit = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Ray ray = view.ray(x + 0.5f, y + 0.5f);
            auto at = [&](double z) {
                return Vec(
                    (ray.origin + float((z - ray.origin.z()) / ray.direction.z()) * ray.direction)
                        .cast<double>());
            };
            // Pixels that see a patch, or the floor near a shadow's edge, are left out.
            if (inside(at(0.75), -0.1, 0.1, 0.3, 0.5) || inside(at(0.25), 0.3, 0.5, -0.1, 0.1))
                continue;
            const Vec p = at(0);
            const float value = img.pixel(x, y)[0];
            if (inside(p, 0.6 + m, 1.0 - m, -0.2 + m, 0.2 - m)) {
                EXPECT_EQ(value, 0.0f)
                    << "pixel " << x << "," << y << " is in the near patch's shadow";
                ++shadowed;
                continue;
            }
            if (inside(p, 0.6, 1.0, -0.2, 0.2)) continue;  // the shadow's edge
            const double expected = directRadiance(p, up, light, 0.5, 1);
            ASSERT_NEAR(value, expected, 0.02 * expected) << "pixel " << x << "," << y;
            ++lit;
            if (inside(p, -0.2, 0.2, -1.0, -0.6)) ++litBeyond;
        }
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(litBeyond, 20);
    EXPECT_GT(lit, 1000);
}

}  // namespace
}  // namespace bde::render

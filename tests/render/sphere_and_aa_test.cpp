// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Sphere surfels against the analytic ray-sphere hit, anti-aliasing's sub-pixel rays
// (2 x 2 in hard mode, the sampler's pixel positions in Monte Carlo), the deterministic
// sampler's regular grid, and a tree of spheres saved by bde-kdbuild.
#include <cmath>

#include "render_support.h"

namespace bde::render {
namespace {

constexpr float kRadius = 0.5f;
const Eigen::Vector3f kEye(0, 0, 3);

CameraDesc sphereCamera() {
    CameraDesc c;
    c.position = kEye;
    c.angleY = 30;
    return c;
}
const char* kSphereCamera =
    R"(<camera p_x="0" p_y="0" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>)";

// Where the ray through image point (px, py) first meets the sphere of radius kRadius at
// the origin; `margin` is how far (relative) the ray passes from the silhouette, so that
// rays float rounding could decide either way are left out by the callers.
struct SphereHit {
    bool hit = false;
    float margin = 0;
    Eigen::Vector3f point;
};
SphereHit hitSphere(const Camera& camera, float px, float py) {
    const Ray ray = camera.ray(px, py);
    const Eigen::Vector3f d = ray.direction.normalized();
    const float b = ray.origin.dot(d), c = ray.origin.squaredNorm() - kRadius * kRadius;
    const float disc = b * b - c;
    SphereHit h;
    h.margin = std::abs(disc) / (kRadius * kRadius);
    if (disc <= 0) return h;
    h.hit = true;
    h.point = ray.origin + (-b - std::sqrt(disc)) * d;
    return h;
}

TEST(SphereSurfels, ShadeAsTheAnalyticSphereUnderALightAtTheEye) {
    // One sphere surfel, a light at the eye: L = albedo / pi * n.l / d^2 with n the
    // sphere's own normal at the hit, exactly where the analytic ray-sphere test hits.
    TempDir tmp;
    test::writeText(tmp.file("one.xyz"), "0 0 0\n");
    const Image img = render(tmp, std::string("<scene>") + kSphereCamera +
                                      R"(<render width="40" height="40" illumination="hard"
                surfel="sphere" surfel_radius="0.5"/><data d_path="one.xyz"/>
                <material diffuse="0.5 0.5 0.5"/><light position="0 0 3" intensity="1 1 1"/></scene>)");
    const Camera camera(sphereCamera(), img.width, img.height);
    int hits = 0, misses = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const SphereHit h = hitSphere(camera, x + 0.5f, y + 0.5f);
            if (h.margin < 1e-4f) continue;
            if (!h.hit) {
                ASSERT_EQ(img.pixel(x, y)[0], 0.0f) << x << "," << y;
                ++misses;
                continue;
            }
            const Eigen::Vector3f n = h.point / kRadius, toLight = kEye - h.point;
            const double expected =
                0.5 / M_PI * n.dot(toLight.normalized()) / toLight.squaredNorm();
            ASSERT_NEAR(img.pixel(x, y)[0], expected, 1e-4 * expected) << x << "," << y;
            ++hits;
        }
    EXPECT_GT(hits, 300);
    EXPECT_GT(misses, 600);
}

// Pixels of an emissive sphere (emission 1, nothing else) with AA: the fraction of the
// sub-pixel positions (sx, sy) in [0, 1)^2 whose rays hit. Pixels where a sub-pixel ray
// grazes the silhouette are returned as -1.
Image expectedCoverage(int w, int h, const std::vector<std::pair<float, float>>& subpixels) {
    const Camera camera(sphereCamera(), w, h);
    Image out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int hit = 0;
            bool grazing = false;
            for (auto [sx, sy] : subpixels) {
                const SphereHit s = hitSphere(camera, x + sx, y + sy);
                grazing = grazing || s.margin < 1e-4f;
                hit += s.hit;
            }
            out.pixel(x, y)[0] = grazing ? -1.0f : float(hit) / float(subpixels.size());
        }
    return out;
}

// Compares every non-grazing pixel; returns how many pixels are partly covered.
int expectCoverage(const Image& img, const Image& expected) {
    int partial = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float e = expected.pixel(x, y)[0];
            if (e < 0) continue;
            EXPECT_NEAR(img.pixel(x, y)[0], e, 1e-6f) << x << "," << y;
            partial += e > 0 && e < 1;
        }
    return partial;
}

std::string emissiveSphere(const std::string& renderAttributes) {
    return std::string("<scene>") + kSphereCamera + R"(<render width="24" height="24" )" +
           renderAttributes +
           R"( surfel="sphere" surfel_radius="0.5"/><data d_path="one.xyz"/>
           <material diffuse="0 0 0" emission="1 1 1"/></scene>)";
}

TEST(AntiAliasing, HardModeAveragesFourRaysOnATwoByTwoGrid) {
    TempDir tmp;
    test::writeText(tmp.file("one.xyz"), "0 0 0\n");
    const Image aliased = render(tmp, emissiveSphere(R"(illumination="hard")"));
    EXPECT_EQ(expectCoverage(aliased, expectedCoverage(24, 24, {{0.5f, 0.5f}})), 0);
    const Image smooth = render(tmp, emissiveSphere(R"(illumination="hard" AA="true")"));
    const int partial = expectCoverage(
        smooth,
        expectedCoverage(24, 24, {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}}));
    EXPECT_GT(partial, 20);  // the silhouette's pixels are fractions of 1/4
}

TEST(AntiAliasing, TheDeterministicSamplerPutsMonteCarloSamplesOnARegularGrid) {
    // 16 samples per pixel: positions on a 4 x 4 grid at (i + 0.5) / 4, the same in every
    // pixel and for every seed. The sphere is an emitter, whose light a pixel it may cover
    // estimates from 4 camera rays per path (64), on an 8 x 8 grid likewise: the
    // silhouette's pixels are exact multiples of 1/64.
    TempDir tmp;
    test::writeText(tmp.file("one.xyz"), "0 0 0\n");
    std::vector<std::pair<float, float>> grid;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) grid.push_back({(i + 0.5f) / 8, (j + 0.5f) / 8});
    const Image expected = expectedCoverage(24, 24, grid);
    const std::string xml = emissiveSphere(
        R"(illumination="montecarlo" max_depth="0" samples="16" sampler="deterministic" AA="true")");
    EXPECT_GT(expectCoverage(render(tmp, xml), expected), 20);
    EXPECT_GT(expectCoverage(render(tmp, xml, "--seed 99"), expected), 20);
    // Without AA every sample goes through the pixel's centre.
    std::string centred = xml;
    centred.replace(centred.find(R"(AA="true")"), 9, R"(AA="false")");
    EXPECT_EQ(expectCoverage(render(tmp, centred), expectedCoverage(24, 24, {{0.5f, 0.5f}})), 0);
}

TEST(AntiAliasing, RandomPixelPositionsEstimateTheCoverage) {
    // qmc and random positions: each silhouette pixel's value estimates its covered
    // fraction, which a dense grid measures; 256 samples put the mean error near 0.01.
    TempDir tmp;
    test::writeText(tmp.file("one.xyz"), "0 0 0\n");
    std::vector<std::pair<float, float>> dense;
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) dense.push_back({(i + 0.5f) / 32, (j + 0.5f) / 32});
    const Image coverage = expectedCoverage(24, 24, dense);
    for (const char* sampler : {"random", "qmc"}) {
        SCOPED_TRACE(sampler);
        const Image img = render(tmp, emissiveSphere(std::string(R"(illumination="montecarlo"
            max_depth="0" samples="256" AA="true" sampler=")") +
                                                     sampler + "\""));
        double error = 0;
        int partial = 0;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const float c = coverage.pixel(x, y)[0];
                if (c <= 0.05f || c >= 0.95f) continue;
                error += std::abs(img.pixel(x, y)[0] - c);
                ++partial;
            }
        ASSERT_GT(partial, 20);
        EXPECT_LT(error / partial, 0.03) << "mean coverage error over " << partial << " pixels";
    }
}

TEST(SphereSurfels, ATreeOfSpheresFromBdeKdbuildRendersTheSameImage) {
    // bde-kdbuild --shape sphere over a 5 x 5 grid of balls; bde-render with that tree
    // gives bit for bit the image of its own build.
    TempDir tmp;
    std::string balls;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j)
            balls += std::to_string(0.3 * i) + " " + std::to_string(0.3 * j) + " 0\n";
    test::writeText(tmp.file("balls.xyz"), balls);
    auto r = test::run(test::toolPath("bde-kdbuild") + " " + tmp.file("balls.xyz") + " " +
                       tmp.file("balls.kdt") + " --shape sphere --radius 0.1 -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const std::string xml =
        std::string("<scene>") + kSphereCamera +
        R"(<render width="32" height="32" illumination="hard" surfel="sphere" surfel_radius="0.1"/>
        <data d_path="balls.xyz"/><light position="1 1 3" intensity="5 5 5"/></scene>)";
    const Image own = render(tmp, xml);
    const Image saved = render(tmp, xml, "--tree " + tmp.file("balls.kdt"));
    EXPECT_TRUE(test::sameBits(own.rgb, saved.rgb, "pixels"));
    EXPECT_GT(*std::max_element(own.rgb.begin(), own.rgb.end()), 0.1f);
    // The same tree is refused for discs: it was built over spheres.
    std::string discs = xml;
    discs.replace(discs.find(R"(surfel="sphere")"), 15, R"(surfel="disc")");
    test::writeText(tmp.file("discs.xml"), discs);
    r = test::run(kRender + " " + tmp.file("discs.xml") + " -q -o " + tmp.file("d.pfm") +
                  " --tree " + tmp.file("balls.kdt"));
    EXPECT_EQ(r.exitCode, 2) << r.stderrText;
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Light transport whose answer depends on where bounce rays go: a diffuse plane under an
// emissive square, whose irradiance has a closed form, at depth 1; the samplers' errors
// measured against that closed form and against many random paths; and a glossy plane
// under it, against quadrature, for every bounce and emitter estimator.
#include <cmath>

#include "render_support.h"

namespace bde::render {
namespace {

constexpr double kLampHeight = 0.5, kLampHalf = 0.5, kLampRadiance = 4, kAlbedo = 0.5;
constexpr float kLampSpacing = 0.005f;
// The glossy floor of the importance tests.
constexpr double kGlossyDiffuse = 0.2, kGlossySpecular = 0.5, kPhong = 40;
const std::string kDiffuseFloor = R"(diffuse="0.5 0.5 0.5")";
const std::string kGlossyFloor = R"(diffuse="0.2 0.2 0.2" specular="0.5 0.5 0.5" phong="40")";

// The integral of h^2 / (x^2 + y^2 + h^2)^2 over [0, a] x [0, b] (a, b signed): the
// irradiance at the origin, per unit radiance, from the part of a Lambertian emitter
// parallel to the plane at height h over that rectangle (the differential-area-to-
// rectangle form factor times pi; Howell's catalogue, configuration B-3).
double cornerIrradiance(double a, double b, double h) {
    const double sa = std::sqrt(a * a + h * h), sb = std::sqrt(b * b + h * h);
    return 0.5 * (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb));
}

// Irradiance at (x, y, 0) from the square lamp: four corners by superposition.
double lampIrradiance(double x, double y) {
    const double x0 = -kLampHalf - x, x1 = kLampHalf - x, y0 = -kLampHalf - y, y1 = kLampHalf - y;
    const double h = kLampHeight;
    return kLampRadiance * (cornerIrradiance(x1, y1, h) - cornerIrradiance(x0, y1, h) -
                            cornerIrradiance(x1, y0, h) + cornerIrradiance(x0, y0, h));
}

const char* kFloorCamera =
    R"(<camera p_x="0" p_y="0" p_z="0.45" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="110"/>)";

CameraDesc floorCamera() {
    CameraDesc c;
    c.position = {0, 0, 0.45f};
    c.angleY = 110;
    return c;
}

// The floor (albedo 0.5) and the lamp: discs facing down at z = 0.5, one at the centre of
// each 0.005 x 0.005 cell of the square, radius 0.0036 in the file (just above the
// h / sqrt 2 that closes it), so that the discs' union is the square within 0.0006.
class LampOverAFloor : public ::testing::Test {
  protected:
    void SetUp() override {
        writePlane(tmp.file("floor.xyz"), 1.2f, 0.01f);
        std::string lamp;
        const int n = int(std::lround(kLampHalf / kLampSpacing));
        char line[96];
        for (int i = -n; i < n; ++i)
            for (int j = -n; j < n; ++j) {
                std::snprintf(line, sizeof line, "%.5f %.5f %.2f 0 0 -1 0.0036\n",
                              (i + 0.5) * kLampSpacing, (j + 0.5) * kLampSpacing, kLampHeight);
                lamp += line;
            }
        test::writeText(tmp.file("lamp.bde"), "2\nfields x y z nx ny nz radius\npoints " +
                                                  std::to_string(4 * n * n) + "\n" + lamp);
    }
    Image renderFloor(const std::string& sampler, int samples, bool emitters,
                      const std::string& floor = kDiffuseFloor, bool importance = true,
                      const std::string& extra = "") {
        return render(
            tmp,
            std::string("<scene>") + kFloorCamera +
                R"(<render width="24" height="24" illumination="montecarlo"
            max_depth="1" surfel_radius="0.0085" sampler=")" +
                sampler + "\" samples=\"" + std::to_string(samples) + "\" sample_emitters=\"" +
                (emitters ? "true" : "false") + "\" importance=\"" +
                (importance ? "true" : "false") + "\" " + extra +
                R"(/><data d_path="floor.xyz"/><material )" + floor +
                R"(/><object path="lamp.bde"><material diffuse="0 0 0" emission="4 4 4"/></object></scene>)");
    }
    // The glossy floor's radiance towards each pixel's centre: the diffuse part in closed
    // form, the Phong lobe's by the midpoint rule over the lamp (160 x 160 cells).
    Image glossyReference() const {
        const Camera camera(floorCamera(), 24, 24);
        Image out = closedForm(kGlossyDiffuse);
        constexpr int kCells = 160;
        const double cell = 2 * kLampHalf / kCells;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
                const Eigen::Vector3d p =
                    (ray.origin - ray.origin.z() / ray.direction.z() * ray.direction)
                        .cast<double>();
                const Eigen::Vector3d wo = (ray.origin.cast<double>() - p).normalized();
                double sum = 0;
                for (int i = 0; i < kCells; ++i)
                    for (int j = 0; j < kCells; ++j) {
                        const Eigen::Vector3d q(-kLampHalf + (i + 0.5) * cell,
                                                -kLampHalf + (j + 0.5) * cell, kLampHeight);
                        const Eigen::Vector3d d = q - p;
                        const double d2 = d.squaredNorm();
                        const Eigen::Vector3d wi = d / std::sqrt(d2);
                        const double nh = (wo + wi).normalized().z();
                        sum +=
                            (kPhong + 8) / (8 * M_PI) * std::pow(nh, kPhong) * wi.z() * wi.z() / d2;
                    }
                for (int c = 0; c < 3; ++c)
                    out.pixel(x, y)[c] +=
                        float(kGlossySpecular * kLampRadiance * sum * cell * cell);
            }
        return out;
    }
    // L = albedo / pi * E at the floor point each pixel's centre sees.
    Image closedForm(double albedo = kAlbedo) const {
        const Camera camera(floorCamera(), 24, 24);
        Image out(24, 24);
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
                const Eigen::Vector3f p =
                    ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;
                for (int c = 0; c < 3; ++c)
                    out.pixel(x, y)[c] = float(albedo / M_PI * lampIrradiance(p.x(), p.y()));
            }
        return out;
    }
    TempDir tmp;
};

struct Errors {
    double worst = 0, meanRelative = 0, rms = 0;
};
Errors errorsOf(const Image& img, const Image& truth) {
    Errors e;
    for (std::size_t i = 0; i < img.rgb.size(); ++i) {
        const double d = img.rgb[i] - truth.rgb[i];
        e.worst = std::max(e.worst, std::abs(d) / truth.rgb[i]);
        e.meanRelative += d / truth.rgb[i];
        e.rms += d * d;
    }
    e.meanRelative /= img.rgb.size();
    e.rms = std::sqrt(e.rms / img.rgb.size());
    return e;
}

TEST_F(LampOverAFloor, BounceRaysGiveTheClosedFormIrradiancePerPixel) {
    // Light reaches the floor only where cosine-distributed bounce rays meet the lamp: a
    // distribution other than cos / pi (uniform, say) weighted as if it were, changes the
    // answer here, where a uniform environment could not tell.
    const Errors e = errorsOf(renderFloor("qmc", 1024, false), closedForm());
    std::printf("worst %.4f mean %.4f rms %.5f\n", e.worst, e.meanRelative, e.rms);
    EXPECT_LT(e.worst, 0.05) << "worst pixel";
    EXPECT_LT(std::abs(e.meanRelative), 0.01) << "mean relative error";
}

TEST_F(LampOverAFloor, SamplingTheEmittersGivesTheSameIrradiance) {
    const Errors e = errorsOf(renderFloor("qmc", 1024, true), closedForm());
    std::printf("worst %.4f mean %.4f rms %.5f\n", e.worst, e.meanRelative, e.rms);
    EXPECT_LT(e.worst, 0.05) << "worst pixel";
    EXPECT_LT(std::abs(e.meanRelative), 0.02) << "mean relative error";
}

TEST_F(LampOverAFloor, EmittersOverlappingManyTimesAreCountedOnceEach) {
    // The lamp again, of discs of radius 0.015 on the same 0.005 grid, kept inside the
    // square: every point of it lies on about 28 discs, and a draw counts 1 / 28.
    constexpr double kRadius = 0.015;
    std::string lamp;
    int count = 0;
    char line[96];
    const int n = int(std::lround(kLampHalf / kLampSpacing));
    for (int i = -n; i < n; ++i)
        for (int j = -n; j < n; ++j) {
            const double x = (i + 0.5) * kLampSpacing, y = (j + 0.5) * kLampSpacing;
            if (std::max(std::abs(x), std::abs(y)) + kRadius > kLampHalf) continue;
            std::snprintf(line, sizeof line, "%.5f %.5f %.2f 0 0 -1 %.3f\n", x, y, kLampHeight,
                          kRadius);
            lamp += line;
            ++count;
        }
    test::writeText(tmp.file("lamp.bde"), "2\nfields x y z nx ny nz radius\npoints " +
                                              std::to_string(count) + "\n" + lamp);
    const Errors e = errorsOf(renderFloor("qmc", 1024, true), closedForm());
    std::printf("worst %.4f mean %.4f rms %.5f\n", e.worst, e.meanRelative, e.rms);
    EXPECT_LT(e.worst, 0.05) << "worst pixel";
    EXPECT_LT(std::abs(e.meanRelative), 0.02) << "mean relative error";
}

TEST_F(LampOverAFloor, QmcHasLowerErrorThanRandomAgainstTheClosedForm) {
    const Image truth = closedForm();
    const double qmc = errorsOf(renderFloor("qmc", 16, false), truth).rms;
    const double random = errorsOf(renderFloor("random", 16, false), truth).rms;
    EXPECT_LT(qmc, 0.8 * random) << "qmc " << qmc << " random " << random;
}

// The denoiser against the closed form: at 16 paths the denoised floor's error is well
// below the noisy estimate's, and its mean stays (an edge-avoiding filter moves energy
// only where it mistakes noise for an edge).
TEST_F(LampOverAFloor, DenoisingLowersTheErrorAgainstTheClosedForm) {
    const Image truth = closedForm();
    const Image noisyImage = renderFloor("qmc", 16, false);
    const Image denoisedImage =
        renderFloor("qmc", 16, false, kDiffuseFloor, true, R"(denoise="true")");
    const Errors noisy = errorsOf(noisyImage, truth), denoised = errorsOf(denoisedImage, truth);
    double light = 0, expected = 0;  // the floor's whole light, denoised against the truth
    for (std::size_t i = 0; i < truth.rgb.size(); ++i) {
        light += denoisedImage.rgb[i];
        expected += truth.rgb[i];
    }
    std::printf("rms: noisy %.5f denoised %.5f; mean relative: %.4f %.4f; total light %+.4f\n",
                noisy.rms, denoised.rms, noisy.meanRelative, denoised.meanRelative,
                light / expected - 1);
    EXPECT_LT(denoised.rms, 0.6 * noisy.rms);
    EXPECT_LT(std::abs(light / expected - 1), 0.03);  // measured: rms 0.113 -> 0.052, light +1.7%
}

// A glossy floor (Phong 40) under the lamp, three ways: bounces from the whole BRDF alone,
// emitter estimation with cosine bounces (importance off), and both weighted by multiple
// importance sampling. All three converge to the quadrature; MIS has the lowest error.
TEST_F(LampOverAFloor, AGlossyFloorIsUnbiasedForEveryEstimatorAndMisIsTheBest) {
    const Image truth = glossyReference();
    const Errors mis = errorsOf(renderFloor("qmc", 256, true, kGlossyFloor), truth);
    const Errors bounces = errorsOf(renderFloor("qmc", 256, false, kGlossyFloor), truth);
    const Errors estimation = errorsOf(renderFloor("qmc", 256, true, kGlossyFloor, false), truth);
    std::printf("rms: mis %.5f bounces %.5f estimation %.5f; mean: %.4f %.4f %.4f\n", mis.rms,
                bounces.rms, estimation.rms, mis.meanRelative, bounces.meanRelative,
                estimation.meanRelative);
    // Measured: means +0.3%, +0.8%, +0.5%; rms 0.016 against 0.024 and 0.031.
    for (const Errors* e : {&mis, &bounces, &estimation})
        EXPECT_LT(std::abs(e->meanRelative), 0.02) << "mean relative error";
    EXPECT_LT(mis.rms, 0.8 * std::min(bounces.rms, estimation.rms));
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The thesis's importance sampler: bounces drawn from the whole Phong BRDF and, with
// emitter sampling, both strategies combined by multiple importance sampling. Each
// estimator must stay unbiased (closed forms), and importance must pay off where the
// lobe is narrow (lower error at the same paths).
#include <cmath>

#include "render_support.h"

namespace bde::render {
namespace {

// The Phong lobe's directional albedo at normal incidence: the integral of
// ks (m + 8) / (8 pi) cos^m(theta / 2) cos(theta) over the hemisphere (n.h = cos(theta/2)
// when wo = n), per unit ks, by Simpson's rule (1e-10 here; it is 1.03 at m = 50).
double phongAlbedoHeadOn(double m) {
    const int n = 200000;
    const double h = (M_PI / 2) / n;
    auto f = [m](double t) { return std::pow(std::cos(t / 2), m) * std::cos(t) * std::sin(t); };
    double sum = f(0) + f(M_PI / 2);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(i * h);
    return (m + 8) / (8 * M_PI) * 2 * M_PI * sum * h / 3;
}

// An orthographic camera straight down at a plane of discs under a uniform environment
// of radiance 1: one bounce from the plane reaches the environment, so every pixel's
// expectation is the BRDF's albedo for wo = n: kd + ks A(m).
Image glossyFurnace(const TempDir& tmp, float phong, bool importance, int samples) {
    return render(
        tmp,
        R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" model="orthographic" ortho_width="1"/>
        <render width="16" height="16" illumination="montecarlo" max_depth="1" ambient="1 1 1" surfel_radius="0.012" samples=")" +
            std::to_string(samples) + "\" importance=\"" + (importance ? "true" : "false") +
            R"("/><data d_path="plane.xyz"/><material diffuse="0.2 0.2 0.2" specular="0.6 0.6 0.6" phong=")" +
            std::to_string(phong) + R"("/></scene>)");
}

double rmsAgainst(const Image& img, double expected) {
    double sum = 0;
    for (float v : img.rgb) sum += (v - expected) * (v - expected);
    return std::sqrt(sum / img.rgb.size());
}

double meanOf(const Image& img) {
    double sum = 0;
    for (float v : img.rgb) sum += v;
    return sum / img.rgb.size();
}

TEST(Importance, AGlossyFurnaceConvergesToTheBrdfsAlbedo) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f);
    for (float phong : {50.0f, 400.0f}) {
        SCOPED_TRACE(phong);
        const double expected = 0.2 + 0.6 * phongAlbedoHeadOn(phong);
        const Image img = glossyFurnace(tmp, phong, true, 256);
        EXPECT_NEAR(meanOf(img), expected, 0.005 * expected);
        for (float v : img.rgb) ASSERT_NEAR(v, expected, 0.05 * expected);
        // Cosine bounces estimate the same (unbiased), far more noisily.
        const Image cosine = glossyFurnace(tmp, phong, false, 256);
        EXPECT_NEAR(meanOf(cosine), expected, 0.03 * expected);
        // Measured: 5.5x lower at phong 50, 280x at 400 (0.0009 against 0.0049, 0.00012
        // against 0.034).
        EXPECT_LT(3 * rmsAgainst(img, expected), rmsAgainst(cosine, expected))
            << "importance " << rmsAgainst(img, expected) << " cosine "
            << rmsAgainst(cosine, expected);
    }
}

TEST(Importance, InsideAnEmissiveSphereEveryEstimatorSumsTheSeries) {
    // E (1 - rho^(D+1)) / (1 - rho) at max_depth D, whether emission is reached by bounce
    // rays alone, by the emitter estimation alone (importance off), or by both weighted by
    // MIS (the weights must sum to one). The estimation at the last vertex would add one
    // more term: it stands for a bounce beyond max_depth.
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 20000, 1.0f);
    for (const char* emitters : {"false", "true"})
        for (const char* importance : {"false", "true"})
            for (int depth : {0, 1, 3}) {
                SCOPED_TRACE(std::string("sample_emitters ") + emitters + " importance " +
                             importance + " depth " + std::to_string(depth));
                const Image img = render(
                    tmp,
                    std::string(
                        R"(<scene><camera p_x="0" p_y="0" p_z="0" d_x="0" d_y="0" d_z="-1" up_x="0" up_y="1" up_z="0" angle_y="60"/>
            <render width="16" height="16" illumination="montecarlo" samples="64" surfel_radius="0.03" sample_emitters=")") +
                        emitters + "\" importance=\"" + importance + "\" max_depth=\"" +
                        std::to_string(depth) +
                        R"("/><data d_path="sphere.xyz"/><material diffuse="0.5 0.5 0.5" emission="2 2 2"/></scene>)");
                const double expected = 2.0 * (1 - std::pow(0.5, depth + 1)) / (1 - 0.5);
                EXPECT_NEAR(meanOf(img), expected, 0.01 * expected);
                for (float v : img.rgb) ASSERT_NEAR(v, expected, 0.05 * expected);
            }
}

}  // namespace
}  // namespace bde::render

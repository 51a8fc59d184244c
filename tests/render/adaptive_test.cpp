// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Adaptive sampling (adaptive="true", noise_threshold, min_samples): pixels stop within
// the threshold of the closed form, noiseless ones at the minimum, noisy ones later; and
// where each pixel stops does not depend on the threads (either camera).
#include <cmath>

#include "bde/io/image_io.h"

#include "render_support.h"

namespace bde::render {
namespace {

// Two half planes side by side under a uniform environment of radiance 1, seen head-on
// by an orthographic camera, one bounce: on the left a diffuse one (albedo 0.5: every
// sample is exactly 0.5), on the right a glossy one (diffuse 0.2, specular 0.6, Phong 50:
// samples vary with the lobe drawn, around the BRDF's albedo 0.2 + 0.6 x 1.0328).
constexpr double kGlossyAlbedo = 0.2 + 0.6 * 1.03276;
std::string adaptiveScene(const std::string& extra) {
    return R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" model="orthographic" ortho_width="1.6"/>
           <render width="20" height="16" illumination="montecarlo" max_depth="1" samples="4096"
           ambient="1 1 1" surfel_radius="0.012" adaptive="true" noise_threshold="0.01" min_samples="16"
           passes="samples" )" +
           extra + R"(/><object path="left.xyz"><material diffuse="0.5 0.5 0.5"/></object>
           <object path="right.xyz"><material diffuse="0.2 0.2 0.2" specular="0.6 0.6 0.6" phong="50"/></object></scene>)";
}

struct AdaptiveRender {
    std::vector<float> rgb, samples;
};

AdaptiveRender renderAdaptive(const TempDir& tmp, const std::string& xml,
                              const std::string& extra = "") {
    test::writeText(tmp.file("scene.xml"), xml);
    const auto r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.exr") +
                             " -q " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    const io::ExrChannels exr = io::readExr(tmp.file("out.exr"));
    AdaptiveRender out;
    for (std::size_t i = 0; i < exr.channels.at("R").size(); ++i)
        for (const char* c : {"R", "G", "B"}) out.rgb.push_back(exr.channels.at(c)[i]);
    out.samples = exr.channels.at("samples.V");
    return out;
}

class Adaptive : public ::testing::Test {
  protected:
    void SetUp() override { writeHalfPlanes(tmp); }
    TempDir tmp;
};

TEST_F(Adaptive, FlatPixelsStopWithinTheThresholdAndNoisyOnesTakeMore) {
    const AdaptiveRender r = renderAdaptive(tmp, adaptiveScene(""));
    double glossySamples = 0;
    int glossyPixels = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 20; ++x) {
            const std::size_t k = std::size_t(y) * 20 + x;
            if (x == 9 || x == 10) continue;  // the seam
            if (x < 10) {                     // diffuse: no variance, so the minimum
                EXPECT_EQ(r.samples[k], 16.0f);
                ASSERT_FLOAT_EQ(r.rgb[3 * k], 0.5f);
                continue;
            }
            EXPECT_GT(r.samples[k], 16.0f);
            EXPECT_LT(r.samples[k], 4096.0f) << "a flat pixel ran to the maximum";
            // A relative standard error below 1%: within 4% of the expectation.
            ASSERT_NEAR(r.rgb[3 * k], kGlossyAlbedo, 0.04 * kGlossyAlbedo) << x << "," << y;
            glossySamples += r.samples[k];
            ++glossyPixels;
        }
    std::printf("glossy pixels: %.0f samples on average of 4096\n", glossySamples / glossyPixels);
}

TEST_F(Adaptive, WhereEachPixelStopsDoesNotDependOnTheThreads) {
    for (const char* camera : {"", R"( AA="true")"}) {
        std::string xml = adaptiveScene(camera);
        if (!*camera) {  // the perspective camera too
            xml.replace(xml.find(R"(model="orthographic" ortho_width="1.6")"), 38,
                        R"(angle_y="60")");
        }
        const AdaptiveRender one = renderAdaptive(tmp, xml, "--threads 1");
        const AdaptiveRender two = renderAdaptive(tmp, xml, "--threads 2");
        EXPECT_TRUE(test::sameBits(one.rgb, two.rgb, "pixels"));
        EXPECT_TRUE(test::sameBits(one.samples, two.samples, "samples"));
    }
}

}  // namespace
}  // namespace bde::render

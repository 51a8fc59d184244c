// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The denoiser (denoise="true", bde-render --denoise): edges of albedo are kept (it
// filters the lighting, not the texture), emitters seen directly do not bleed, the noisy
// estimate stays available as a pass,
// bit for bit the render without denoising, and the result does not depend on threads.
#include <cmath>

#include "bde/io/image_io.h"

#include "render_support.h"

namespace bde::render {
namespace {

// Two glossy half planes of different diffuse albedo under a uniform environment, seen
// head-on (orthographic), one bounce: expectations kd + 0.3 A(20), A(20) = 1.0606 the Phong
// lobe's albedo at normal incidence (tests/render/importance_test.cpp's quadrature).
constexpr double kLobe = 0.3 * 1.0606;
std::string halfPlanes(const std::string& extra) {
    return R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" model="orthographic" ortho_width="1.6"/>
           <render width="20" height="16" illumination="montecarlo" max_depth="1" samples="8"
           ambient="1 1 1" surfel_radius="0.012" )" +
           extra +
           R"(/><object path="left.xyz"><material diffuse="0.1 0.1 0.1" specular="0.3 0.3 0.3" phong="20"/></object>
           <object path="right.xyz"><material diffuse="0.7 0.7 0.7" specular="0.3 0.3 0.3" phong="20"/></object></scene>)";
}

class Denoise : public ::testing::Test {
  protected:
    void SetUp() override { writeHalfPlanes(tmp); }
    io::ExrChannels renderExr(const std::string& xml, const std::string& extra = "") {
        test::writeText(tmp.file("scene.xml"), xml);
        const auto r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " +
                                 tmp.file("out.exr") + " -q " + extra);
        EXPECT_EQ(r.exitCode, 0) << r.stderrText;
        return io::readExr(tmp.file("out.exr"));
    }
    TempDir tmp;
};

TEST_F(Denoise, AlbedoEdgesAreKeptAndTheNoiseGoes) {
    const io::ExrChannels noisy = renderExr(halfPlanes(""));
    const io::ExrChannels denoised = renderExr(halfPlanes(R"(denoise="true")"));
    double noisyError = 0, denoisedError = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 20; ++x) {
            if (x == 9 || x == 10) continue;  // pixels on the seam see both
            const std::size_t k = std::size_t(y) * 20 + x;
            const double expected = (x < 10 ? 0.1 : 0.7) + kLobe;
            const double v = denoised.channels.at("R")[k];
            // Next to the seam too: the other side's albedo does not bleed across.
            ASSERT_NEAR(v, expected, 0.03 * expected) << x << "," << y;
            denoisedError += (v - expected) * (v - expected);
            noisyError += std::pow(noisy.channels.at("R")[k] - expected, 2);
        }
    std::printf("rms: noisy %.5f denoised %.5f\n", std::sqrt(noisyError / 288),
                std::sqrt(denoisedError / 288));
    EXPECT_LT(denoisedError, 0.25 * noisyError);
}

TEST_F(Denoise, EmissionSeenDirectlyDoesNotBleed) {
    // The left half plane a lamp (emission 5, no albedo) beside the noisy glossy right one:
    // the lamp's light is not reflected light and is kept out of the filter.
    std::string xml = halfPlanes(R"(denoise="true")");
    const std::string left =
        R"(<material diffuse="0.1 0.1 0.1" specular="0.3 0.3 0.3" phong="20"/>)";
    xml.replace(xml.find(left), left.size(), R"(<material diffuse="0 0 0" emission="5 5 5"/>)");
    const io::ExrChannels denoised = renderExr(xml);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 20; ++x) {
            if (x == 9 || x == 10) continue;
            const double expected = x < 10 ? 5.0 : 0.7 + kLobe;
            ASSERT_NEAR(denoised.channels.at("G")[std::size_t(y) * 20 + x], expected,
                        0.03 * expected)
                << x << "," << y;
        }
}

TEST_F(Denoise, TheNoisyEstimateStaysAsAPassAndThreadsDoNotMatter) {
    const io::ExrChannels plain = renderExr(halfPlanes(""));
    const io::ExrChannels one =
        renderExr(halfPlanes(R"(denoise="true")"), "--passes noisy,variance --threads 1");
    const io::ExrChannels two =
        renderExr(halfPlanes(""), "--denoise --passes noisy,variance --threads 2");
    for (const char* c : {"R", "G", "B"}) {
        EXPECT_TRUE(test::sameBits(one.channels.at(std::string("noisy.") + c), plain.channels.at(c),
                                   "noisy"));
        EXPECT_TRUE(test::sameBits(one.channels.at(c), two.channels.at(c), "denoised"));
    }
    EXPECT_TRUE(
        test::sameBits(one.channels.at("variance.V"), two.channels.at("variance.V"), "variance"));
}

}  // namespace
}  // namespace bde::render

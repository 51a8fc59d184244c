// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// OpenEXR output and the render's passes, through the real bde-render: the beauty equal
// to the PFM's bit for bit, the passes of a plane against their closed forms, half
// floats where asked, and refusals.
#include <cmath>

#include "bde/core/error.h"
#include "bde/io/image_io.h"

#include "render_support.h"

namespace bde::render {
namespace {

// A lit plane of diffuse (0.3, 0.5, 0.7) seen by planeCamera(), 24 x 18 pixels.
std::string planeScene(const std::string& render) {
    return std::string("<scene>") + kPlaneCamera + "<render width=\"24\" height=\"18\" " + render +
           R"(/><data d_path="plane.xyz"/><material diffuse="0.3 0.5 0.7"/>
           <light position="0 0 1" intensity="1 1 1"/></scene>)";
}

struct Rendered {
    io::ExrChannels exr;
    test::CommandResult run;
};

Rendered renderExr(const TempDir& tmp, const std::string& xml, const std::string& extra = "") {
    test::writeText(tmp.file("scene.xml"), xml);
    Rendered r;
    r.run = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.exr") +
                      " -q " + extra);
    EXPECT_EQ(r.run.exitCode, 0) << r.run.stderrText;
    if (r.run.exitCode == 0) r.exr = io::readExr(tmp.file("out.exr"));
    return r;
}

std::vector<float> interleaved(const io::ExrChannels& exr, const std::string& layer,
                               const char* names) {
    std::vector<float> out;
    const std::size_t n = std::size_t(exr.width) * exr.height;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) out.push_back(exr.channels.at(layer + names[c])[i]);
    return out;
}

class Passes : public ::testing::Test {
  protected:
    void SetUp() override { writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f); }
    TempDir tmp;
};

TEST_F(Passes, TheExrBeautyIsThePfmBitForBit) {
    for (const char* render : {R"(illumination="hard" AA="true")",
                               R"(illumination="montecarlo" samples="4" max_depth="2")"}) {
        SCOPED_TRACE(render);
        const Image pfm = bde::render::render(tmp, planeScene(render));
        const Rendered exr = renderExr(tmp, planeScene(render));
        ASSERT_EQ(exr.exr.width, 24);
        ASSERT_EQ(exr.exr.height, 18);
        EXPECT_TRUE(test::sameBits(interleaved(exr.exr, "", "RGB"), pfm.rgb, "beauty"));
        EXPECT_EQ(exr.exr.channels.size(), 3u);  // no passes unless asked for
    }
}

TEST_F(Passes, APlanesPassesAreItsClosedForms) {
    const Rendered r = renderExr(
        tmp, planeScene(
                 R"(illumination="montecarlo" samples="8" passes="albedo normal depth samples")"));
    const auto& ch = r.exr.channels;
    for (const char* name :
         {"albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z", "Z", "samples.V"})
        ASSERT_TRUE(ch.count(name)) << name;
    const Camera camera(planeCamera(), 24, 18);
    for (int y = 0; y < 18; ++y)
        for (int x = 0; x < 24; ++x) {
            const std::size_t k = std::size_t(y) * 24 + x;
            // Every path goes through the pixel centre (no AA) and meets the plane.
            EXPECT_FLOAT_EQ(ch.at("albedo.R")[k], 0.3f);
            EXPECT_FLOAT_EQ(ch.at("albedo.G")[k], 0.5f);
            EXPECT_FLOAT_EQ(ch.at("albedo.B")[k], 0.7f);
            EXPECT_FLOAT_EQ(ch.at("normal.X")[k], 0.0f);
            EXPECT_FLOAT_EQ(ch.at("normal.Y")[k], 0.0f);
            EXPECT_FLOAT_EQ(ch.at("normal.Z")[k], 1.0f);  // towards the camera
            const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
            const float distance = -ray.origin.z() / ray.direction.z() * ray.direction.norm();
            EXPECT_NEAR(ch.at("Z")[k], distance, 1e-5f * distance);
            EXPECT_EQ(ch.at("samples.V")[k], 8.0f);
        }
}

TEST_F(Passes, TheEmissionPassIsTheEmissionTheCameraSees) {
    // An emissive plane, its emission scaled by the exposure, everywhere; the light it
    // reflects (from the point light) is in the beauty only.
    const Rendered r =
        renderExr(tmp, std::string("<scene>") + kPlaneCamera +
                           R"(<render width="24" height="18" illumination="montecarlo"
        samples="4" exposure="2" passes="emission"/><data d_path="plane.xyz"/>
        <material diffuse="0.3 0.5 0.7" emission="2 1 0.5"/>
        <light position="0 0 1" intensity="1 1 1"/></scene>)");
    const auto& ch = r.exr.channels;
    for (const char* name : {"emission.R", "emission.G", "emission.B"})
        ASSERT_TRUE(ch.count(name)) << name;
    for (std::size_t k = 0; k < 24 * 18; ++k) {
        EXPECT_FLOAT_EQ(ch.at("emission.R")[k], 4.0f);
        EXPECT_FLOAT_EQ(ch.at("emission.G")[k], 2.0f);
        EXPECT_FLOAT_EQ(ch.at("emission.B")[k], 1.0f);
        EXPECT_GT(ch.at("R")[k], 4.0f);
    }
}

TEST_F(Passes, PixelsThatMissHaveNoDepthAndAveragedFirstHits) {
    writePlane(tmp.file("plane.xyz"), 0.2f, 0.01f);  // smaller than the view
    const Rendered r = renderExr(tmp, planeScene(R"(illumination="hard" AA="true")"),
                                 "--passes albedo,depth,samples");
    const auto& ch = r.exr.channels;
    EXPECT_EQ(ch.count("normal.X"), 0u);
    EXPECT_EQ(ch.at("Z")[0], ImagePasses::kNoDepth);  // a corner sees nothing
    EXPECT_EQ(ch.at("albedo.R")[0], 0.0f);
    EXPECT_EQ(ch.at("samples.V")[0], 4.0f);  // AA: 4 rays per pixel
    const std::size_t centre = 9 * 24 + 12;
    EXPECT_FLOAT_EQ(ch.at("albedo.R")[centre], 0.3f);
    int partial = 0;  // pixels on the plane's rim average hits and misses
    for (float a : ch.at("albedo.G")) partial += a > 0 && a < 0.5f;
    EXPECT_GT(partial, 0);
}

TEST_F(Passes, HalfFloatsForColourAlbedoAndNormalOnly) {
    const Rendered full =
        renderExr(tmp, planeScene(R"(illumination="hard" passes="albedo normal depth samples")"));
    const Rendered half = renderExr(tmp, planeScene(R"(illumination="hard")"),
                                    "--half --passes albedo,normal,depth,samples");
    for (const auto& [name, isHalf] : half.exr.isHalf) {
        const bool expected = name != "Z" && name != "samples.V";
        EXPECT_EQ(isHalf, expected) << name;
        EXPECT_FALSE(full.exr.isHalf.at(name)) << name;
        const auto& a = full.exr.channels.at(name);
        const auto& b = half.exr.channels.at(name);
        for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_NEAR(b[i], a[i], expected ? 1e-3f * std::abs(a[i]) + 1e-7f : 0.0f) << name;
    }
}

TEST_F(Passes, RefusalsNameWhatWasExpected) {
    test::writeText(tmp.file("scene.xml"), planeScene(R"(illumination="hard")"));
    auto r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.png") +
                       " --passes depth");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.stderrText.find("passes and half floats need an .exr output"), std::string::npos)
        << r.stderrText;
    test::writeText(tmp.file("scene.xml"), planeScene(R"(passes="albedo colour")"));
    r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.exr"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.stderrText.find("line 1: render passes: 'colour': expected names among albedo "
                                "normal depth samples"),
              std::string::npos)
        << r.stderrText;
    test::writeText(tmp.file("broken.exr"), "not an exr");
    EXPECT_THROW(
        {
            try {
                io::readExr(tmp.file("broken.exr"));
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(
                              "broken.exr: not an OpenEXR file: expected its magic number"),
                          std::string::npos)
                    << e.what();
                throw;
            }
        },
        InputError);
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The renderer against the closed-form answers of docs/scene-xml.md, through the real
// bde-render binary with PFM output: the lit plane, a hard shadow, the furnace sphere,
// the camera inside an emissive sphere; determinism across thread counts; qmc against
// random sampling; the camera's rays.
#include <cmath>
#include <random>

#include "bde/io/image_io.h"
#include "bde/render/camera.h"

#include "render_support.h"

namespace bde::render {
namespace {

using test::TempDir;

TEST(Render, LitPlaneMatchesTheClosedFormInHardAndMonteCarloDepthZero) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f);
    for (const char* illumination : {"hard", "montecarlo"}) {
        SCOPED_TRACE(illumination);
        Image img =
            render(tmp, std::string("<scene>") + kPlaneCamera +
                            "<render width=\"48\" height=\"48\" surfel_radius=\"0.008\" "
                            "max_depth=\"0\" samples=\"1\" illumination=\"" +
                            illumination +
                            "\"/><data d_path=\"plane.xyz\"/><material diffuse=\"0.5 0.5 0.5\"/>"
                            "<light position=\"0 0 1\" intensity=\"1 1 1\"/></scene>");
        expectLitPlane(img, planeCamera());
    }
    // The thesis's unaccelerated path (every ray against every surfel) gives the same image.
    auto scene = [](const char* accel) {
        return std::string("<scene>") + kPlaneCamera +
               "<render width=\"24\" height=\"24\" surfel_radius=\"0.008\" illumination=\"hard\" "
               "kd_accel=\"" +
               accel +
               "\"/><data d_path=\"plane.xyz\"/><material diffuse=\"0.5 0.5 0.5\"/>"
               "<light position=\"0 0 1\" intensity=\"1 1 1\"/></scene>";
    };
    Image tree = render(tmp, scene("true")), brute = render(tmp, scene("false"));
    EXPECT_TRUE(test::sameBits(tree.rgb, brute.rgb, "pixels"));
}

TEST(Render, EachChannelCarriesItsOwnAlbedoAndIntensity) {
    // A coloured material under a coloured light: every channel its own product, so a
    // swapped, dropped or averaged channel shows.
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f);
    const Image img = render(tmp, std::string("<scene>") + kPlaneCamera +
                                      R"(<render width="24" height="24" surfel_radius="0.008"
                illumination="hard"/><data d_path="plane.xyz"/><material diffuse="0.2 0.5 0.8"/>
                <light position="0 0 1" intensity="3 1 0.5"/></scene>)");
    expectLitPlane(img, planeCamera(), {0.6, 0.5, 0.4});
}

TEST(Render, EstimatesMissingNormalsAndLeavesOutDiscsWithoutOne) {
    // The plane without normals (x y z only) plus one point far from everything: with
    // max_dist the plane gets its normals (two-sided, so the sign does not matter and the
    // closed form still holds) and the lone point, with no neighbours, is left out.
    TempDir tmp;
    std::string xyz;
    char line[64];
    for (int i = -100; i <= 100; ++i)
        for (int j = -100; j <= 100; ++j) {
            std::snprintf(line, sizeof line, "%.3f %.3f 0\n", i * 0.01, j * 0.01);
            xyz += line;
        }
    xyz += "5 5 5\n";
    test::writeText(tmp.file("plane.xyz"), xyz);
    test::writeText(
        tmp.file("scene.xml"),
        std::string("<scene>") + kPlaneCamera +
            R"(<render width="32" height="32" surfel_radius="0.008" max_dist="0.03" illumination="hard"/>
        <data d_path="plane.xyz"/><material diffuse="0.5 0.5 0.5"/><light position="0 0 1" intensity="1 1 1"/></scene>)");
    auto r = test::run(kRender + " " + tmp.file("scene.xml") + " -o " + tmp.file("out.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find(
                  "40401 surfels (0 invalid points dropped, 40401 normals estimated, 1 discs "
                  "left out without a normal"),
              std::string::npos)
        << r.stderrText;
    expectLitPlane(io::readPfm(tmp.file("out.pfm")), planeCamera());
}

TEST(Render, APhongLobeOnAGlossyPlaneFollowsTheContractsBrdfPerPixel) {
    // f = diffuse / pi + specular (phong + 8) / (8 pi) max(0, n.h)^phong, lit by a point
    // light off to one side, so that the highlight moves across the image.
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.7f, 0.01f);
    const Eigen::Vector3d light(0.25, 0.1, 0.6);
    const double kd = 0.2, ks = 0.3, phong = 20;
    const Image img = render(
        tmp, std::string("<scene>") + kPlaneCamera +
                 R"(<render width="32" height="32" illumination="hard"/><data d_path="plane.xyz"/>
                    <material diffuse="0.2 0.2 0.2" specular="0.3 0.3 0.3" phong="20"/>
                    <light position="0.25 0.1 0.6" intensity="1 1 1"/></scene>)");
    Camera camera(planeCamera(), img.width, img.height);
    double highest = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Ray ray = camera.ray(x + 0.5f, y + 0.5f);
            const float t = -ray.origin.z() / ray.direction.z();
            const Eigen::Vector3d p = (ray.origin + t * ray.direction).cast<double>();
            const Eigen::Vector3d n(0, 0, 1), l = (light - p).normalized(),
                                              v = (Eigen::Vector3d(0, 0, 1) - p).normalized();
            const double specular = ks * (phong + 8) / (8 * M_PI) *
                                    std::pow(std::max(0.0, n.dot((l + v).normalized())), phong);
            const double expected = (kd / M_PI + specular) * n.dot(l) / (light - p).squaredNorm();
            ASSERT_NEAR(img.pixel(x, y)[0], expected, 0.02 * expected) << "pixel " << x << "," << y;
            highest = std::max(highest, specular / (kd / M_PI));
        }
    EXPECT_GT(highest, 3.0);  // the highlight dominates somewhere: a wrong lobe shows
}

TEST(Render, RussianRouletteKeepsTheMean) {
    // Inside an emissive sphere of albedo 0.8 at depth 12, the series sums to
    // E (1 - 0.8^13) / 0.2: most of it after the third bounce, where roulette starts, so
    // survivors not weighted by 1/q would fall far short.
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 20000, 1.0f);
    const double expected = 1.0 * (1 - std::pow(0.8, 13)) / (1 - 0.8);
    for (const char* roulette : {"false", "true"}) {
        SCOPED_TRACE(roulette);
        const Image img = render(
            tmp,
            std::string(
                R"(<scene><camera p_x="0" p_y="0" p_z="0" d_x="0" d_y="0" d_z="-1" up_x="0" up_y="1" up_z="0" angle_y="60"/>
            <render width="16" height="16" illumination="montecarlo" samples="64" surfel_radius="0.03" max_depth="12" roulette=")") +
                roulette +
                R"("/><data d_path="sphere.xyz"/><material diffuse="0.8 0.8 0.8" emission="1 1 1"/></scene>)");
        double sum = 0;
        for (int i = 0; i < img.width * img.height; ++i) sum += img.rgb[3 * i];
        EXPECT_NEAR(sum / (img.width * img.height), expected, 0.02 * expected);
    }
}

TEST(Render, AnOccluderMakesTheShadowExactlyDark) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f);
    // One big disc at z = 0.5 between the light (0, 0, 2) and the plane's centre.
    const std::string xml =
        std::string("<scene>") +
        R"(<camera p_x="0" p_y="-1.5" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>)"
        R"(<render width="40" height="40" surfel_radius="0.008" illumination="hard"/>)"
        R"(<data d_path="plane.xyz"/><material diffuse="0.5 0.5 0.5"/>)"
        R"(<object path="occluder.xyz"><material diffuse="0.5 0.5 0.5"/></object>)"
        R"(<light position="0 0 2" intensity="1 1 1"/></scene>)";
    // The occluder needs a radius of its own: a radius field in its file.
    test::writeText(tmp.file("occluder.bde"),
                    "2\nfields x y z nx ny nz radius\npoints 1\n0 0 0.5 0 0 1 0.1\n");
    std::string withRadius = xml;
    withRadius.replace(withRadius.find("occluder.xyz"), 12, "occluder.bde");
    Image img = render(tmp, withRadius);
    CameraDesc cam;
    cam.position = {0, -1.5f, 3};
    cam.lookAt = {0, 0, 0};
    cam.up = {0, 1, 0};
    cam.angleY = 30;
    Camera camera(cam, 40, 40);
    int dark = 0, lit = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            Ray ray = camera.ray(x + 0.5f, y + 0.5f);
            // Skip pixels that see the occluder itself.
            const float tOcc = (0.5f - ray.origin.z()) / ray.direction.z();
            const Eigen::Vector3f q = ray.origin + tOcc * ray.direction;
            if (q.head<2>().norm() < 0.11f) continue;
            const float t = -ray.origin.z() / ray.direction.z();
            const Eigen::Vector3f p = ray.origin + t * ray.direction;
            // The shadow of a disc of radius 0.1 at height 0.5 under a light at height 2:
            // radius 0.1 * 2 / 1.5 = 0.133 on the plane.
            const float r = p.head<2>().norm();
            if (r < 0.12f) {
                EXPECT_EQ(img.pixel(x, y)[0], 0.0f) << x << "," << y;
                ++dark;
            } else if (r > 0.15f && std::abs(p.x()) < 0.99f && std::abs(p.y()) < 0.99f) {
                EXPECT_GT(img.pixel(x, y)[0], 0.0f);
                ++lit;
            }
        }
    EXPECT_GT(dark, 10);
    EXPECT_GT(lit, 100);
}

// Pixels whose ray meets the unit sphere at (0, 0, 0) head-on enough (|cos| > 0.5): at
// grazing angles a ray can slip between discs, so the silhouette is left out.
std::vector<std::pair<int, int>> facingSpherePixels(const CameraDesc& cam, int w, int h) {
    Camera camera(cam, w, h);
    std::vector<std::pair<int, int>> out;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Ray r = camera.ray(x + 0.5f, y + 0.5f);
            const float b = r.origin.dot(r.direction), c = r.origin.squaredNorm() - 1;
            const float disc = b * b - c;
            if (disc <= 0) continue;
            const float t = -b - std::sqrt(disc);
            const Eigen::Vector3f p = r.origin + t * r.direction;
            if (std::abs(p.normalized().dot(r.direction)) > 0.5f) out.push_back({x, y});
        }
    return out;
}

TEST(Render, FurnaceSphereConvergesToItsAlbedo) {
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 20000, 1.0f);
    Image img = render(
        tmp,
        R"(<scene><camera p_x="0" p_y="0" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="45"/>
        <render width="32" height="32" illumination="montecarlo" samples="64" max_depth="4" ambient="1 1 1" surfel_radius="0.03"/>
        <data d_path="sphere.xyz"/><material diffuse="0.5 0.5 0.5"/></scene>)");
    CameraDesc cam;
    cam.position = {0, 0, 3};
    cam.angleY = 45;
    auto pixels = facingSpherePixels(cam, 32, 32);
    ASSERT_GT(pixels.size(), 150u);
    double sum = 0;
    for (auto [x, y] : pixels) {
        EXPECT_NEAR(img.pixel(x, y)[0], 0.5f, 0.03f) << x << "," << y;
        sum += img.pixel(x, y)[0];
    }
    EXPECT_NEAR(sum / pixels.size(), 0.5, 0.01);
    EXPECT_EQ(img.pixel(0, 0)[0], 1.0f);  // the background is the environment
}

TEST(Render, InsideAnEmissiveSphereTheSeriesSumsAsTheContractSays) {
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 20000, 1.0f);
    for (int depth : {0, 1, 3}) {
        SCOPED_TRACE(depth);
        Image img = render(
            tmp,
            std::string(
                R"(<scene><camera p_x="0" p_y="0" p_z="0" d_x="0" d_y="0" d_z="-1" up_x="0" up_y="1" up_z="0" angle_y="60"/>
            <render width="24" height="24" illumination="montecarlo" samples="16" surfel_radius="0.03" max_depth=")") +
                std::to_string(depth) +
                R"("/><data d_path="sphere.xyz"/><material diffuse="0.5 0.5 0.5" emission="2 2 2"/></scene>)");
        const double expected = 2.0 * (1 - std::pow(0.5, depth + 1)) / (1 - 0.5);
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) ASSERT_NEAR(img.pixel(x, y)[0], expected, 0.02 * expected);
    }
}

TEST(Render, TheSameSeedGivesTheSameImageWhateverTheThreads) {
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 5000, 1.0f);
    const std::string xml =
        R"(<scene><camera p_x="0.5" p_y="0.8" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="45"/>
        <render width="40" height="30" illumination="montecarlo" samples="8" max_depth="3" AA="true" ambient="0.3 0.3 0.3" sampler="random" seed="7"/>
        <data d_path="sphere.xyz"/><material diffuse="0.6 0.5 0.4" specular="0.2 0.2 0.2" phong="20" emission="0.05 0.02 0"/>
        <light position="2 2 2" intensity="3 3 3"/></scene>)";
    // (The faint emission: the pixels that show it estimate it from camera rays of their own.)
    for (const char* sampler : {"random", "deterministic", "qmc"}) {
        SCOPED_TRACE(sampler);
        std::string scene = xml;
        scene.replace(scene.find("random"), 6, sampler);
        Image one = render(tmp, scene, "--threads 1");
        Image two = render(tmp, scene, "--threads 2");
        EXPECT_TRUE(test::sameBits(one.rgb, two.rgb, "pixels"));
        Image other = render(tmp, scene, "--threads 2 --seed 8");
        if (std::string(sampler) != "deterministic") {  // the same grid whatever the seed
            EXPECT_FALSE(test::sameBits(one.rgb, other.rgb, "pixels"));
        }
    }
}

TEST(Render, TheBvhTheKdTreeAndBruteForceRenderTheSameImage) {
    // Montecarlo paths bounce among overlapping discs, each tracer answering every ray:
    // the same closest hits give the same image, bit for bit.
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 3000, 1.0f);
    const std::string xml =
        R"(<scene><camera p_x="0.5" p_y="0.8" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="45"/>
        <render width="24" height="18" illumination="montecarlo" samples="4" max_depth="3" ambient="0.3 0.3 0.3" ACCEL/>
        <data d_path="sphere.xyz"/><material diffuse="0.6 0.5 0.4" specular="0.2 0.2 0.2" phong="20"/>
        <light position="2 2 2" intensity="3 3 3"/></scene>)";
    const auto renderWith = [&](const std::string& accel) {
        std::string scene = xml;
        scene.replace(scene.find("ACCEL"), 5, accel);
        return render(tmp, scene);
    };
    const Image bvh = renderWith(R"(accelerator="bvh")");
    EXPECT_TRUE(test::sameBits(bvh.rgb, renderWith(R"(accelerator="kdtree")").rgb, "pixels"));
    EXPECT_TRUE(test::sameBits(bvh.rgb, renderWith(R"(kd_accel="false")").rgb, "pixels"));
    EXPECT_TRUE(test::sameBits(bvh.rgb, renderWith("").rgb, "pixels"));  // the default
    EXPECT_GT(*std::max_element(bvh.rgb.begin(), bvh.rgb.end()), 0.1f);
}

TEST(Render, HardModeAddsAmbientTimesMaterialAmbientAndEmission) {
    // No light: every pixel on the plane is exactly ambient x material ambient + emission,
    // per channel; the background is the ambient environment.
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.7f, 0.01f);
    const Image img = render(
        tmp, std::string("<scene>") + kPlaneCamera +
                 R"(<render width="16" height="16" illumination="hard" ambient="0.2 0.4 0.8"/>
                <data d_path="plane.xyz"/><material ambient="0.5 0.25 1" emission="0.1 0.2 0.3"/></scene>)");
    const float expected[3] = {0.2f * 0.5f + 0.1f, 0.4f * 0.25f + 0.2f, 0.8f * 1.0f + 0.3f};
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(img.pixel(x, y)[c], expected[c], 1e-6f)
                    << x << "," << y << " channel " << c;
}

TEST(Render, UnlitShowsThePointsSrgbColoursAsLinearAlbedo) {
    TempDir tmp;
    std::string s;
    for (int i = -70; i <= 70; ++i)
        for (int j = -70; j <= 70; ++j) {
            char line[96];
            std::snprintf(line, sizeof line, "%.3f %.3f 0 0 0 1 200 64 9\n", i * 0.01, j * 0.01);
            s += line;
        }
    // A BDE v2 cloud: positions, normals and 8-bit sRGB colours.
    test::writeText(tmp.file("c.bde"), "2\nfields x y z nx ny nz red green blue\npoints " +
                                           std::to_string(141 * 141) + "\n" + s);
    const Image img = render(
        tmp,
        std::string("<scene>") + kPlaneCamera +
            R"(<render width="8" height="8" illumination="unlit"/><data d_path="c.bde"/></scene>)");
    // sRGB decoded exactly (IEC 61966-2-1), each channel on its own.
    auto linear = [](double c) {
        c /= 255;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            ASSERT_NEAR(img.pixel(x, y)[0], linear(200), 1e-5);
            ASSERT_NEAR(img.pixel(x, y)[1], linear(64), 1e-5);
            ASSERT_NEAR(img.pixel(x, y)[2], linear(9), 1e-5);
        }
}

TEST(Render, ExposureScalesRadianceAndPngEncodesSrgbClamped) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.7f, 0.01f);
    const std::string xml =
        std::string("<scene>") + kPlaneCamera +
        R"(<render width="16" height="16" illumination="hard"/><data d_path="plane.xyz"/>
        <material diffuse="0.5 0.5 0.5"/><light position="0 0 1" intensity="1 1 1"/></scene>)";
    const Image once = render(tmp, xml);
    std::string doubled = xml;
    doubled.replace(doubled.find("illumination"), 12, "exposure=\"2\" illumination");
    const Image twice = render(tmp, doubled);
    for (std::size_t i = 0; i < once.rgb.size(); ++i) ASSERT_EQ(twice.rgb[i], 2 * once.rgb[i]);
    // PNG: 8-bit sRGB of clamp(value, 0, 1), at values the sRGB curve pins down.
    Image known(4, 1);
    const float values[4] = {0.5f, 0.002f, 1.5f, -0.2f};
    const unsigned char encoded[4] = {188, 7, 255, 0};  // 0.7354 x 255, 0.02584 x 255
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c) known.pixel(x, 0)[c] = values[x];
    io::writePng(known, tmp.file("k.png"));
    const Image8 back = io::readPng(tmp.file("k.png"));
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(back.pixel(x, 0)[c], encoded[x]) << "value " << values[x];
}

TEST(Render, QmcHasLowerErrorThanRandomAtEqualSamples) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 2.0f, 0.02f);
    writeSphere(tmp.file("ball.xyz"), 4000, 0.3f);
    // A ball on a plane under a uniform sky: its soft contact shadow is all indirect light.
    auto scene = [](const char* sampler, int samples) {
        return std::string(
                   R"(<scene><camera p_x="0" p_y="-2" p_z="1.5" d_x="0" d_y="0" d_z="0.2" up_x="0" up_y="0" up_z="1" angle_y="40"/>
            <render width="24" height="24" illumination="montecarlo" max_depth="2" ambient="1 1 1" surfel_radius="0.02" sampler=")") +
               sampler + "\" samples=\"" + std::to_string(samples) + R"("/>
            <data d_path="plane.xyz"/><material diffuse="0.5 0.5 0.5"/>
            <object path="ball.xyz"><transform translate="0 0 0.3"/><material diffuse="0.7 0.7 0.7"/></object></scene>)";
    };
    // The reference: many random paths, not qmc's own (which would share its errors).
    Image reference = render(tmp, scene("random", 1024));
    auto rmse = [&](const Image& img) {
        double sum = 0;
        for (std::size_t i = 0; i < img.rgb.size(); ++i)
            sum += std::pow(img.rgb[i] - reference.rgb[i], 2);
        return std::sqrt(sum / img.rgb.size());
    };
    const double qmc = rmse(render(tmp, scene("qmc", 16)));
    const double random = rmse(render(tmp, scene("random", 16)));
    EXPECT_LT(qmc, random) << "qmc " << qmc << " random " << random;
}

TEST(Render, BadScenesExitTwoWithTheLineAndAttribute) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.1f, 0.01f);
    test::writeText(
        tmp.file("bad.xml"),
        "<scene>\n<data d_path=\"plane.xyz\"/>\n<render samples=\"many\"/>\n</scene>\n");
    auto r = test::run(kRender + " " + tmp.file("bad.xml") + " -o " + tmp.file("o.png"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText,
              "bde-render: error: " + tmp.file("bad.xml") +
                  ": line 3: render samples: expected an integer in [1, 1048576], found 'many'\n");
    EXPECT_FALSE(std::filesystem::exists(tmp.file("o.png")));
    r = test::run(kRender + " " + tmp.file("bad.xml") + " -o " + tmp.file("o.jpg"));
    EXPECT_EQ(r.exitCode, 2);  // the scene is read first
}

TEST(Camera, RaysFollowTheThesisParameters) {
    CameraDesc c;
    c.position = {0, 0, 5};
    c.lookAt = {0, 0, 0};
    c.up = {0, 1, 0};
    c.angleX = 90;
    Camera cam(c, 200, 100);
    EXPECT_NEAR(cam.angleX(), 90.0f, 1e-4f);
    EXPECT_NEAR(cam.angleY(), 2 * std::atan(0.5) * 180 / M_PI, 1e-3);  // from the aspect
    Ray centre = cam.ray(100, 50);
    EXPECT_NEAR(centre.direction.z(), -1.0f, 1e-6f);
    Ray right = cam.ray(200, 50);  // right edge: 45 degrees
    EXPECT_NEAR(right.direction.x(), std::sqrt(0.5f), 1e-6f);
    float tMin, tMax;
    c.hither = 1;
    c.yon = 10;
    Camera clipped(c, 200, 100);
    clipped.clip(right, tMin, tMax);
    EXPECT_NEAR(tMin, std::sqrt(2.0f), 1e-5f);  // hither is along the view axis
    c.model = CameraDesc::Model::Orthographic;
    c.orthoWidth = 4;
    Camera ortho(c, 200, 100);
    Ray r = ortho.ray(200, 0);
    EXPECT_NEAR(r.origin.x(), 2.0f, 1e-6f);
    EXPECT_NEAR(r.origin.y(), 1.0f, 1e-6f);
    EXPECT_NEAR(r.direction.z(), -1.0f, 1e-6f);
    // Frustum culling: the view is x in [-2, 2], y in [-1, 1], depth in [1, 10] (camera
    // at z = 5 looking down -z: z in [-5, 4]); a surfel of radius 0.1 may be seen within
    // 0.1 of it.
    EXPECT_TRUE(ortho.mayBeSeen({0, 0, -2}, 0.1f));
    EXPECT_TRUE(ortho.mayBeSeen({2.09f, 1.09f, -2}, 0.1f));  // its rim reaches the corner
    EXPECT_FALSE(ortho.mayBeSeen({2.11f, 0, -2}, 0.1f));     // beside the image
    EXPECT_FALSE(ortho.mayBeSeen({0, -1.11f, -2}, 0.1f));
    EXPECT_TRUE(ortho.mayBeSeen({0, 0, 4.05f}, 0.1f));    // reaches the hither plane
    EXPECT_FALSE(ortho.mayBeSeen({0, 0, 4.2f}, 0.1f));    // before hither
    EXPECT_FALSE(ortho.mayBeSeen({0, 0, 6}, 0.1f));       // behind the camera
    EXPECT_FALSE(ortho.mayBeSeen({0, 0, -5.11f}, 0.1f));  // beyond yon
}

TEST(Camera, ASpheresImageBoundsHoldEveryPointOfItsProjection) {
    CameraDesc c;
    c.position = {0.3f, -0.2f, 2};
    c.lookAt = {0, 0, 0};
    c.angleY = 50;
    const Camera camera(c, 64, 48);
    std::mt19937 rng(3);
    std::normal_distribution<float> gauss;
    for (const Eigen::Vector3f& centre :
         {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.8f, 0.5f, -1), Eigen::Vector3f(-3, 2, 1)}) {
        const float r = 0.25f;
        const auto box = camera.imageBounds(centre, r);
        ASSERT_TRUE(box);
        for (int i = 0; i < 2000; ++i) {
            const Eigen::Vector3f p =
                centre + r * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
            // The image position of p: where the ray from the camera through it lands.
            const Eigen::Vector3f d = (p - c.position).normalized();
            const Eigen::Vector3f forward = (c.lookAt - c.position).normalized();
            const Eigen::Vector3f right = forward.cross(c.up).normalized(),
                                  up = right.cross(forward);
            const float sx = d.dot(right) / d.dot(forward) /
                             std::tan(camera.angleX() * float(M_PI) / 360),
                        sy = d.dot(up) / d.dot(forward) /
                             std::tan(camera.angleY() * float(M_PI) / 360);
            const Eigen::Vector2f q((sx + 1) * 32, (1 - sy) * 24);
            EXPECT_TRUE(box->exteriorDistance(q) < 1e-3f) << q.transpose();
        }
    }
    // A sphere reaching the camera's plane could show anywhere.
    EXPECT_FALSE(camera.imageBounds(c.position + Eigen::Vector3f(0, 0.1f, 0), 0.2f));
    EXPECT_FALSE(camera.imageBounds(Eigen::Vector3f(0.6f, -0.4f, 4), 0.2f));  // behind
}

TEST(Render, ACloudFromStdinThroughAPipeline) {
    // bde-normals scan.pcd - | bde-render scene.xml with d_path="-".
    TempDir tmp;
    test::writeText(
        tmp.file("scene.xml"),
        R"(<scene><camera p_x="-0.02" p_y="0.11" p_z="0.45" d_x="-0.02" d_y="0.11" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>
                    <render width="64" height="36" illumination="hard" ambient="0.1 0.1 0.1"/>
                    <data d_path="-"/><material diffuse="0.8 0.7 0.6"/><light position="0.3 0.4 0.5" intensity="0.6 0.6 0.6"/></scene>)");
    auto r = test::run(test::toolPath("bde-normals") + " " + test::dataPath("bun_zipper_res3.ply") +
                       " - -q | " + kRender + " " + tmp.file("scene.xml") + " -o " +
                       tmp.file("bunny.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("1889 surfels"), std::string::npos) << r.stderrText;
    Image img = io::readPfm(tmp.file("bunny.pfm"));
    float brightest = 0;
    for (float v : img.rgb) brightest = std::max(brightest, v);
    EXPECT_GT(brightest, 0.1f);           // the bunny is there and lit
    EXPECT_EQ(img.pixel(0, 0)[0], 0.1f);  // the background is the ambient environment
}

TEST(Render, BlendingOverlappingDiscsBringsShadingCloserToTheSmoothSurface) {
    // A coarse sphere lit from the camera: Lambert's closed form on the true sphere
    // against the disc model with and without the thesis's blend (w = 1 - d / r).
    TempDir tmp;
    writeSphere(tmp.file("sphere.xyz"), 600, 1.0f);
    auto scene = [](bool blend) {
        return std::string(
                   R"(<scene><camera p_x="0" p_y="0" p_z="3" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="45"/>
            <render width="48" height="48" illumination="hard" surfel_radius="0.14" blend=")") +
               (blend ? "true" : "false") +
               R"("/><data d_path="sphere.xyz"/><material diffuse="0.5 0.5 0.5"/><light position="0 0 3" intensity="1 1 1"/></scene>)";
    };
    Image plain = render(tmp, scene(false)), blended = render(tmp, scene(true));
    CameraDesc cam;
    cam.position = {0, 0, 3};
    cam.angleY = 45;
    Camera camera(cam, 48, 48);
    double errPlain = 0, errBlend = 0;
    int count = 0;
    for (auto [x, y] : facingSpherePixels(cam, 48, 48)) {
        Ray r = camera.ray(x + 0.5f, y + 0.5f);
        const float b = r.origin.dot(r.direction), c = r.origin.squaredNorm() - 1;
        const float t = -b - std::sqrt(b * b - c);
        const Eigen::Vector3f p = r.origin + t * r.direction;
        const Eigen::Vector3f toLight = Eigen::Vector3f(0, 0, 3) - p;
        const double expected =
            0.5 / M_PI * p.normalized().dot(toLight.normalized()) / toLight.squaredNorm();
        errPlain += std::pow(plain.pixel(x, y)[0] - expected, 2);
        errBlend += std::pow(blended.pixel(x, y)[0] - expected, 2);
        ++count;
    }
    ASSERT_GT(count, 300);
    EXPECT_LT(errBlend, 0.8 * errPlain) << "rms plain " << std::sqrt(errPlain / count)
                                        << ", blended " << std::sqrt(errBlend / count);
}

TEST(Render, ASavedTreeIsUsedWhenItMatchesAndRefusedWhenNot) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.3f, 0.01f);
    const std::string xml =
        std::string("<scene>") + kPlaneCamera +
        R"(<render width="16" height="16" surfel_radius="0.008" illumination="hard"/><data d_path="plane.xyz"/>
        <material diffuse="0.5 0.5 0.5"/><light position="0 0 1" intensity="1 1 1"/></scene>)";
    test::writeText(tmp.file("scene.xml"), xml);
    ASSERT_EQ(test::run(test::toolPath("bde-kdbuild") + " " + tmp.file("scene.xml") + " -o " +
                        tmp.file("s.kdt") + " -q")
                  .exitCode,
              0);
    auto r = test::run(kRender + " " + tmp.file("scene.xml") + " --tree " + tmp.file("s.kdt") +
                       " -o " + tmp.file("a.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("(loaded)"), std::string::npos) << r.stderrText;
    // Another radius makes other surfels: the saved tree no longer fits.
    std::string other = xml;
    other.replace(other.find("0.008"), 5, "0.009");
    test::writeText(tmp.file("other.xml"), other);
    r = test::run(kRender + " " + tmp.file("other.xml") + " --tree " + tmp.file("s.kdt") + " -o " +
                  tmp.file("b.pfm"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText,
              "bde-render: error: " + tmp.file("s.kdt") +
                  ": cloud: built over a different cloud (positions, normals or radii differ); "
                  "rebuild it with bde-kdbuild\n");
    EXPECT_FALSE(std::filesystem::exists(tmp.file("b.pfm")));
}

// A tree bde-kdbuild builds from a cloud, by any path, is one bde-render accepts for the
// scene that renders that cloud untransformed, and renders the same image as no tree.
class TreeOfACloud : public ::testing::Test {
  protected:
    TempDir tmp;
    const std::string kdbuild = test::toolPath("bde-kdbuild");

    // The bunny scene around `cloud` (d_path), rendered with and without the tree built by
    // `build` (a shell command writing tmp/t.kdt): both runs succeed, the tree is loaded
    // and the images are identical.
    void expectTreeFits(const std::string& cloud, const std::string& build,
                        const std::string& renderAttributes = "") {
        SCOPED_TRACE(build);
        test::writeText(
            tmp.file("scene.xml"),
            R"(<scene><camera p_x="-0.02" p_y="0.11" p_z="0.45" d_x="-0.02" d_y="0.11" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>
                <render width="48" height="27" illumination="hard" )" +
                renderAttributes + R"(/><data d_path=")" + cloud + R"("/>
                <material diffuse="0.8 0.7 0.6"/><light position="0.3 0.4 0.5" intensity="0.6 0.6 0.6"/></scene>)");
        std::filesystem::remove(tmp.file("t.kdt"));
        auto r = test::run(build);
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        r = test::run(kdbuild + " --check " + tmp.file("t.kdt") + " " + tmp.file("scene.xml"));
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        r = test::run(kRender + " " + tmp.file("scene.xml") + " --tree " + tmp.file("t.kdt") +
                      " -o " + tmp.file("tree.pfm"));
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        EXPECT_NE(r.stderrText.find("(loaded)"), std::string::npos) << r.stderrText;
        r = test::run(kRender + " " + tmp.file("scene.xml") + " -q -o " + tmp.file("own.pfm"));
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        const Image withTree = io::readPfm(tmp.file("tree.pfm"));
        const Image ownTree = io::readPfm(tmp.file("own.pfm"));
        EXPECT_TRUE(test::sameBits(withTree.rgb, ownTree.rgb, "pixels"));
        EXPECT_GT(*std::max_element(withTree.rgb.begin(), withTree.rgb.end()), 0.1f);
    }

    // bde-normals' estimate of the small bunny, written to `name`.
    std::string bunnyWithNormals(const std::string& name) {
        const std::string path = tmp.file(name);
        auto r = test::run(test::toolPath("bde-normals") + " " +
                           test::dataPath("bun_zipper_res3.ply") + " " + path + " -q");
        EXPECT_EQ(r.exitCode, 0) << r.stderrText;
        return path;
    }
};

TEST_F(TreeOfACloud, FromTheCloudFile) {
    const std::string cloud = bunnyWithNormals("bunny.ply");
    expectTreeFits(cloud, kdbuild + " " + cloud + " -o " + tmp.file("t.kdt") + " -q");
    // OUT as the second positional argument, as bde-convert and bde-normals take it.
    expectTreeFits(cloud, kdbuild + " " + cloud + " " + tmp.file("t.kdt") + " -q");
}

TEST_F(TreeOfACloud, FromAPipe) {
    const std::string cloud = bunnyWithNormals("bunny.ply");
    expectTreeFits(cloud, test::toolPath("bde-convert") + " " +
                              test::dataPath("bun_zipper_res3.ply") + " - -q | " +
                              test::toolPath("bde-normals") + " - - -q | " + kdbuild + " - -o " +
                              tmp.file("t.kdt") + " -q");
}

TEST_F(TreeOfACloud, FromTheSceneFile) {
    const std::string cloud = bunnyWithNormals("bunny.ply");
    expectTreeFits(cloud,
                   kdbuild + " " + tmp.file("scene.xml") + " -o " + tmp.file("t.kdt") + " -q");
}

TEST_F(TreeOfACloud, WithUnnormalisedNormals) {
    // Normals three times too long, as some exporters write them: both tools normalise.
    std::string xyz;
    for (float x = -0.1f; x <= 0.1f; x += 0.005f)
        for (float y = 0.0f; y <= 0.2f; y += 0.005f) {
            char line[96];
            std::snprintf(line, sizeof line, "%.4f %.4f 0 0.3 0 3\n", x, y);
            xyz += line;
        }
    test::writeText(tmp.file("long.xyz"), xyz);
    expectTreeFits(tmp.file("long.xyz"),
                   kdbuild + " " + tmp.file("long.xyz") + " -o " + tmp.file("t.kdt") + " -q");
}

TEST_F(TreeOfACloud, WithRadiiInTheCloudAndGivenRadii) {
    const std::string cloud = bunnyWithNormals("bunny.ply");
    // A radius field in the cloud (a PLY property, 0.004 on every vertex), which both tools
    // take as it is.
    auto r = test::run(test::toolPath("bde-convert") + " " + cloud + " " + tmp.file("r.ply") +
                       " --ascii -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const std::string ply = test::readText(tmp.file("r.ply"));
    const std::size_t bodyStart = ply.find("end_header\n") + 11;
    std::string withRadii = ply.substr(0, bodyStart - 11) + "property float radius\nend_header\n";
    std::istringstream body(ply.substr(bodyStart));
    for (std::string line; std::getline(body, line);) withRadii += line + " 0.004\n";
    test::writeText(tmp.file("radii.ply"), withRadii);
    expectTreeFits(tmp.file("radii.ply"),
                   kdbuild + " " + tmp.file("radii.ply") + " -o " + tmp.file("t.kdt") + " -q");
    // A radius given on both sides.
    expectTreeFits(cloud, kdbuild + " " + cloud + " --radius 0.003 -o " + tmp.file("t.kdt") + " -q",
                   R"(surfel_radius="0.003" )");
    // And --check of that tree against the cloud alone remembers the radius.
    r = test::run(kdbuild + " --check " + tmp.file("t.kdt") + " " + cloud);
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
}

TEST_F(TreeOfACloud, WithoutNormalsEstimatesThemAsBdeRenderDoes) {
    const std::string cloud = test::dataPath("bunny.pcd");  // 397 points, no normals
    auto r = test::run(kdbuild + " " + cloud + " -o " + tmp.file("t.kdt"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("note: estimated the normals of 397 points as bde-render does"),
              std::string::npos)
        << r.stderrText;
    expectTreeFits(cloud, kdbuild + " " + cloud + " -o " + tmp.file("t.kdt") + " -q");
}

// Runs bde-render on `xml` (in tmp) and returns its stderr; the run must succeed.
std::string warningsOf(const TempDir& tmp, const std::string& xml) {
    test::writeText(tmp.file("w.xml"), xml);
    auto r = test::run(kRender + " " + tmp.file("w.xml") + " -o " + tmp.file("w.pfm"));
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;  // still exit 0: the image is what was asked
    return r.stderrText;
}

TEST(Render, ABlackImageSaysWhy) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 0.3f, 0.01f);
    const std::string plane = R"(<data d_path="plane.xyz"/><material diffuse="0.5 0.5 0.5"/>)";
    // Hard shadows and nothing to light them.
    std::string err = warningsOf(tmp, std::string("<scene>") + kPlaneCamera +
                                          R"(<render width="8" height="8" illumination="hard"/>)" +
                                          plane + "</scene>");
    EXPECT_NE(err.find("bde-render: warning: hard illumination with no light, no emission and no "
                       "ambient: the image will be black"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("bde-render: warning: every pixel is black\n"), std::string::npos) << err;
    // The camera looking away from every surfel.
    err = warningsOf(
        tmp,
        R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="2" up_x="0" up_y="1" up_z="0" angle_y="60"/>
        <render width="8" height="8" illumination="hard"/>)" +
            plane + R"(<light position="0 0 1" intensity="1 1 1"/></scene>)");
    EXPECT_NE(err.find("bde-render: warning: no surfel is in front of the camera (camera at 0 0 1 "
                       "looking at 0 0 2; the surfels lie in [-0.3 -0.3 0] .. [0.3 0.3 0])"),
              std::string::npos)
        << err;
    // A good scene: no warning at all.
    err = warningsOf(tmp, std::string("<scene>") + kPlaneCamera +
                              R"(<render width="8" height="8" illumination="hard"/>)" + plane +
                              R"(<light position="0 0 1" intensity="1 1 1"/></scene>)");
    EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

TEST(Render, StandardInputCanBeReadOnce) {
    TempDir tmp;
    test::writeText(
        tmp.file("two.xml"),
        std::string("<scene>") + kPlaneCamera +
            R"(<render width="8" height="8"/><object path="-"/><object path="-"/></scene>)");
    auto r = test::run(kRender + " " + tmp.file("two.xml") + " -o " + tmp.file("x.pfm") +
                       " < /dev/null");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.stderrText.find("line 1: object path: standard input can be read once: only "
                                "one cloud can be -"),
              std::string::npos)
        << r.stderrText;
}

// The fraction of pixels that differ from the background pixel (0, 0), and the widest
// extent of those, as a fraction of the image's width or height.
void coverage(const Image& img, double& covered, double& extent) {
    const float bg = img.pixel(0, 0)[0];
    int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1, n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (std::abs(img.pixel(x, y)[0] - bg) > 1e-4f) {
                ++n;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
            }
    covered = double(n) / (img.width * img.height);
    extent = std::max(double(x1 - x0 + 1) / img.width, double(y1 - y0 + 1) / img.height);
}

TEST(Render, WithoutACameraTheSurfelsAreFramed) {
    TempDir tmp;
    const Image img = render(
        tmp, R"(<scene><render width="64" height="48" illumination="hard" ambient="0.1 0.1 0.1"/>
                <object path=")" +
                 test::dataPath("bun_zipper_res3.ply") +
                 R"("/><light position="0.3 0.4 0.5" intensity="0.6 0.6 0.6"/></scene>)");
    double covered, extent;
    coverage(img, covered, extent);
    EXPECT_GT(covered, 0.3);
    EXPECT_GT(extent, 0.8);  // fills the frame (the box's corners within a 5% margin), not a dot
    EXPECT_LE(extent, 1.0);
}

TEST(Render, InitWritesASceneThatRendersAGoodFirstPicture) {
    TempDir tmp;
    const std::string cloud = test::dataPath("bun_zipper_res3.ply");
    auto r = test::run(kRender + " --init " + cloud + " -o " + tmp.file("first.pfm") + " > " +
                       tmp.file("first.xml"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    r = test::run(kRender + " " + tmp.file("first.xml"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(r.stderrText.find("warning"), std::string::npos) << r.stderrText;
    const Image img = io::readPfm(tmp.file("first.pfm"));
    EXPECT_EQ(img.width, 640);
    double covered, extent;
    coverage(img, covered, extent);
    EXPECT_GT(covered, 0.3);
    EXPECT_GT(extent, 0.8);
    float brightest = 0;
    for (float v : img.rgb) brightest = std::max(brightest, v);
    EXPECT_GT(brightest, 0.4f);  // lit, not black ...
    EXPECT_LT(brightest, 1.2f);  // ... nor burnt out
    // bde-info suggests the very camera --init wrote.
    r = test::run(test::toolPath("bde-info") + " " + cloud);
    const std::string text = test::readText(tmp.file("first.xml"));
    const auto p = r.stdoutText.find("camera:    p_x=\"");
    ASSERT_NE(p, std::string::npos) << r.stdoutText;
    const std::string px = r.stdoutText.substr(p + 11, r.stdoutText.find(' ', p + 11) - p - 11);
    EXPECT_NE(text.find(px), std::string::npos) << px << " in\n" << text;
}

TEST(Render, TheSceneDocsExampleIsTheOneInScenesAndRenders) {
    // docs/scene-xml.md's example, word for word, with stand-in files beside it.
    const std::string doc = test::readText(std::string(BDE_TEST_DOCS_DIR) + "/scene-xml.md");
    const auto start = doc.find("```xml\n") + 7;
    const std::string example = doc.substr(start, doc.find("```", start) - start);
    const std::string folder = std::string(BDE_TEST_SCENES_DIR) + "/contract_example";
    EXPECT_EQ(test::readText(folder + "/scene.xml"), example);
    TempDir tmp;
    auto r = test::run(kRender + " " + folder + "/scene.xml --samples 1 -o " + tmp.file("e.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(r.stderrText.find("warning"), std::string::npos) << r.stderrText;
    EXPECT_NE(r.stderrText.find("3 lights"), std::string::npos) << r.stderrText;  // l_path's two
    const Image img = io::readPfm(tmp.file("e.pfm"));
    EXPECT_EQ(img.width, 640);
    EXPECT_EQ(img.height, 360);
}

TEST(Render, OrthographicSplattingGivesTheLitPlaneToo) {
    TempDir tmp;
    writePlane(tmp.file("plane.xyz"), 1.0f, 0.01f);
    Image img = render(
        tmp,
        R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" model="orthographic" ortho_width="1.5"/>
        <render width="40" height="30" surfel_radius="0.008" illumination="hard"/><data d_path="plane.xyz"/>
        <material diffuse="0.5 0.5 0.5"/><light position="0 0 1" intensity="1 1 1"/></scene>)");
    CameraDesc cam = planeCamera();
    cam.model = CameraDesc::Model::Orthographic;
    cam.orthoWidth = 1.5f;
    expectLitPlane(img, cam);
}

// A disc far larger than the image in pixels (a radius of 1e30 from the file) is splatted
// over every pixel, its span clipped to the image before any conversion to int.
TEST(Render, OrthographicSplattingClipsAHugeDiscToTheImage) {
    TempDir tmp;
    test::writeText(tmp.file("huge.ply"),
                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                    "y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float "
                    "nz\nproperty float radius\nend_header\n0 0 0 0 0 1 1e30\n");
    const std::string scene =
        R"(<scene><camera p_x="0" p_y="0" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="1" up_z="0" model="orthographic" ortho_width="1.5" yon="10"/>
        <render width="16" height="12" illumination="unlit" AA="true"/><data d_path="huge.ply"/>
        <material diffuse="0.25 0.5 0.75"/></scene>)";
    const Image img = render(tmp, scene);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            ASSERT_NEAR(img.pixel(x, y)[1], 0.5f, 1e-6f) << x << "," << y;
}

}  // namespace
}  // namespace bde::render

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-view as a user runs it, headless (--screenshot under an X server, see x_server.h):
// colours at the pixels the camera's projection predicts, the normal and error colour
// modes, --camera-from framing what bde-render renders, large clouds drawn through the
// visible-point subset giving the same picture as drawing all, bad input.
#include <cmath>
#include <random>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/image_io.h"
#include "bde/view/coloring.h"
#include "bde/view/visibility.h"

#include "test_support.h"
#include "x_server.h"

namespace bde {
namespace {

using test::TempDir;

const std::string kView = test::toolPath("bde-view");
constexpr int kWidth = 320, kHeight = 240;
const std::uint8_t kBackground[3] = {26, 26, 31};  // the default 0.1, 0.1, 0.12

// Every case needs an X server; when none could be started it fails saying why (setup.sh
// installs Xvfb), never passes unseen.
#define REQUIRE_DISPLAY()                                                              \
    do {                                                                               \
        if (!test::XServer::missing().empty())                                         \
            GTEST_FAIL() << test::XServer::missing() << " (./setup.sh installs xvfb)"; \
    } while (0)

// A square patch of points on the z = 0 plane, spacing 1 mm, one colour, normals +z.
void addPatch(PointCloud& cloud, float cx, float cy, float half, const std::uint8_t rgb[3]) {
    for (float x = cx - half; x <= cx + half + 1e-6f; x += 0.001f)
        for (float y = cy - half; y <= cy + half + 1e-6f; y += 0.001f) {
            cloud.positions.insert(cloud.positions.end(), {x, y, 0.0f});
            cloud.normals.insert(cloud.normals.end(), {0.0f, 0.0f, 1.0f});
            cloud.colors.insert(cloud.colors.end(), rgb, rgb + 3);
        }
}

// The camera of these tests: at (0, 0, 2) looking at the origin, y up, 30 degrees tall.
const char* kCamera = " --camera 0,0,2,0,0,0,0,1,0";

// Where bde-view must put world point (x, y, 0): pinhole projection, row 0 at the top.
void project(float x, float y, int& column, int& row) {
    const double t = std::tan(15.0 * M_PI / 180.0) * 2.0;  // half height at distance 2
    const double aspect = double(kWidth) / kHeight;
    column = int(std::floor((x / (t * aspect) + 1) * 0.5 * kWidth));
    row = int(std::floor((1 - y / t) * 0.5 * kHeight));
}

Image8 screenshot(const TempDir& tmp, const std::string& args) {
    const std::string out = tmp.file("shot.png");
    std::filesystem::remove(out);
    auto r = test::run(kView + " " + args + " --size " + std::to_string(kWidth) + "x" +
                       std::to_string(kHeight) + " --screenshot " + out + " -q");
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(r.stderrText, "");
    return r.exitCode == 0 ? io::readPng(out) : Image8(kWidth, kHeight);
}

bool is(const unsigned char* pixel, const std::uint8_t rgb[3]) {
    return pixel[0] == rgb[0] && pixel[1] == rgb[1] && pixel[2] == rgb[2];
}

std::string rgbText(const unsigned char* p) {
    return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

const std::uint8_t kRed[3] = {230, 20, 20}, kGreen[3] = {20, 200, 40}, kBlue[3] = {30, 60, 240},
                   kYellow[3] = {250, 220, 0};

// Four patches at known places (and a fifth, white, at the centre).
PointCloud patches() {
    PointCloud c;
    const std::uint8_t white[3] = {255, 255, 255};
    addPatch(c, -0.3f, 0.2f, 0.02f, kRed);
    addPatch(c, 0.3f, 0.2f, 0.02f, kGreen);
    addPatch(c, -0.3f, -0.2f, 0.02f, kBlue);
    addPatch(c, 0.3f, -0.2f, 0.02f, kYellow);
    addPatch(c, 0.0f, 0.0f, 0.02f, white);
    return c;
}

TEST(BdeView, EachPatchIsWhereTheCameraProjectsIt) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    io::writeCloud(patches(), tmp.file("patches.ply"));
    const Image8 img = screenshot(tmp, tmp.file("patches.ply") + kCamera);
    ASSERT_EQ(img.width, kWidth);
    ASSERT_EQ(img.height, kHeight);
    struct Expect {
        float x, y;
        const std::uint8_t* rgb;
    } expected[] = {
        {-0.3f, 0.2f, kRed}, {0.3f, 0.2f, kGreen}, {-0.3f, -0.2f, kBlue}, {0.3f, -0.2f, kYellow}};
    for (const Expect& e : expected) {
        int col, row;
        project(e.x, e.y, col, row);
        EXPECT_TRUE(is(img.pixel(col, row), e.rgb))
            << "patch at " << e.x << "," << e.y << ": pixel " << col << "," << row << " is "
            << rgbText(img.pixel(col, row));
        // The patch spans 0.04 / (2 tan 15 * 2) * 240 = 9 pixels: 6 pixels away is outside.
        EXPECT_TRUE(is(img.pixel(col + 8, row), kBackground)) << rgbText(img.pixel(col + 8, row));
    }
    // Between the patches: the background.
    int col, row;
    project(-0.15f, 0.1f, col, row);
    EXPECT_TRUE(is(img.pixel(col, row), kBackground));
}

TEST(BdeView, CloudsWithoutColoursEachGetTheirOwn) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    PointCloud left, right;
    const std::uint8_t grey[3] = {90, 90, 90};
    addPatch(left, -0.3f, 0.0f, 0.02f, grey);
    addPatch(right, 0.3f, 0.0f, 0.02f, grey);
    left.colors.clear();
    right.colors.clear();
    io::writeCloud(left, tmp.file("left.xyz"));
    io::writeCloud(right, tmp.file("right.xyz"));
    const Image8 img =
        screenshot(tmp, tmp.file("left.xyz") + " " + tmp.file("right.xyz") + kCamera);
    std::uint8_t first[3], second[3];
    view::paletteColor(0, first);
    view::paletteColor(1, second);
    int col, row;
    project(-0.3f, 0.0f, col, row);
    EXPECT_TRUE(is(img.pixel(col, row), first)) << rgbText(img.pixel(col, row));
    project(0.3f, 0.0f, col, row);
    EXPECT_TRUE(is(img.pixel(col, row), second)) << rgbText(img.pixel(col, row));
}

// A depth camera's image at the screenshot's size: a wall at depth 2 seen through a
// pinhole whose principal point is 20 columns left and 12 rows below the centre, blue
// with a red square at columns 200-239, rows 40-79.
PointCloud depthImageOfAWall() {
    PointCloud c;
    c.width = kWidth;
    c.height = kHeight;
    const double fx = 300, fy = 300, cx = 139.5, cy = 131.5, z = 2;
    for (int row = 0; row < kHeight; ++row)
        for (int col = 0; col < kWidth; ++col) {
            c.positions.insert(c.positions.end(),
                               {float((col - cx) / fx * z), float((row - cy) / fy * z), float(z)});
            const bool square = col >= 200 && col < 240 && row >= 40 && row < 80;
            c.colors.insert(c.colors.end(), square ? kRed : kBlue, (square ? kRed : kBlue) + 3);
        }
    return c;
}

TEST(BdeView, ADepthCamerasImageIsSeenFromItsCamera) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    io::writeCloud(depthImageOfAWall(), tmp.file("wall.pcd"));
    const Image8 img = screenshot(tmp, tmp.file("wall.pcd"));  // no --camera
    // Each pixel shows its own point: the square's corners and edges where the grid has them.
    for (const auto& [col, row] : {std::pair{202, 42}, {237, 42}, {202, 77}, {237, 77}, {220, 60}})
        EXPECT_TRUE(is(img.pixel(col, row), kRed))
            << col << "," << row << ": " << rgbText(img.pixel(col, row));
    for (const auto& [col, row] : {std::pair{197, 60}, {242, 60}, {220, 37}, {220, 82}, {20, 200}})
        EXPECT_TRUE(is(img.pixel(col, row), kBlue))
            << col << "," << row << ": " << rgbText(img.pixel(col, row));
}

TEST(BdeView, HeightModeSpansTheLegendsColoursAlongTheAxis) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    PointCloud ramp;  // a strip along y, coloured by its y
    const std::uint8_t grey[3] = {90, 90, 90};
    for (float y = -0.3f; y <= 0.3f; y += 0.05f) addPatch(ramp, 0.0f, y, 0.02f, grey);
    io::writeCloud(ramp, tmp.file("ramp.ply"));
    const Image8 img =
        screenshot(tmp, tmp.file("ramp.ply") + kCamera + " --color-by height --axis y");
    // Viridis runs from dark purple (low) to yellow (high): the top patch is the
    // brightest, the bottom one the darkest, and the colours change monotonically.
    double previous = -1;
    for (float y = -0.3f; y <= 0.3f; y += 0.1f) {
        int col, row;
        project(0.0f, y, col, row);
        const unsigned char* p = img.pixel(col, row);
        const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        EXPECT_GT(luma, previous) << "at y = " << y << ": " << rgbText(p);
        previous = luma;
    }
}

TEST(BdeView, APlaneFacingZColoredByItsNormalIsOneColour) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    PointCloud plane;
    const std::uint8_t grey[3] = {90, 90, 90};
    addPatch(plane, 0, 0, 0.25f, grey);
    io::writeCloud(plane, tmp.file("plane.ply"));
    const Image8 img = screenshot(tmp, tmp.file("plane.ply") + kCamera + " --color-by normal");
    const std::uint8_t facingZ[3] = {128, 128, 255};  // (n + 1) / 2 of (0, 0, 1)
    std::size_t plain = 0, other = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (is(img.pixel(x, y), facingZ))
                ++plain;
            else if (!is(img.pixel(x, y), kBackground))
                ++other;
        }
    // The plane is 0.5 / 1.07 of the image height: a block of about 112 x 112 pixels.
    EXPECT_GT(plain, 100u * 100u);
    EXPECT_EQ(other, 0u);
}

// Counts the pixels of each patch's square (by projection) that have colour rgb.
std::size_t pixelsOfColour(const Image8& img, float cx, float cy, const std::uint8_t rgb[3]) {
    int c0, r0, c1, r1;
    project(cx - 0.015f, cy + 0.015f, c0, r0);
    project(cx + 0.015f, cy - 0.015f, c1, r1);
    std::size_t n = 0;
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) n += is(img.pixel(c, r), rgb);
    return n;
}

TEST(BdeView, CompareMarksExactlyThePatchWhoseNormalsDiffer) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    PointCloud cloud = patches();
    io::writeCloud(cloud, tmp.file("ours.ply"));
    // The zero-error and the largest-error colours of the heat map (its first and last).
    const std::uint8_t agree[3] = {49, 54, 149}, disagree[3] = {165, 0, 38};
    Image8 img =
        screenshot(tmp, tmp.file("ours.ply") + kCamera + " --compare " + tmp.file("ours.ply"));
    for (float cx : {-0.3f, 0.3f})
        for (float cy : {-0.2f, 0.2f}) {
            int col, row;
            project(cx, cy, col, row);
            EXPECT_TRUE(is(img.pixel(col, row), agree)) << rgbText(img.pixel(col, row));
        }
    // The reference: the red patch's normals tilted by 30 degrees about x.
    PointCloud ref = cloud;
    const float c = std::cos(float(M_PI) / 6), s = std::sin(float(M_PI) / 6);
    std::size_t tilted = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
        if (ref.colors[3 * i] == kRed[0] && ref.colors[3 * i + 1] == kRed[1]) {
            ref.normals[3 * i + 1] = -s;
            ref.normals[3 * i + 2] = c;
            ++tilted;
        }
    ASSERT_EQ(tilted, 41u * 41u);
    io::writeCloud(ref, tmp.file("ref.ply"));
    img = screenshot(tmp, tmp.file("ours.ply") + kCamera + " --compare " + tmp.file("ref.ply"));
    const std::size_t patchPixels = pixelsOfColour(img, -0.3f, 0.2f, disagree);
    EXPECT_GT(patchPixels, 40u);  // the whole red patch is marked
    EXPECT_EQ(pixelsOfColour(img, -0.3f, 0.2f, agree), 0u);
    for (float cx : {0.3f})
        for (float cy : {-0.2f, 0.2f}) {
            EXPECT_EQ(pixelsOfColour(img, cx, cy, disagree), 0u);
            EXPECT_EQ(pixelsOfColour(img, cx, cy, agree), patchPixels);
        }
    EXPECT_EQ(pixelsOfColour(img, -0.3f, -0.2f, agree), patchPixels);
}

// The pixels that are not background, as a mask.
std::vector<bool> maskOf(const Image8& img, const std::uint8_t background[3]) {
    std::vector<bool> m(std::size_t(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            m[std::size_t(y) * img.width + x] = !is(img.pixel(x, y), background);
    return m;
}

TEST(BdeView, CameraFromASceneFramesWhatBdeRenderRenders) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    const std::string scene = std::string(BDE_TEST_SCENES_DIR) + "/bunny.xml";
    auto r = test::run(test::toolPath("bde-render") + " " + scene + " -q -o " + tmp.file("r.png"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const Image8 rendered = io::readPng(tmp.file("r.png"));
    const std::string out = tmp.file("v.png");
    r = test::run(kView + " " + test::dataPath("bun_zipper.ply") + " --camera-from " + scene +
                  " --background 0,0,0 --color-by solid --screenshot " + out + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const Image8 viewed = io::readPng(out);
    ASSERT_EQ(viewed.width, rendered.width);  // the scene's resolution
    ASSERT_EQ(viewed.height, rendered.height);
    const std::uint8_t black[3] = {0, 0, 0};
    const std::vector<bool> a = maskOf(rendered, black), b = maskOf(viewed, black);
    std::size_t both = 0, either = 0, inA = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
        inA += a[i];
    }
    ASSERT_GT(inA, a.size() / 20);  // the bunny fills a good part of the frame
    // Surfel discs and 2-pixel points differ by about a pixel along the silhouette.
    EXPECT_GT(double(both) / double(either), 0.9) << both << " of " << either;
    std::printf("silhouette overlap (intersection over union) %.3f\n",
                double(both) / double(either));
}

// n seeded random points in [-1, 1]^2 x [-depth, depth], coloured by position so that
// any point drawn in place of another shows.
PointCloud randomSlab(int n, unsigned seed, float depth) {
    PointCloud cloud;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < n; ++i) {
        const float x = u(rng), y = u(rng), z = depth * u(rng);
        cloud.positions.insert(cloud.positions.end(), {x, y, z});
        cloud.colors.insert(cloud.colors.end(),
                            {std::uint8_t(int(x * 9973) & 255), std::uint8_t(int(y * 9973) & 255),
                             std::uint8_t(int(z * 9973) & 255)});
    }
    return cloud;
}

TEST(BdeView, ALargeCloudDrawnThroughItsVisiblePointsLooksTheSameAsDrawnWhole) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    // 1.2M points: above the 300,000 where bde-view draws only the visible ones.
    const PointCloud cloud = randomSlab(1200000, 7, 0.2f);
    io::writeCloud(cloud, tmp.file("big.pcd"), {io::Format::Pcd, io::Encoding::Binary});
    for (const char* extra : {"", " --point-size 3 --camera 0.3,-1.5,1.2,0,0,0,0,0,1"}) {
        SCOPED_TRACE(extra);
        const Image8 culled = screenshot(tmp, tmp.file("big.pcd") + extra);
        const Image8 whole = screenshot(tmp, tmp.file("big.pcd") + extra + " --draw-all");
        std::size_t differing = 0;
        for (std::size_t i = 0; i < culled.rgb.size(); i += 3)
            differing += culled.rgb[i] != whole.rgb[i] || culled.rgb[i + 1] != whole.rgb[i + 1] ||
                         culled.rgb[i + 2] != whole.rgb[i + 2];
        EXPECT_EQ(differing, 0u);
    }
}

TEST(BdeView, BadInputExitsTwoWithOneLine) {
    REQUIRE_DISPLAY();
    TempDir tmp;
    const std::string out = " --screenshot " + tmp.file("x.png");
    auto r = test::run(kView + " " + tmp.file("missing.ply") + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-view: error: " + tmp.file("missing.ply") +
                                ": cannot open: No such file or directory\n");
    test::writeText(tmp.file("garbage.xyz"), "1 2 three\n");
    r = test::run(kView + " " + tmp.file("garbage.xyz") + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(std::count(r.stderrText.begin(), r.stderrText.end(), '\n'), 1) << r.stderrText;
    EXPECT_NE(r.stderrText.find("garbage.xyz: line 1"), std::string::npos) << r.stderrText;
    test::writeText(tmp.file("empty.xyz"), "");
    r = test::run(kView + " " + tmp.file("empty.xyz") + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(std::count(r.stderrText.begin(), r.stderrText.end(), '\n'), 1) << r.stderrText;
    // A mode the cloud cannot show, and options that make no sense: exit 1.
    r = test::run(kView + " " + test::dataPath("bunny.pcd") + " --color-by normal" + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.stderrText,
              "bde-view: error: " + test::dataPath("bunny.pcd") +
                  ": --color-by normal: the cloud has no normals (its fields: x y z)\n");
    EXPECT_EQ(test::run(kView + " " + test::dataPath("bunny.pcd") + " --size 10" + out).exitCode,
              1);
    EXPECT_EQ(test::run(kView + " - - " + out).exitCode, 1);
    // A screenshot that cannot be written: refused before the cloud is read.
    r = test::run(kView + " " + test::dataPath("bunny.pcd") + " --screenshot " +
                  tmp.file("nodir/x.png"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.stderrText, "bde-view: error: " + tmp.file("nodir/x.png") +
                                ": cannot create output file: No such file or directory\n");
    // A reference that holds none of the cloud's points: an error, not a perfect score.
    PointCloud near = patches(), far = patches();
    near.normals.assign(3 * near.size(), 0.0f);
    for (std::size_t i = 0; i < far.size(); ++i) far.positions[3 * i + 2] = 5;
    far.normals = near.normals;
    io::writeCloud(near, tmp.file("near.ply"));
    io::writeCloud(far, tmp.file("far.ply"));
    r = test::run(kView + " " + tmp.file("near.ply") + " --compare " + tmp.file("far.ply") + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-view: error: " + tmp.file("far.ply") +
                                ": none of its points is at one of " + tmp.file("near.ply") +
                                "'s " + std::to_string(near.size()) +
                                ": nothing to compare (--compare needs the same points)\n");
    EXPECT_EQ(tmp.entries(),
              (std::vector<std::string>{"empty.xyz", "far.ply", "garbage.xyz", "near.ply"}));
}

TEST(BdeView, WithoutADisplayOneLineAndExitTwo) {
    // No X server at all: VTK would abort; bde-view says why and exits 2.
    auto r = test::run("env -u DISPLAY " + kView + " " + test::dataPath("bunny.pcd") +
                       " --screenshot /nonexistent/x.png");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText,
              "bde-view: error: cannot open the X display (DISPLAY is not set): bde-view draws "
              "through VTK and X; on a machine without one, run it under xvfb-run -a\n");
}

TEST(BdeView, TheWindowTakesItsKeysAndMouse) {
    // The interactive window, driven as a user would through xdotool: its title, a drag
    // (the decimated stand-in while moving, the visible points when it stops), the colour
    // cycle, a screenshot by key, and quitting.
    REQUIRE_DISPLAY();
    TempDir tmp;
    const PointCloud cloud = randomSlab(1100000, 3, 0.0f);
    io::writeCloud(cloud, tmp.file("big.pcd"), {io::Format::Pcd, io::Encoding::Binary});
    const std::string script =
        "cd " + tmp.file("") + " && (" + kView + " big.pcd --size 400x300 & echo $! > pid) && " +
        "W=$(timeout 30 xdotool search --sync --name 'bde-view' | head -1) && " +
        "xdotool getwindowname $W > title && sleep 1 && " +
        "xdotool mousemove --window $W 200 150 mousedown 1 mousemove --window $W 240 180 " +
        "sleep 0.3 mousemove --window $W 260 200 mouseup 1 && sleep 1 && " +
        "xdotool key --window $W c && xdotool key --window $W s && sleep 1 && " +
        "xdotool key --window $W q; " +
        "timeout 20 tail --pid=$(cat pid) -f /dev/null; echo exited";
    auto r = test::run(script);
    ASSERT_NE(r.stdoutText.find("exited"), std::string::npos) << r.stderrText;
    EXPECT_EQ(test::readText(tmp.file("title")), "bde-view: big.pcd (1100000 points)\n");
    ASSERT_TRUE(std::filesystem::exists(tmp.file("bde-view-1.png"))) << r.stderrText;
    const Image8 shot = io::readPng(tmp.file("bde-view-1.png"));
    EXPECT_EQ(shot.width, 400);
    EXPECT_EQ(shot.height, 300);
    EXPECT_NE(r.stderrText.find("bde-view: wrote bde-view-1.png"), std::string::npos)
        << r.stderrText;
    // The process is gone (q ended it).
    EXPECT_NE(test::run("kill -0 $(cat " + tmp.file("pid") + ")").exitCode, 0);
}

// ---- the pieces without VTK

TEST(Visibility, TheNearerOfTwoPointsOnOnePixelWinsAndClippedOnesAreLeftOut) {
    // An orthographic view of [-1, 1]^2 onto 4 x 4 pixels, depth z in [-1, 1] as is.
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const float points[] = {0.1f,  0.1f,  0.5f,   // behind the next one
                            0.1f,  0.1f,  -0.5f,  // nearer: wins
                            -0.6f, -0.6f, 0.0f,   // alone on its pixel
                            0.1f,  0.1f,  1.5f,   // beyond the far plane
                            3.0f,  0.0f,  0.0f};  // outside the image
    std::vector<view::VisibilityInput> in{{points, 5, Eigen::Vector3d::Zero()}};
    auto visible = view::visiblePoints(in, m, 4, 4, 1.0f);
    ASSERT_EQ(visible.size(), 1u);
    EXPECT_EQ(visible[0], (std::vector<std::uint32_t>{1, 2}));
    // Three clouds: indices per cloud. The second's point lies on the first's point 2 at the
    // same depth: a tie the GPU may break either way, so both are kept; the shift moves the
    // third's point out of view.
    std::vector<view::VisibilityInput> two{{points, 3, Eigen::Vector3d::Zero()},
                                           {points + 6, 1, Eigen::Vector3d(0, 0, 0)},
                                           {points, 1, Eigen::Vector3d(5, 0, 0)}};
    visible = view::visiblePoints(two, m, 4, 4, 1.0f);
    EXPECT_EQ(visible[0], (std::vector<std::uint32_t>{1, 2}));
    EXPECT_EQ(visible[1], (std::vector<std::uint32_t>{0}));
    EXPECT_TRUE(visible[2].empty());
}

TEST(Coloring, ModesNeedWhatTheyShow) {
    PointCloud c = test::randomCloud(10, 1);
    c.curvature.clear();
    EXPECT_THROW(view::colorsOf(c, view::parseColorBy("curvature"), 0, nullptr, "c"), UsageError);
    EXPECT_THROW(view::colorsOf(c, view::parseColorBy("field:none"), 0, nullptr, "c"), UsageError);
    EXPECT_THROW(view::colorsOf(c, view::parseColorBy("error"), 0, nullptr, "c"), UsageError);
    EXPECT_THROW(view::parseColorBy("rainbow"), UsageError);
    view::CloudColors h = view::colorsOf(c, view::parseColorBy("height"), 0, nullptr, "c");
    ASSERT_NE(h.scalars, nullptr);
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(h.scalars[i], c.positions[3 * i + 2]);
    double lo, hi;
    view::scalarRange({&h}, {c.size()}, view::ColorMode::Height, lo, hi);
    EXPECT_EQ(lo, *std::min_element(h.ownedScalars.begin(), h.ownedScalars.end()));
    EXPECT_EQ(toString(view::parseColorBy("field:confidence")), "field:confidence");
}

}  // namespace
}  // namespace bde

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new bde::test::XServer);
    return RUN_ALL_TESTS();
}

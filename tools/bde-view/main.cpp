// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-view: a VTK quick look at clouds, interactive or as a headless screenshot, coloured
// by what the other tools computed (normals, curvature, disagreement with a reference).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_xml.h"
#include "bde/normals/compare.h"
#include "bde/render/camera.h"
#include "bde/view/viewer.h"

#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-view";

struct Options {
    std::vector<std::string> clouds;
    std::string colorBy, axis = "z", compare, cameraFrom, camera, screenshot, size, background,
                         range;
    float pointSize = 2, normalScale = 0;
    std::size_t normalEvery = 0;
    bool normals = false, quiet = false, drawAll = false;
    int threads = 0;  // --threads: the run's budget (set at parse)
};

void parseArgs(CLI::App& app, Options& o) {
    app.add_option("CLOUD", o.clouds, "clouds in any format BDE reads; - for stdin (once)")
        ->required();
    app.add_option("--color-by", o.colorBy,
                   "auto (rgb if the cloud has colours, else one colour per cloud; error with "
                   "--compare), rgb, normal, curvature, height, intensity, object, error, solid, "
                   "field:NAME");
    app.add_option("--axis", o.axis, "axis of --color-by height")
        ->check(CLI::IsMember({"x", "y", "z"}))
        ->capture_default_str();
    app.add_option("--range", o.range,
                   "legend range LO,HI of a scalar mode (default: 1st to "
                   "99th percentile; error: 0 to the 99th)");
    app.add_option("--point-size", o.pointSize, "point size in pixels")->capture_default_str();
    app.add_flag("--normals", o.normals,
                 "draw normals as segments (dark at the point, bright "
                 "at the tip)");
    app.add_option("--normal-scale", o.normalScale,
                   "segment length in cloud units (default: 2 x the median spacing)");
    app.add_option("--normal-every", o.normalEvery,
                   "one segment per N points (default: at most 200,000 segments)");
    app.add_option("--compare", o.compare,
                   "reference cloud with normals: colour by the angle to its normals, matched "
                   "by position as bde-normals --compare matches them");
    app.add_option("--camera-from", o.cameraFrom,
                   "take bde-render's camera and resolution from this scene XML");
    app.add_option("--camera", o.camera,
                   "px,py,pz,fx,fy,fz,ux,uy,uz: position, focal point, up; 30 degrees tall "
                   "(default: framed on the bounds, from the first cloud's sensor viewpoint as "
                   "pcl_viewer does when it has one, else looking down -z with y up)");
    app.add_option("--screenshot", o.screenshot,
                   "render offscreen to this PNG (- for stdout) and exit, instead of a window");
    app.add_option("--size", o.size,
                   "WxH of the window or screenshot (default 1280x720, or "
                   "the scene's with --camera-from)");
    app.add_option("--background", o.background, "R,G,B in 0..1 (default 0.1,0.1,0.12)");
    app.add_flag("--draw-all", o.drawAll,
                 "draw every point of clouds above 300,000 points, not only those the view shows "
                 "(the same picture, slower)");
    bde::tool::addThreadsOption(app, o.threads, "threads for every phase (0: all cores)");
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
    app.footer(std::string("Keys in the window:\n") + bde::view::kKeyHelp +
               "\n\nWithout a display (ssh, CI): xvfb-run -a bde-view CLOUD --screenshot OUT.png");
}

// "a,b,c" as exactly `count` finite numbers, or UsageError naming the option.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* option) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        try {
            std::size_t used = 0;
            const double v = std::stod(item, &used);
            if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
            values.push_back(v);
        } catch (const std::exception&) {
            throw bde::UsageError(std::string(option) + ": expected a number, found '" + item +
                                  "'");
        }
    }
    if (values.size() != count)
        throw bde::UsageError(std::string(option) + ": expected " + std::to_string(count) +
                              " comma-separated numbers, found " + std::to_string(values.size()));
    return values;
}

void parseSize(const std::string& text, bde::view::ViewOptions& v) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
        h < 16 || w > 16384 || h > 16384)
        throw bde::UsageError("--size: expected WxH with 16 <= W, H <= 16384, found '" + text +
                              "'");
    v.width = w;
    v.height = h;
}

// bde-render's camera of a scene file: the same field of view rule (render::Camera) and
// resolution, so the quick look frames what bde-render will render.
void cameraFromScene(const std::string& path, bool sizeGiven, bde::view::ViewOptions& v) {
    const bde::SceneDesc scene = bde::io::readScene(path);
    if (!sizeGiven) {
        v.width = scene.render.width;
        v.height = scene.render.height;
    }
    const bde::render::Camera camera(scene.camera, v.width, v.height);
    bde::view::ViewCamera c;
    c.position = scene.camera.position.cast<double>();
    c.focalPoint = scene.camera.lookAt.cast<double>();
    c.up = scene.camera.up.cast<double>();
    c.angleY = camera.angleY();
    if (camera.orthographic()) c.orthoHeight = double(scene.camera.orthoWidth) * v.height / v.width;
    v.camera = c;
}

// Everything the options say, checked before any cloud is read.
bde::view::ViewOptions validate(const Options& o) {
    bde::view::ViewOptions v;
    if (!o.colorBy.empty())
        v.colorBy = bde::view::parseColorBy(o.colorBy);
    else if (!o.compare.empty())
        v.colorBy.mode = bde::view::ColorMode::Error;
    v.colorBy.axis = o.axis == "x" ? 0 : o.axis == "y" ? 1 : 2;
    if (v.colorBy.mode == bde::view::ColorMode::Error && o.compare.empty())
        throw bde::UsageError("--color-by error needs --compare REF");
    if (!(o.pointSize >= 1 && o.pointSize <= 64))
        throw bde::UsageError("--point-size: expected 1 to 64 pixels");
    if (!(o.normalScale >= 0) || !std::isfinite(o.normalScale))
        throw bde::UsageError("--normal-scale: expected a positive length");
    if ((o.normalScale > 0 || o.normalEvery > 0) && !o.normals)
        throw bde::UsageError("--normal-scale and --normal-every need --normals");
    v.pointSize = o.pointSize;
    v.drawAll = o.drawAll;
    v.normals = o.normals;
    v.normalScale = o.normalScale;
    v.normalEvery = o.normalEvery;
    if (!o.range.empty()) {
        auto r = parseNumbers(o.range, 2, "--range");
        if (!(r[1] > r[0])) throw bde::UsageError("--range: expected LO < HI");
        v.range = std::make_pair(r[0], r[1]);
    }
    if (!o.background.empty()) {
        auto b = parseNumbers(o.background, 3, "--background");
        for (double c : b)
            if (c < 0 || c > 1) throw bde::UsageError("--background: expected R,G,B in 0..1");
        v.background = Eigen::Vector3d(b[0], b[1], b[2]).cast<float>();
    }
    if (!o.size.empty()) parseSize(o.size, v);
    if (!o.camera.empty() && !o.cameraFrom.empty())
        throw bde::UsageError("give --camera or --camera-from, not both");
    if (!o.camera.empty()) {
        auto c = parseNumbers(o.camera, 9, "--camera");
        bde::view::ViewCamera cam;
        cam.position = {c[0], c[1], c[2]};
        cam.focalPoint = {c[3], c[4], c[5]};
        cam.up = {c[6], c[7], c[8]};
        if ((cam.position - cam.focalPoint).norm() == 0 ||
            cam.up.cross(cam.focalPoint - cam.position).norm() == 0)
            throw bde::UsageError(
                "--camera: the position must differ from the focal point and "
                "up must not be parallel to the view direction");
        v.camera = cam;
    }
    if (std::count(o.clouds.begin(), o.clouds.end(), std::string("-")) > 1)
        throw bde::UsageError("standard input can be read once: give - as one CLOUD only");
    return v;
}

// The angle between each cloud's normals and the reference's, matched by position.
void compareWithReference(const std::string& refPath, std::vector<bde::PointCloud>& clouds,
                          std::vector<bde::view::ViewCloud>& views, bool quiet) {
    const bde::PointCloud ref = bde::io::readCloud(refPath);
    if (!ref.hasNormals())
        throw bde::InputError(bde::ErrorLocation{refPath, -1, -1, "normals"},
                              "the reference cloud has no normals");
    for (std::size_t k = 0; k < clouds.size(); ++k) {
        const bde::PointCloud& cloud = clouds[k];
        if (!cloud.hasNormals())
            throw bde::InputError(bde::ErrorLocation{views[k].name, -1, -1, "normals"},
                                  "--compare needs normals in the cloud and it has none");
        std::size_t matched = 0;
        const std::vector<float> refNormals = bde::normals::matchNormalsByPosition(
            cloud.positions.data(), cloud.size(), ref.positions.data(), ref.normals.data(),
            ref.size(), 1e-6f * cloud.bounds().diagonal().norm(), matched);
        if (matched == 0)  // an error of nothing would read as perfect agreement
            throw bde::InputError(bde::inFile(refPath),
                                  "none of its points is at one of " + views[k].name + "'s " +
                                      std::to_string(cloud.size()) +
                                      ": nothing to compare (--compare needs the same points)");
        views[k].errorDegrees =
            bde::normals::anglesDegrees(cloud.normals.data(), refNormals.data(), cloud.size());
        if (quiet) continue;
        const auto s =
            bde::normals::compareNormals(cloud.normals.data(), refNormals.data(), cloud.size());
        std::fprintf(stderr,
                     "%s: %s against %s: %zu of %zu points matched by position; angle mean "
                     "%.4f, median %.4f, 95th percentile %.4f, max %.4f degrees\n",
                     kTool, views[k].name.c_str(), refPath.c_str(), matched, cloud.size(),
                     s.meanDegrees, s.medianDegrees, s.p95Degrees, s.maxDegrees);
    }
}

void run(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    bde::view::ViewOptions v = validate(o);
    if (!o.cameraFrom.empty()) cameraFromScene(o.cameraFrom, !o.size.empty(), v);
    // Before any reading: without a display VTK aborts, and a big cloud takes a while.
    bde::view::holdToThreads(o.threads);
    bde::view::requireDisplay();
    if (!o.screenshot.empty()) bde::io::checkOutputPath(o.screenshot);

    std::vector<bde::PointCloud> clouds;
    clouds.reserve(o.clouds.size());  // the views point into it
    std::vector<bde::view::ViewCloud> views;
    for (const std::string& path : o.clouds) {
        clouds.push_back(bde::io::readCloud(path));
        if (clouds.back().empty()) throw bde::InputError(bde::inFile(path), "no points to show");
    }
    for (std::size_t k = 0; k < clouds.size(); ++k)
        views.push_back({&clouds[k], o.clouds[k] == "-" ? "<stdin>" : o.clouds[k], {}});
    if (!o.compare.empty()) compareWithReference(o.compare, clouds, views, o.quiet);

    if (o.screenshot.empty()) {
        bde::view::showInteractive(views, v, "bde-view");
        return;
    }
    const bde::Image8 image = bde::view::renderScreenshot(views, v);
    bde::io::writePng(image, o.screenshot);
    if (o.quiet) return;
    std::size_t points = 0;
    for (const auto& c : clouds) points += c.size();
    std::fprintf(stderr, "%s: %zu points, colour %s; wrote %s (%dx%d) in %.2f s\n", kTool, points,
                 bde::view::toString(v.colorBy).c_str(), o.screenshot.c_str(), image.width,
                 image.height,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"A quick look at point clouds through VTK: a window, or --screenshot.", kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    parseArgs(app, o);
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-render: scene XML + clouds (+ a saved tree) -> PNG or PFM, with a progress bar and a
// summary of what was traced.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>

#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_clouds.h"
#include "bde/io/scene_xml.h"
#include "bde/kdtree/tree_file.h"
#include "bde/render/camera.h"
#include "bde/render/diagnostics.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "init_scene.h"
#include "parts.h"
#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-render";

struct Options {
    std::vector<std::string> inputs;
    std::string output, tree, format;
    std::string crop, tile;  // a part of the image to render
    bool merge = false;      // inputs are parts to assemble
    std::vector<std::string> passes;
    bool half = false, denoise = false;
    bool init = false;
    std::optional<int> threads, samples;
    std::optional<long long> seed;
    std::optional<int> frame;
    bool quiet = false;
    std::string progress;  // --progress: "" (not given), "true" (bars) or "lines"
};

// No <camera> (or auto="true"): frame the surfels (render::automaticCamera); say where
// the camera went.
void frameAutomatically(bde::SceneDesc& scene, const bde::render::RenderScene& built,
                        const std::vector<bde::PointCloud>& clouds, bool quiet) {
    scene.camera = bde::render::automaticCamera(scene, built, clouds);
    if (quiet) return;
    const bde::CameraDesc& c = scene.camera;
    std::fprintf(stderr,
                 "%s: note: no <camera>: framed the surfels from %g %g %g looking at %g %g %g "
                 "(bde-render --init writes a scene with it)\n",
                 kTool, c.position.x(), c.position.y(), c.position.z(), c.lookAt.x(), c.lookAt.y(),
                 c.lookAt.z());
}

// The image format, checked before the work, not after: --format, else the output's
// extension; PNG for standard output.
std::string imageFormat(const std::string& format, const std::string& output) {
    if (!format.empty()) return format;
    if (output == "-") return "png";
    auto dot = output.rfind('.');
    std::string ext = dot == std::string::npos ? "" : output.substr(dot + 1);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != "png" && ext != "pfm" && ext != "exr")
        throw bde::UsageError(output +
                              ": expected an image path ending in .png, .pfm or .exr, or "
                              "--format png|pfm|exr");
    return ext;
}

std::optional<bde::render::SavedTree> readSavedTree(const std::string& path) {
    if (path.empty()) return std::nullopt;
    bde::io::FileBytes bytes = bde::io::readFileOrStdin(path);
    std::optional<bde::render::SavedTree> saved(std::in_place);
    saved->name = path;
    saved->tree = bde::kdtree::decodeSurfelTree(bytes.view(), path, saved->info);
    return saved;
}

void writeInit(const std::vector<std::string>& clouds, const std::string& output) {
    if (clouds.empty()) throw bde::UsageError("--init: expected one or more CLOUDs");
    std::fputs(bde::tool::initialScene(clouds, output.empty() ? "render.png" : output).c_str(),
               stdout);
}

// Writes the finished image (and the passes the scene asks for) in `format`.
void writeImage(const bde::Image& image, bde::ImagePasses passes, const std::string& format,
                const std::vector<std::string>& passNames, bool half, const std::string& output) {
    if (format == "pfm")
        bde::io::writePfm(image, output);
    else if (format == "exr")
        bde::io::writeExr(image, bde::selectPasses(std::move(passes), passNames), output, half);
    else
        bde::io::writePng(image, output);
}

void checkPassesFormat(const std::string& format, bool passes, bool half,
                       const std::string& output) {
    if (format != "exr" && (passes || half))
        throw bde::UsageError("passes and half floats need an .exr output (" + output + ")");
}

// --merge PART...: the parts assembled into the image the whole render would have written.
void mergeParts(const std::vector<std::string>& parts, const std::string& output,
                const std::string& format, bool quiet) {
    if (output.empty()) throw bde::UsageError("--merge: expected -o OUT.png|OUT.pfm|OUT.exr");
    const std::string type = imageFormat(format, output);
    bde::io::checkOutputPath(output);  // before the work, not after it
    bde::tool::MergedImage merged = bde::tool::mergeParts(parts);
    const bde::tool::PartSettings& s = merged.settings;
    checkPassesFormat(type, !s.passes.empty(), s.half, output);
    writeImage(merged.image, std::move(merged.passes), type, s.passes, s.half, output);
    if (!quiet)
        std::fprintf(stderr, "%s: merged %zu parts of %d x %d pixels%s; wrote %s\n", kTool,
                     parts.size(), merged.image.width, merged.image.height,
                     s.denoise ? " and denoised them" : "", output.c_str());
}

// --frame F: the camera path's camera at F, and the output's last run of '#' replaced by F
// zero-padded to its length (frame_####.png -> frame_0012.png), as Blender names frames.
std::string applyFrame(bde::SceneDesc& scene, std::optional<int> frame, std::string output) {
    if (!frame) {
        if (!scene.cameraPath.empty())
            throw bde::UsageError(scene.file + ": the camera moves from frame " +
                                  std::to_string(scene.cameraPath.front().frame) + " to " +
                                  std::to_string(scene.cameraPath.back().frame) +
                                  " (a camera path): give --frame F");
        return output;
    }
    if (scene.cameraPath.empty())
        throw bde::UsageError("--frame: " + scene.file +
                              " has no camera path (<camera frame=\"F\" .../> keys)");
    scene.camera = bde::cameraAtFrame(scene.cameraPath, *frame);
    const std::size_t last = output.find_last_of('#');
    if (last == std::string::npos) return output;
    const std::size_t first = output.find_last_not_of('#', last) + 1;  // npos + 1 == 0
    std::string number = std::to_string(*frame);
    if (number.size() < last + 1 - first) number.insert(0, last + 1 - first - number.size(), '0');
    return output.replace(first, last + 1 - first, number);
}

// The settings that change the image, besides the scene file: parts of one render share them.
std::string settingsText(const bde::SceneDesc& scene, std::optional<int> frame) {
    const bde::RenderSettings& r = scene.render;
    std::string passes;
    for (const std::string& p : r.passes) passes += p + ",";
    return "samples " + std::to_string(r.samples) + " seed " + std::to_string(r.seed) +
           " denoise " + std::to_string(r.denoise) + " half " + std::to_string(r.exrHalf) +
           " passes " + passes + " frame " + (frame ? std::to_string(*frame) : "none");
}

// --crop / --tile: the pixels to render, which must go into an .exr part.
std::optional<bde::PixelRect> partToRender(const Options& o, const bde::SceneDesc& scene,
                                           const std::string& format) {
    if (o.crop.empty() && o.tile.empty()) return std::nullopt;
    if (!o.crop.empty() && !o.tile.empty())
        throw bde::UsageError("expected --crop or --tile, not both");
    if (format != "exr")
        throw bde::UsageError(
            "a part of the image (--crop, --tile) goes into an .exr file; bde-render --merge "
            "PARTS... -o OUT assembles them into any format");
    return o.crop.empty() ? bde::tool::parseTile(o.tile, scene.render.width, scene.render.height)
                          : bde::tool::parseCrop(o.crop);
}

// A part of the image to render: the scene renders the crop alone, not denoised (the merge
// denoises the whole); returns what the part records of the render.
bde::tool::PartSettings renderPart(bde::SceneDesc& scene, const bde::PixelRect& part,
                                   std::string_view xml, std::optional<int> frame,
                                   const std::vector<bde::PointCloud>& clouds) {
    bde::RenderSettings& r = scene.render;
    const bde::tool::PartSettings settings{
        bde::tool::renderFingerprint(xml, settingsText(scene, frame), scene.lights, clouds),
        r.passes, r.denoise && r.illumination == bde::RenderSettings::Illumination::MonteCarlo,
        r.exrHalf};
    r.crop = part;
    r.denoise = false;
    return settings;
}

struct Timings {
    double load = 0, write = 0;
};

void printSummary(const bde::render::BuildReport& build, std::size_t dropped,
                  const bde::render::RenderScene& built, const bde::render::RenderStats& stats,
                  const Timings& times, const std::string& output);

// One render to do: the scene with the command line's settings applied, where it goes, and
// the part of the image when it is one.
struct RenderJob {
    bde::io::FileBytes xml;
    bde::SceneDesc scene;
    std::string output, format;
    std::optional<bde::PixelRect> part;
};

// The scene of SCENE with the options' settings, frame and output, checked before any work.
RenderJob prepareRender(const Options& o) {
    if (o.inputs.size() != 1) throw bde::UsageError("expected one SCENE (or --init CLOUD...)");
    RenderJob job;
    job.xml = bde::io::readFileOrStdin(o.inputs.front());
    bde::SceneDesc& scene = job.scene;
    scene = bde::io::readSceneFromMemory(job.xml.view(), o.inputs.front());
    bde::RenderSettings& r = scene.render;
    if (o.threads) r.threads = *o.threads;
    bde::setThreadBudget(r.threads);  // threads= holds for the whole run too
    if (o.samples) r.samples = *o.samples;
    if (o.seed) r.seed = static_cast<std::uint64_t>(*o.seed);
    job.output = applyFrame(scene, o.frame, !o.output.empty() ? o.output : r.output);
    if (job.output.empty())
        throw bde::UsageError("no output: give -o OUT.png|OUT.pfm or output=\"...\" in <render>");
    job.format = imageFormat(o.format, job.output);
    if (!o.passes.empty()) r.passes = o.passes;
    if (o.half) r.exrHalf = true;
    if (o.denoise) r.denoise = true;
    job.part = partToRender(o, scene, job.format);
    if (!job.part) checkPassesFormat(job.format, !r.passes.empty(), r.exrHalf, job.output);
    bde::io::checkOutputPath(job.output);  // before the render, not after it
    if (!o.quiet)
        for (const auto& w : scene.warnings)
            std::fprintf(stderr, "%s: warning: %s\n", kTool, w.c_str());
    return job;
}

// Reads the job's clouds, builds the surfels (or takes the saved tree `treePath`), renders,
// writes the image or the part, and reports.
void render(RenderJob& job, const std::string& treePath, std::optional<int> frame,
            const std::string& progress, bool quiet, double prepareSeconds) {
    const auto t0 = bde::Clock::now();
    bde::SceneDesc& scene = job.scene;
    const bde::tool::ProgressBars bars = bde::tool::progressBars(kTool, progress, quiet);
    std::size_t dropped = 0;
    std::vector<bde::PointCloud> clouds =
        bde::io::readSceneClouds(scene, {}, &dropped, bars.phase("reading"));
    const bde::tool::PartSettings partSettings =
        job.part ? renderPart(scene, *job.part, job.xml.view(), frame, clouds)
                 : bde::tool::PartSettings{};
    std::optional<bde::render::SavedTree> saved = readSavedTree(treePath);
    const double loadSeconds = prepareSeconds + bde::secondsSince(t0);
    bde::render::BuildReport build;
    const bde::render::BuildProgress building{bars.phase("estimating normals"),
                                              bars.phase("surfel radii"),
                                              bars.phase("building the tree")};
    bde::render::RenderScene built =
        bde::render::buildRenderScene(scene, clouds, build, saved ? &*saved : nullptr, building);
    if (scene.camera.automatic) frameAutomatically(scene, built, clouds, quiet);
    clouds.clear();
    std::vector<std::string> warnings = bde::render::sceneWarnings(built, scene);

    bde::render::RenderStats stats;
    bde::ImagePasses passes;
    bde::Image image =
        bde::render::renderImage(built, scene, stats, bars.phase("rendering"),
                                 scene.render.passes.empty() && !job.part ? nullptr : &passes);
    const auto t1 = bde::Clock::now();
    if (job.part)
        bde::tool::writePart(image, passes, scene.render.width, scene.render.height, *job.part,
                             partSettings, job.output);
    else
        writeImage(image, std::move(passes), job.format, scene.render.passes, scene.render.exrHalf,
                   job.output);
    const Timings times{loadSeconds, bde::secondsSince(t1)};
    if (quiet) return;
    // After the summary's progress bar: why the image may be black, if it is.
    for (const std::string& w : bde::render::imageWarnings(image)) warnings.push_back(w);
    printSummary(build, dropped, built, stats, times, job.output);
    for (const std::string& w : warnings)
        std::fprintf(stderr, "%s: warning: %s\n", kTool, w.c_str());
}

// One entry per job: a scene for the clouds (--init), parts assembled (--merge), or a render
// (the whole image, a part of it, or a frame of a camera path).
void run(const Options& o) {
    if (o.init) return writeInit(o.inputs, o.output);
    if (o.merge) return mergeParts(o.inputs, o.output, o.format, o.quiet);
    const auto t0 = bde::Clock::now();
    RenderJob job = prepareRender(o);
    render(job, o.tree, o.frame, o.progress, o.quiet, bde::secondsSince(t0));
}

void printSummary(const bde::render::BuildReport& build, std::size_t dropped,
                  const bde::render::RenderScene& built, const bde::render::RenderStats& stats,
                  const Timings& times, const std::string& output) {
    std::fprintf(stderr,
                 "%s: %zu surfels (%zu invalid points dropped, %zu normals estimated, %zu discs "
                 "left out without a normal, radius %s), %zu lights; "
                 "%zu rays (%zu camera, %zu shadow, %zu bounce), %.2f Mrays/s\n",
                 kTool, build.surfels, dropped, build.normalsEstimated, build.normalsFailed,
                 build.radiusSource.c_str(), built.lights().size(), stats.rays(), stats.cameraRays,
                 stats.shadowRays, stats.bounceRays,
                 stats.rays() / std::max(stats.seconds, 1e-9) / 1e6);
    std::fprintf(stderr,
                 "%s: time: load %.3f s, normals %.3f s, radii %.3f s, tree %.3f s%s, render %.3f "
                 "s, write %.3f s; wrote %s\n",
                 kTool, times.load, build.normalSeconds, build.radiusSeconds, build.treeSeconds,
                 build.treeLoaded ? " (loaded)" : "", stats.seconds, times.write, output.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Ray trace a scene of surfels (docs/scene-xml.md) to a PNG, PFM or OpenEXR.",
                 kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    app.add_option("SCENE", o.inputs,
                   "scene XML file; with --init, the clouds to write a scene for; with "
                   "--merge, the parts");
    app.add_flag("--init", o.init,
                 "write a complete, commented scene for the CLOUDs to stdout (camera framed, "
                 "one light, every default spelled out): bde-render --init scan.ply > scene.xml");
    app.add_option("-o,--output", o.output,
                   "image (.png: 8-bit sRGB, .pfm: linear float, .exr: OpenEXR, linear, with "
                   "passes; - for stdout); wins over output=");
    app.add_option("--format", o.format, "image format (default: from OUT's extension; png for -)")
        ->check(CLI::IsMember({"png", "pfm", "exr"}));
    app.add_option("--passes", o.passes,
                   "passes written into the .exr beside the image: albedo, normal, depth, "
                   "samples, variance, emission, noisy (comma-separated); wins over passes=")
        ->delimiter(',')
        ->check(CLI::IsMember(bde::passNames()));
    app.add_flag("--denoise", o.denoise,
                 "denoise the Monte Carlo estimate (as denoise=\"true\"); the noisy one is the "
                 ".exr's noisy pass");
    app.add_flag("--half", o.half, "16-bit half floats in the .exr (as exr_half=\"true\")");
    app.add_option("--tile", o.tile,
                   "render part I of N (0 <= I < N; bands of rows) into an .exr part for "
                   "--merge: jobs of a scheduler, each pixel exactly the whole render's");
    app.add_option("--crop", o.crop,
                   "render the pixels [x0, x1) x [y0, y1) only, into an .exr part for --merge");
    app.add_flag("--merge", o.merge,
                 "assemble the .exr parts (SCENE...) of one render into -o OUT (.png, .pfm or "
                 ".exr), denoised if the render asked for it: bit for bit the whole render");
    app.add_option("--frame", o.frame,
                   "render frame F of the scene's camera path (<camera frame=\"F\"> keys, "
                   "interpolated); '#'s in the output become F, zero-padded: frame_####.png")
        ->check(CLI::NonNegativeNumber.description(""));
    app.add_option(
        "--tree", o.tree,
        "a k-d tree file from bde-kdbuild, traced instead of building the scene's accelerator");
    bde::tool::addThreadsOption(app, o.threads,
                                "threads for every phase (0: all cores); wins over threads=");
    app.add_option("--samples", o.samples, "paths per pixel; wins over samples=")
        ->check(CLI::Range(1, bde::kMaxSamples).description(""));
    app.add_option("--seed", o.seed, "random seed, 0 or more; wins over seed=")
        ->check(CLI::Validator(
            [](std::string& v) {
                return v.rfind('-', 0) == 0 ? "expected a seed of 0 or more, found " + v
                                            : std::string();
            },
            ""));
    bde::tool::addProgressFlag(app, o.progress);
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

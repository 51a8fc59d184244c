// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-kdbuild: build the SAH k-d tree over a cloud's surfels and save it, or check a
// saved tree file (and that it belongs to a cloud).
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/io/scene_clouds.h"
#include "bde/io/scene_xml.h"
#include "bde/kdtree/surfel_tree.h"
#include "bde/kdtree/tree_file.h"
#include "bde/render/render_scene.h"

#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-kdbuild";

struct Options {
    std::string input, output, check;
    std::string shape = "disc";
    std::string radius = "auto";
    bde::kdtree::SahOptions sah;
    int threads = 0;  // --threads: the run's budget (set at parse)
    bool quiet = false, points = false;
    std::string progress;  // --progress: "" (not given), "true" (bars) or "lines"
};

void parseArgs(CLI::App& app, Options& o) {
    app.add_option(
        "IN", o.input,
        "cloud, or scene XML (the tree then covers every surfel bde-render makes of it); "
        "with --check: what the tree must match");
    app.add_option("OUT", o.output, "tree file to write, or - for stdout (as -o)");
    app.add_option("-o,--output", o.output, "tree file to write, or - for stdout");
    app.add_option("--check", o.check, "verify this tree file instead of building one");
    app.add_option("--shape", o.shape, "surfel shape")
        ->check(CLI::IsMember({"disc", "sphere"}))
        ->capture_default_str();
    app.add_option("--radius", o.radius,
                   "surfel radius, or auto (from the neighbour spacing); a "
                   "radius field in the cloud wins")
        ->capture_default_str();
    app.add_option("--leaf", o.sah.maxLeaf,
                   "leaf size: nodes of at most this many surfels become leaves, larger ones split "
                   "while the SAH pays (the scene's kd_nodes)")
        ->capture_default_str();
    app.add_option("--isect-cost", o.sah.intersectCost, "SAH cost of a ray-surfel test")
        ->capture_default_str();
    app.add_option("--trav-cost", o.sah.traversalCost, "SAH cost of a traversal step")
        ->capture_default_str();
    app.add_option("--empty-bonus", o.sah.emptyBonus, "SAH bonus for an empty child, in [0, 1]")
        ->capture_default_str();
    app.add_option("--max-depth", o.sah.maxDepth, "deepest level; -1: 8 + 1.3 log2 N")
        ->capture_default_str();
    app.add_flag("--points", o.points,
                 "build the point tree for neighbour queries (bde-normals --tree) instead");
    bde::tool::addProgressFlag(app, o.progress);
    bde::tool::addThreadsOption(app, o.threads, "threads for every phase (0: all cores)");
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
}

std::optional<float> parseRadius(const std::string& text) {
    if (text == "auto") return std::nullopt;
    try {
        std::size_t used = 0;
        float r = std::stof(text, &used);
        if (used == text.size() && r > 0 && std::isfinite(r)) return r;
    } catch (const std::exception&) {
    }
    throw bde::UsageError("--radius: expected a positive number or auto, found '" + text + "'");
}

void printStatistics(const bde::kdtree::SurfelTree& tree, std::size_t surfels, double seconds,
                     const char* radiusSource) {
    auto s = bde::kdtree::statistics(tree, surfels);
    std::fprintf(
        stderr,
        "%s: %zu surfels (radius: %s), %zu nodes, %zu leaves (%zu empty), depth %zu "
        "(limit %d), leaf mean %.2f largest %zu, SAH cost %.1f, %.1f bytes/surfel%s\n",
        kTool, surfels, radiusSource, s.nodes, s.leaves, s.emptyLeaves, s.depth,
        tree.options.maxDepth, s.meanLeaf, s.largestLeaf, s.sahCost, s.bytesPerSurfel,
        seconds < 0 ? "" : (", built in " + std::to_string(seconds).substr(0, 5) + " s").c_str());
}

bool isScene(const std::string& path) {
    return path.size() > 4 && path.compare(path.size() - 4, 4, ".xml") == 0;
}

// The surfels bde-render makes of IN, without their tree: of a scene file as it says, of
// a cloud as bde-render renders it untransformed (render::sceneOfCloud), through the same
// reading and the same buildRenderScene, so that a tree --check accepts is one bde-render
// accepts.
struct SurfelsOfInput {
    bde::render::RenderScene scene;
    bde::render::BuildReport report;
};

SurfelsOfInput surfelsOf(const std::string& input, bde::SurfelShape shape,
                         std::optional<float> radius, const bde::tool::ProgressBars& bars) {
    bde::SceneDesc scene = isScene(input) ? bde::io::readScene(input)
                                          : bde::render::sceneOfCloud(input, shape, radius);
    scene.render.accelerator = bde::RenderSettings::Accelerator::None;  // its own tree
    const std::vector<bde::PointCloud> clouds =
        bde::io::readSceneClouds(scene, {}, nullptr, bars.phase("reading"));
    SurfelsOfInput out;
    out.scene = bde::render::buildRenderScene(
        scene, clouds, out.report, nullptr,
        {bars.phase("estimating normals"), bars.phase("surfel radii"), {}});
    return out;
}

void check(const Options& o) {
    bde::io::FileBytes bytes = bde::io::readFileOrStdin(o.check);
    bde::kdtree::TreeFileInfo info;
    bde::kdtree::SurfelTree tree = bde::kdtree::decodeSurfelTree(bytes.view(), o.check, info);
    if (!o.input.empty()) {
        const std::optional<float> radius = std::isnan(info.uniformRadius)
                                                ? std::nullopt
                                                : std::optional<float>(info.uniformRadius);
        const SurfelsOfInput surfels = surfelsOf(
            o.input, info.shape, radius, bde::tool::progressBars(kTool, o.progress, o.quiet));
        bde::kdtree::checkTreeMatches(info, surfels.scene.view(), o.check);
    }
    if (!o.quiet) {
        std::fprintf(stderr, "%s: %s: valid%s\n", kTool, o.check.c_str(),
                     o.input.empty() ? "" : (", matches " + o.input).c_str());
        printStatistics(tree, info.surfelCount, -1.0,
                        std::isnan(info.uniformRadius) ? "per point" : "uniform");
    }
}

// What building the surfels did that the user did not ask for: normals estimated (the
// cloud had none), points left out (no normal could be fitted).
void printSurfelNotes(const bde::render::BuildReport& report) {
    if (report.normalsEstimated > 0)
        std::fprintf(stderr,
                     "%s: note: estimated the normals of %zu points as bde-render does (16 "
                     "nearest neighbours, or the scene's estimation settings)\n",
                     kTool, report.normalsEstimated);
    if (report.normalsFailed > 0)
        std::fprintf(stderr, "%s: note: %zu points left out: too few neighbours for a normal\n",
                     kTool, report.normalsFailed);
}

// The point tree of a cloud, for bde-normals --tree.
void buildPoints(const Options& o) {
    bde::io::ReadOptions read;
    read.keepInvalid = true;
    read.progress = bde::tool::progressBars(kTool, o.progress, o.quiet).phase("reading");
    bde::PointCloud cloud = bde::io::readCloud(o.input, read);
    const auto start = bde::Clock::now();
    bde::kdtree::PointTree tree = bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    const double seconds = bde::secondsSince(start);
    bde::io::writeFileAtomically(
        o.output,
        bde::kdtree::encodePointTree(
            tree, cloud.size(), bde::kdtree::hashPoints(cloud.positions.data(), cloud.size())));
    if (!o.quiet)
        std::fprintf(
            stderr,
            "%s: point tree over %zu of %zu points, %zu nodes, depth %zu, built in %.3f s\n", kTool,
            tree.size(), cloud.size(), tree.nodes.size(), tree.depth, seconds);
}

void run(const Options& o) {
    if (!o.check.empty()) return check(o);
    if (o.input.empty() || o.output.empty())
        throw bde::UsageError("expected IN and -o TREE (or --check TREE)");
    bde::io::checkOutputPath(o.output);  // before the work, not after it
    if (o.points) return buildPoints(o);
    const std::optional<float> radius = parseRadius(o.radius);
    const bde::tool::ProgressBars bars = bde::tool::progressBars(kTool, o.progress, o.quiet);
    const SurfelsOfInput surfels =
        surfelsOf(o.input, o.shape == "disc" ? bde::SurfelShape::Disc : bde::SurfelShape::Sphere,
                  radius, bars);
    const bde::SurfelView* view = &surfels.scene.view();
    const auto start = bde::Clock::now();
    bde::kdtree::SurfelTree tree =
        bde::kdtree::buildSurfelTree(*view, o.sah, bars.phase("building the tree"));
    const double seconds = bde::secondsSince(start);

    bde::kdtree::TreeFileInfo info;
    info.shape = view->shape;
    info.surfelCount = view->count;
    info.surfelHash = bde::kdtree::hashSurfels(*view);
    // The radius the user gave a cloud, so that --check TREE CLOUD can make the same
    // surfels again; NaN for radii from the cloud, from the spacing or from a scene file.
    info.uniformRadius = !isScene(o.input) && surfels.report.radiusSource == "given"
                             ? *radius
                             : std::numeric_limits<float>::quiet_NaN();
    bde::io::writeFileAtomically(o.output, bde::kdtree::encodeSurfelTree(tree, info));
    if (o.quiet) return;
    printSurfelNotes(surfels.report);
    printStatistics(tree, view->count, seconds, surfels.report.radiusSource.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Build the SAH k-d tree over a cloud's surfels (for bde-render --tree, which traces it "
        "instead of building the scene's BVH), or check one.",
        kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    parseArgs(app, o);
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

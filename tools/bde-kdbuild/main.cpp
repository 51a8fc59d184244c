// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-kdbuild: build the SAH k-d tree over a cloud's surfels and save it, or check a
// saved tree file (and that it belongs to a cloud).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/io/scene_xml.h"
#include "bde/kdtree/cloud_surfels.h"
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
    bool quiet = false, points = false;
};

void parseArgs(CLI::App& app, Options& o) {
    app.add_option(
        "IN", o.input,
        "cloud, or scene XML (the tree then covers every surfel bde-render makes of it); "
        "with --check: what the tree must match");
    app.add_option("-o,--output", o.output, "tree file to write, or - for stdout");
    app.add_option("--check", o.check, "verify this tree file instead of building one");
    app.add_option("--shape", o.shape, "surfel shape")
        ->check(CLI::IsMember({"disc", "sphere"}))
        ->capture_default_str();
    app.add_option("--radius", o.radius,
                   "surfel radius, or auto (from the neighbour spacing); a "
                   "radius field in the cloud wins")
        ->capture_default_str();
    app.add_option("--leaf", o.sah.maxLeaf, "most surfels in a leaf (the scene's kd_nodes)")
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

// The surfels bde-render makes of a scene file, without its tree.
bde::render::RenderScene sceneSurfels(const std::string& path) {
    bde::SceneDesc scene = bde::io::readScene(path);
    scene.render.kdAccel = false;
    std::vector<bde::PointCloud> clouds;
    for (const auto& obj : scene.objects) clouds.push_back(bde::io::readCloud(obj.path));
    bde::render::BuildReport report;
    return bde::render::buildRenderScene(scene, clouds, report);
}

void check(const Options& o) {
    bde::io::FileBytes bytes = bde::io::readFileOrStdin(o.check);
    bde::kdtree::TreeFileInfo info;
    bde::kdtree::SurfelTree tree = bde::kdtree::decodeSurfelTree(bytes.view(), o.check, info);
    if (!o.input.empty() && isScene(o.input)) {
        bde::render::RenderScene scene = sceneSurfels(o.input);
        bde::kdtree::checkTreeMatches(info, scene.view, o.check);
    } else if (!o.input.empty()) {
        bde::PointCloud cloud = bde::io::readCloud(o.input);
        auto surfels = bde::kdtree::surfelsOf(cloud, info.shape,
                                              std::isnan(info.uniformRadius)
                                                  ? std::nullopt
                                                  : std::optional<float>(info.uniformRadius),
                                              o.input);
        bde::kdtree::checkTreeMatches(info, surfels.view, o.check);
    }
    if (!o.quiet) {
        std::fprintf(stderr, "%s: %s: valid%s\n", kTool, o.check.c_str(),
                     o.input.empty() ? "" : (", matches " + o.input).c_str());
        printStatistics(tree, info.surfelCount, -1.0,
                        std::isnan(info.uniformRadius) ? "per point" : "uniform");
    }
}

// The point tree of a cloud, for bde-normals --tree.
void buildPoints(const Options& o) {
    bde::PointCloud cloud = bde::io::readCloud(o.input, {std::nullopt, true});
    auto start = std::chrono::steady_clock::now();
    bde::kdtree::PointTree tree = bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    if (o.points) return buildPoints(o);
    const std::optional<float> radius = parseRadius(o.radius);
    const auto shape =
        o.shape == "disc" ? bde::kdtree::SurfelShape::Disc : bde::kdtree::SurfelShape::Sphere;
    // The surfels: of a scene (as bde-render makes them), or of one cloud.
    bde::render::RenderScene scene;
    bde::PointCloud cloud;
    bde::kdtree::CloudSurfels cloudSurfels;
    const bde::kdtree::SurfelView* view;
    const char* radiusSource;
    if (isScene(o.input)) {
        scene = sceneSurfels(o.input);
        view = &scene.view;
        radiusSource = "as bde-render makes them";
    } else {
        cloud = bde::io::readCloud(o.input);
        cloudSurfels = bde::kdtree::surfelsOf(cloud, shape, radius, o.input);
        view = &cloudSurfels.view;
        radiusSource = cloudSurfels.radiusSource;
    }

    auto start = std::chrono::steady_clock::now();
    bde::kdtree::SurfelTree tree = bde::kdtree::buildSurfelTree(*view, o.sah);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    bde::kdtree::TreeFileInfo info;
    info.shape = view->shape;
    info.surfelCount = view->count;
    info.surfelHash = bde::kdtree::hashSurfels(*view);
    info.uniformRadius =
        view->radii ? std::numeric_limits<float>::quiet_NaN() : view->uniformRadius;
    bde::io::writeFileAtomically(o.output, bde::kdtree::encodeSurfelTree(tree, info));
    if (!o.quiet) printStatistics(tree, view->count, seconds, radiusSource);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Build the SAH k-d tree over a cloud's surfels (for bde-render --tree), or check one.",
        kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    parseArgs(app, o);
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

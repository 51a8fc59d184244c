// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-tile: a cloud into spatial tiles with halos, each an independent job's input, and
// the processed tiles' cores back into one cloud in the original order (tiles.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "bde/core/point_cloud.h"
#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"

#include "tiles.h"
#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-tile";

struct Options {
    std::string input, dir, output, to;
    double size = 0;
    std::optional<double> halo, radius;
    std::optional<std::size_t> knn;
    int threads = 0;
    bool quiet = false;
};

// The halo the following stage needs: --halo as given, else each tile's from the
// neighbourhoods of its points (the nearer bound when both k and a radius bound them, as
// bde-normals -k K --radius R).
std::string setHalo(const Options& o, const bde::PointCloud& cloud, bde::tool::SplitOptions& s) {
    if (o.halo) {
        s.halo = *o.halo;
        return "as given";
    }
    if (!o.knn && !o.radius)
        throw bde::UsageError(
            "expected the neighbourhood of the stage that follows (--knn K, --radius R) or "
            "--halo H, so that every tile holds its points' neighbours");
    if (!o.knn) {
        s.halo = *o.radius;
        return "the radius";
    }
    s.reach = bde::tool::knnReach(cloud, *o.knn);
    if (o.radius)
        for (float& r : s.reach) r = std::min(r, float(*o.radius));
    return "each tile's farthest " + std::to_string(*o.knn) + "th nearest neighbour";
}

void split(const Options& o) {
    // What would fail after the work, refused before it.
    if (o.radius && !(*o.radius > 0 && std::isfinite(*o.radius)))
        throw bde::UsageError("--radius: expected a positive distance");
    if (std::filesystem::exists(o.dir) && !std::filesystem::is_directory(o.dir))
        throw bde::UsageError("DIR: " + o.dir + " is a file, expected a folder for the tiles");
    bde::io::ReadReport read;
    const bde::PointCloud cloud = bde::io::readCloud(o.input, {}, &read);
    const std::size_t dropped = read.invalidDropped;
    bde::tool::SplitOptions s;
    s.size = o.size;
    s.source = o.input;
    const std::string why = setHalo(o, cloud, s);
    if (!o.to.empty()) s.format = bde::io::parseFormat(o.to);
    const bde::tool::SplitReport r = bde::tool::splitCloud(cloud, o.dir, s);
    if (o.quiet) return;
    if (dropped)
        std::fprintf(
            stderr,
            "%s: note: %zu points with NaN/Inf coordinates dropped (as bde-normals drops them)\n",
            kTool, dropped);
    std::fprintf(stderr,
                 "%s: %zu points into %zu tiles of side %g, halo up to %g (%s): %zu halo "
                 "points (%.1f%% more); index %s/tiles.txt\n",
                 kTool, r.points, r.tiles, s.size, r.widestHalo, why.c_str(), r.haloPoints,
                 r.points ? 100.0 * double(r.haloPoints) / double(r.points) : 0.0, o.dir.c_str());
}

void merge(const Options& o) {
    bde::io::checkOutputPath(o.output);  // before the work, not after it
    const bde::PointCloud merged = bde::tool::mergeTiles(o.dir);
    bde::io::WriteOptions w;
    if (!o.to.empty()) w.format = bde::io::parseFormat(o.to);
    std::vector<std::string> notes;
    bde::io::writeCloud(merged, o.output, w, &notes);
    if (o.quiet) return;
    for (const std::string& n : notes) std::fprintf(stderr, "%s: note: %s\n", kTool, n.c_str());
    std::fprintf(stderr, "%s: merged %zu points; wrote %s\n", kTool, merged.size(),
                 o.output.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Split a cloud into spatial tiles with halos for independent jobs, and merge "
        "the processed tiles back in the original order.",
        kTool};
    bde::tool::addVersionFlag(app, kTool);
    app.require_subcommand(1);
    app.fallthrough();  // -q after the subcommand too
    Options o;
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
    CLI::App* s = app.add_subcommand(
        "split",
        "IN into DIR: square x y tiles of side --size, each with every point within the halo");
    s->add_option("IN", o.input, "input cloud, or - for stdin")->required();
    s->add_option("DIR", o.dir, "folder for the tiles and their index (created if missing)")
        ->required();
    s->add_option("--size", o.size, "the tiles' side in cloud units")->required();
    s->add_option("--knn", o.knn,
                  "the stage that follows takes the K nearest neighbours (bde-normals -k K): "
                  "the halo covers every point's K-th nearest")
        ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20).description(""));
    CLI::Option* knn = s->get_option("--knn");
    CLI::Option* radius = s->add_option(
        "--radius", o.radius,
        "the stage takes the neighbours within R (bde-normals --radius R): the halo is R");
    // A halo given with a neighbourhood would silently win over it: one or the other.
    s->add_option("--halo", o.halo, "the halo, in cloud units, instead of --knn / --radius")
        ->excludes(knn)
        ->excludes(radius);
    s->add_option("--to", o.to, "the tiles' format (default: bde, exact and with every field)")
        ->check(CLI::IsMember(bde::io::formatNames()));
    bde::tool::addThreadsOption(*s, o.threads, "threads for every phase (0: all cores)");
    CLI::App* m = app.add_subcommand(
        "merge", "DIR's processed tiles into OUT: their cores, in the original point order");
    m->add_option("DIR", o.dir, "the folder bde-tile split wrote")->required();
    m->add_option("OUT", o.output, "output cloud, or - for stdout")->required();
    m->add_option("--to", o.to, "output format (default: from OUT's extension; bde for -)")
        ->check(CLI::IsMember(bde::io::formatNames()));
    bde::tool::addThreadsOption(*m, o.threads, "threads for every phase (0: all cores)");
    return bde::tool::runTool(kTool, app, argc, argv, [&] {
        if (s->parsed())
            split(o);
        else
            merge(o);
    });
}

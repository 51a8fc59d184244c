// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-normals: estimate normals and curvature (weighted least squares), orient them, and
// compare them with a reference cloud or with PCL's NormalEstimationOMP.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bde/core/timing.h"
#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/tree_file.h"
#include "bde/normals/compare.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

#include "pcl_peer.h"
#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-normals";

struct Options {
    std::string input, output, from, to;
    long long k = 16;
    float radius = 0, minDistance = 0, weightExponent = 0;
    std::string centre = "centroid", orient = "viewpoint", backend = "kdtree";
    std::vector<float> viewpoint;
    int threads = 0;
    bool keepInvalid = false, dropInvalid = false, comparePcl = false, quiet = false,
         kGiven = false;
    std::string compare, tree;
};

void parseArgs(CLI::App& app, Options& o) {
    app.add_option("IN", o.input, "input cloud, or - for stdin")->required();
    app.add_option("OUT", o.output,
                   "output cloud (every input field plus normals and curvature), or -")
        ->required();
    app.add_option("-k", o.k,
                   "nearest neighbours, the point included (with --radius: at most k within it)")
        ->check(CLI::Range(1LL, bde::kMaxNeighbours).description(""))
        ->capture_default_str()
        ->each([&o](const std::string&) { o.kGiven = true; });
    app.add_option("--radius", o.radius,
                   "neighbour search radius (alone: every neighbour within it)");
    app.add_option("--min-dist", o.minDistance, "leave out neighbours closer than this");
    app.add_option("--weight-exponent", o.weightExponent, "r of the weight d^-r (0: plain PCA)")
        ->capture_default_str();
    app.add_option("--centre", o.centre, "centre of the fit")
        ->check(CLI::IsMember({"centroid", "point"}))
        ->capture_default_str();
    app.add_option("--orient", o.orient, "orientation")
        ->check(CLI::IsMember({"none", "viewpoint", "mst"}))
        ->capture_default_str();
    app.add_option("--viewpoint", o.viewpoint, "x,y,z to face (default: the cloud's VIEWPOINT)")
        ->delimiter(',')
        ->expected(3);
    app.add_option("--backend", o.backend, "neighbour search")
        ->check(CLI::IsMember({"kdtree", "flann", "brute"}))
        ->capture_default_str();
    bde::tool::addThreadsOption(app, o.threads, "threads (0: all cores)");
    app.add_option("--tree", o.tree,
                   "a point tree from bde-kdbuild --points over IN, instead of building one");
    app.add_flag("--keep-invalid", o.keepInvalid,
                 "keep points with NaN/Inf coordinates (with NaN normals) and an organized "
                 "width x height, as bde-convert --keep-invalid (default: dropped, counted)");
    app.add_flag("--drop-invalid", o.dropInvalid, "the default; accepted for old scripts")
        ->group("");
    app.add_option("--compare", o.compare,
                   "report angular error against this cloud's normals (matched by position)");
    app.add_flag("--compare-pcl", o.comparePcl,
                 "also run PCL's NormalEstimationOMP and report the difference and both timings");
    app.add_option("--from", o.from, "input format (default: sniffed)")
        ->check(CLI::IsMember({"bde", "pcd", "ply", "xyz"}));
    app.add_option("--to", o.to, "output format (default: from OUT; bde for -)")
        ->check(CLI::IsMember({"bde", "pcd", "ply", "xyz"}));
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
}

bde::normals::NormalOptions validate(const Options& o) {
    bde::normals::NormalOptions n;
    // -k alone, --radius alone, or both (hybrid); PCL's tool crashes on the last.
    n.k = (o.radius > 0 && !o.kGiven) ? 0 : std::size_t(o.k);
    n.radius = o.radius;
    n.minDistance = o.minDistance;
    n.weightExponent = o.weightExponent;
    n.centering =
        o.centre == "point" ? bde::normals::Centering::Point : bde::normals::Centering::Centroid;
    n.backend = o.backend == "brute" ? bde::normals::SearchBackend::BruteForce
                                     : bde::normals::SearchBackend::KdTree;
    n.threads = o.threads;
    if (n.k == 0 && !(n.radius > 0))
        throw bde::UsageError("-k must be at least 1 (or give --radius)");
    if (o.comparePcl && n.k > 0 && n.radius > 0)
        throw bde::UsageError(
            "--compare-pcl: PCL has no hybrid (k within radius) search; give -k or --radius");
    return n;
}

void printStatistics(const char* what, const bde::normals::AngleStatistics& s) {
    std::fprintf(stderr,
                 "%s: %s: %zu points compared: mean %.4f, median %.4f, 95th percentile %.4f, "
                 "largest %.4f degrees; opposite sign %.2f%%\n",
                 kTool, what, s.compared, s.meanDegrees, s.medianDegrees, s.p95Degrees,
                 s.maxDegrees, 100.0 * s.signDisagreement);
}

using bde::secondsSince;

// Most normals left NaN: say how many and what the spacing is, so that the next -k or
// --radius is right.
void warnMostlyNaN(const bde::PointCloud& cloud, const bde::normals::NormalOptions& options,
                   std::size_t failed) {
    const bde::kdtree::PointTree tree =
        bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    const float spacing = bde::kdtree::medianNeighbourDistance(
        tree, cloud.positions.data(), cloud.size(), std::max<std::size_t>(1, cloud.size() / 10000));
    std::string why = options.k > 0 && options.k < 3 ? "-k is below 3; " : "";
    if (options.radius > 0 && options.radius < 2 * spacing)
        why += "--radius " + std::to_string(options.radius) + " holds few neighbours; ";
    std::fprintf(stderr,
                 "%s: warning: %zu of %zu normals are NaN (fewer than 3 neighbours). %sthe median "
                 "spacing is %g: try -k 16, or --radius of a few spacings (%g)\n",
                 kTool, failed, cloud.size(), why.c_str(), spacing, 4 * spacing);
}

// The reference cloud of --compare, read (and checked) before any work is done.
bde::PointCloud readReference(const std::string& path) {
    bde::PointCloud ref = bde::io::readCloud(path, {std::nullopt, true});
    if (!ref.hasNormals())
        throw bde::InputError(bde::ErrorLocation{path, -1, -1, "normals"},
                              "the reference cloud has no normals");
    return ref;
}

// Reference normals for our points, matched by position (a reference point within a
// millionth of the cloud's size); unmatched points get NaN.
std::vector<float> matchedReference(const bde::PointCloud& cloud, const bde::PointCloud& ref,
                                    std::size_t& matched) {
    return bde::normals::matchNormalsByPosition(
        cloud.positions.data(), cloud.size(), ref.positions.data(), ref.normals.data(), ref.size(),
        1e-6f * cloud.bounds().diagonal().norm(), matched);
}

// The summary, the warnings and the comparisons with --compare and --compare-pcl.
void printReport(const Options& o, const bde::normals::NormalOptions& options,
                 const bde::PointCloud& cloud, const bde::PointCloud& reference, std::size_t failed,
                 double estimateSeconds, const std::string& orientation, double orientSeconds) {
    const std::size_t n = cloud.size();
    std::string hood = options.k > 0 ? "k=" + std::to_string(options.k) : std::string();
    if (options.radius > 0)
        hood += (hood.empty() ? "" : " within ") + std::string("radius ") +
                std::to_string(options.radius);
    std::fprintf(stderr,
                 "%s: %zu points, %s (%s), %zu normals estimated in %.3f s, %zu left NaN (too few "
                 "neighbours or invalid); oriented by %s in %.3f s\n",
                 kTool, n, hood.c_str(), o.backend.c_str(), n - failed, estimateSeconds, failed,
                 orientation.c_str(), orientSeconds);
    if (failed * 2 > n) warnMostlyNaN(cloud, options, failed);

    if (!o.compare.empty()) {
        std::size_t matched = 0;
        std::vector<float> ref = matchedReference(cloud, reference, matched);
        std::fprintf(stderr, "%s: %s: %zu of %zu points matched by position\n", kTool,
                     o.compare.c_str(), matched, n);
        printStatistics(("against " + o.compare).c_str(),
                        bde::normals::compareNormals(cloud.normals.data(), ref.data(), n));
    }
    if (o.comparePcl) {
        if (options.weightExponent != 0 || options.centering != bde::normals::Centering::Centroid ||
            options.minDistance > 0)
            std::fprintf(
                stderr,
                "%s: note: PCL computes plain PCA about the centroid; the settings here differ\n",
                kTool);
        std::vector<float> pn, pc;
        const auto start = bde::Clock::now();
        bde::tool::pclNormals(cloud.positions, options.k, options.radius, o.threads, pn, pc);
        const double pclSeconds = secondsSince(start);
        printStatistics("against PCL NormalEstimationOMP",
                        bde::normals::compareNormals(cloud.normals.data(), pn.data(), n));
        if (o.orient != "viewpoint")
            std::fprintf(
                stderr,
                "%s: note: PCL turns normals towards the viewpoint; with --orient %s the signs "
                "differ by design (angles ignore the sign)\n",
                kTool, o.orient.c_str());
        std::fprintf(stderr, "%s: time: ours %.3f s, PCL %.3f s (%.2fx)\n", kTool, estimateSeconds,
                     pclSeconds, pclSeconds / estimateSeconds);
    }
}

void run(const Options& o) {
    const bde::normals::NormalOptions options = validate(o);
    bde::io::ReadOptions r;
    if (!o.from.empty()) r.format = bde::io::parseFormat(o.from);
    if (o.keepInvalid && o.dropInvalid)
        throw bde::UsageError("give --keep-invalid or --drop-invalid, not both");
    r.keepInvalid = o.keepInvalid;
    bde::io::ReadReport report;
    bde::PointCloud cloud = bde::io::readCloud(o.input, r, &report);
    const std::size_t n = cloud.size();
    const bde::PointCloud reference =
        o.compare.empty() ? bde::PointCloud{} : readReference(o.compare);

    bde::kdtree::PointTree saved;
    bde::normals::NormalOptions estimate = options;
    // More neighbours than points is all of them: no buffer sized by an absurd -k.
    if (n > 0 && estimate.k > n) estimate.k = n;
    if (!o.tree.empty()) {
        if (o.backend != "kdtree") throw bde::UsageError("--tree needs --backend kdtree");
        bde::io::FileBytes bytes = bde::io::readFileOrStdin(o.tree);
        bde::kdtree::PointTreeFileInfo info;
        saved = bde::kdtree::decodePointTree(bytes.view(), o.tree, info);
        bde::kdtree::attachPoints(saved, info, cloud.positions.data(), n, o.tree);
        estimate.tree = &saved;
    }
    auto start = bde::Clock::now();
    bde::normals::NormalResult result;
    if (o.backend == "flann") {
        std::vector<std::size_t> offsets;
        std::vector<std::uint32_t> neighbours;
        bde::tool::flannNeighbours(cloud.positions, estimate.k, options.radius,
                                   o.threads > 0 ? o.threads : 0, offsets, neighbours);
        result = bde::normals::estimateNormalsFromNeighbours(cloud.positions.data(), n, offsets,
                                                             neighbours, options);
    } else {
        result = bde::normals::estimateNormals(cloud.positions.data(), n, estimate);
    }
    const double estimateSeconds = secondsSince(start);
    start = bde::Clock::now();
    std::string orientation = o.orient;
    if (o.orient == "viewpoint") {
        Eigen::Vector3f vp = o.viewpoint.size() == 3
                                 ? Eigen::Vector3f(o.viewpoint[0], o.viewpoint[1], o.viewpoint[2])
                                 : cloud.viewpoint.position;
        bde::normals::orientTowardsViewpoint(cloud.positions.data(), n, result.normals.data(), vp);
        char text[96];
        std::snprintf(text, sizeof text, "viewpoint (%g %g %g)", vp.x(), vp.y(), vp.z());
        orientation = text;
    } else if (o.orient == "mst") {
        std::size_t parts = bde::normals::orientByMinimumSpanningTree(cloud.positions.data(), n,
                                                                      result.normals.data());
        orientation = "minimum spanning tree (" + std::to_string(parts) + " connected parts)";
    }
    const double orientSeconds = secondsSince(start);
    const bool replaced = cloud.hasNormals();
    cloud.normals = std::move(result.normals);
    cloud.curvature = std::move(result.curvature);

    std::vector<std::string> notes = report.notes;
    if (report.invalidDropped > 0)
        notes.push_back(std::to_string(report.invalidDropped) +
                        " points with NaN/Inf coordinates dropped (--keep-invalid keeps them)");
    if (replaced) notes.push_back("the input's normals were replaced");
    bde::io::WriteOptions w;
    if (!o.to.empty()) w.format = bde::io::parseFormat(o.to);
    // The output goes last, once every comparison has run: a failure leaves no file.
    if (!o.quiet)
        printReport(o, options, cloud, reference, result.failed, estimateSeconds, orientation,
                    orientSeconds);
    bde::io::writeCloud(cloud, o.output, w, &notes);
    if (o.quiet) return;
    for (const auto& note : notes) std::fprintf(stderr, "%s: note: %s\n", kTool, note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Estimate point normals and curvature, orient them, compare them with a reference or PCL.",
        kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    parseArgs(app, o);
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-bench: BDE side by side with its peers, in one run, with ratios (peer / ours).
// Benchmarks report; the tests assert. Results go to docs/performance.md.
#include <iostream>

#include "bench_clouds.h"
#include "converge_bench.h"
#include "convert_bench.h"
#include "knn_bench.h"
#include "normals_bench.h"
#include "rays_bench.h"
#include "render_bench.h"
#include "scale_bench.h"
#include "tool_main.h"
#include "view_bench.h"

namespace {
constexpr const char* kTool = "bde-bench";
}

int main(int argc, char** argv) {
    CLI::App app{"Measure BDE against its peers (PCL, FLANN, nanoflann, Embree) in one run.",
                 kTool};
    bde::tool::addVersionFlag(app, kTool);
    app.require_subcommand(1);
    bool json = false;
    app.add_flag("--json", json, "one JSON object per case and line instead of a table");

    bde::bench::ConvertBenchOptions convert;
    convert.toolsDir = BDE_TOOLS_DIR;
    CLI::App* c = app.add_subcommand("convert", "bde-convert against pcl_converter");
    c->add_option("--points", convert.points, "points in the generated cloud")
        ->capture_default_str();
    c->add_option("--repeat", convert.repeat, "runs per tool and case; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    c->add_option("--work-dir", convert.workDir,
                  "keep the files here (default: a temporary folder)");
    c->add_flag("--json", json, "one JSON object per line");

    bde::bench::KnnBenchOptions knn;
    CLI::App* kc = app.add_subcommand("knn", "k-NN: the point tree against FLANN, nanoflann, PCL");
    kc->add_option("--points", knn.points,
                   "points, each also a query (the scans are tiled to at least this)")
        ->capture_default_str();
    kc->add_option("-k", knn.k, "neighbours per query")->capture_default_str();
    kc->add_option("--repeat", knn.repeat, "runs per library; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    kc->add_option("--threads", knn.threads, "thread counts to measure")
        ->delimiter(',')
        ->capture_default_str();
    knn.dataDir = BDE_DATA_DIR;
    kc->add_option("--clouds", knn.clouds, "random (order), scan_bunny, scan_table (scan order)")
        ->delimiter(',')
        ->check(CLI::IsMember(bde::bench::benchCloudNames()))
        ->capture_default_str();
    kc->add_flag("--json", json, "one JSON object per line");

    bde::bench::NormalsBenchOptions normals;
    CLI::App* nc =
        app.add_subcommand("normals", "normals: estimateNormals and bde-normals against PCL's");
    nc->add_option("--points", normals.points, "points (the scans are tiled to at least this)")
        ->capture_default_str();
    nc->add_option("-k", normals.k, "neighbours")->capture_default_str();
    nc->add_option("--repeat", normals.repeat, "runs; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    nc->add_option("--threads", normals.threads, "thread counts to measure")
        ->delimiter(',')
        ->capture_default_str();
    normals.dataDir = BDE_DATA_DIR;
    normals.toolsDir = BDE_TOOLS_DIR;
    nc->add_option("--clouds", normals.clouds,
                   "random (order), scan_bunny, scan_table (scan order)")
        ->delimiter(',')
        ->check(CLI::IsMember(bde::bench::benchCloudNames()))
        ->capture_default_str();
    nc->add_flag("!--no-tools", normals.tools,
                 "skip the whole-process cases (bde-normals against pcl_normal_estimation)");
    nc->add_flag("--json", json, "one JSON object per line");

    bde::bench::RenderBenchOptions renderOpts;
    renderOpts.bunny = std::string(BDE_DATA_DIR) + "/bun_zipper.ply";
    CLI::App* rb = app.add_subcommand(
        "render",
        "the thesis's Table 6.1: the bunny at 148 to 33,028 surfels, with and without the tree");
    rb->add_option("--bunny", renderOpts.bunny, "bun_zipper.ply")->capture_default_str();
    rb->add_option("--sizes", renderOpts.sizes, "surfel counts")
        ->delimiter(',')
        ->capture_default_str();
    rb->add_option("--repeat", renderOpts.repeat, "runs; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    rb->add_option("--threads", renderOpts.threads, "threads (0: all cores)")
        ->capture_default_str();
    rb->add_flag("!--no-brute", renderOpts.bruteForce, "skip the renders without the tree");
    rb->add_flag("--curve", renderOpts.curve,
                 "also time against samples (Figure 9.9) and a 500k-surfel Monte Carlo render");
    bde::bench::ConvergeBenchOptions converge;
    converge.scenes = BDE_SCENES_DIR;
    converge.data = BDE_DATA_DIR;
    bool converging = false;
    rb->add_flag("--converge", converging,
                 "instead: error against a long reference by wall-clock time, for the demo room "
                 "and a glossy variant, random / qmc / + importance / + adaptive / + denoise");
    rb->add_option("--converge-size", converge.size, "--converge: image width and height")
        ->capture_default_str();
    rb->add_option("--reference-samples", converge.referenceSamples,
                   "--converge: paths per pixel of the reference")
        ->capture_default_str();
    rb->add_option("--converge-samples", converge.samples, "--converge: paths per pixel")
        ->delimiter(',')
        ->capture_default_str();
    rb->add_flag("--json", json, "one JSON object per line");

    bde::bench::RaysBenchOptions rays;
    CLI::App* rc =
        app.add_subcommand("rays", "ray casting: the BVH and the SAH k-d tree against brute force and Embree");
    rc->add_option("--sizes", rays.sizes, "disc surfels per scene")
        ->delimiter(',')
        ->capture_default_str();
    rc->add_option("--rays", rays.rays, "rays per kind")->capture_default_str();
    rc->add_option("--threads", rays.threads, "thread counts to measure")
        ->delimiter(',')
        ->capture_default_str();
    rc->add_option("--repeat", rays.repeat, "runs per tracer; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    rays.scenes = BDE_SCENES_DIR;
    rays.data = BDE_DATA_DIR;
    rc->add_flag("!--no-closed", rays.closed,
                 "skip the closed scenes (the demo room, a sphere shell and a box room)");
    rc->add_flag("--json", json, "one JSON object per line");

    bde::bench::ViewBenchOptions viewOpts;
    viewOpts.toolsDir = BDE_TOOLS_DIR;
    CLI::App* vb = app.add_subcommand(
        "view", "bde-view to a screenshot and to a first frame, against pcl_viewer (needs X)");
    vb->add_option("--sizes", viewOpts.sizes, "points per cloud")
        ->delimiter(',')
        ->capture_default_str();
    vb->add_option("--repeat", viewOpts.repeat, "runs; the median is reported")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    vb->add_flag("!--no-peer", viewOpts.peer, "skip pcl_viewer");
    vb->add_flag("--json", json, "one JSON object per line");

    bde::bench::ScaleBenchOptions scale;
    scale.toolsDir = BDE_TOOLS_DIR;
    CLI::App* sc = app.add_subcommand(
        "scale", "convert and the tile pipeline at growing sizes: time and peak memory");
    sc->add_option("--sizes", scale.sizes, "points per generated cloud")
        ->delimiter(',')
        ->capture_default_str();
    sc->add_option("--jobs", scale.jobs, "parallel tile jobs (0: the cores)")
        ->capture_default_str();
    sc->add_flag("!--no-tiles", scale.tiles, "only convert and bde-info, not the tile pipeline");
    sc->add_option("--work-dir", scale.workDir,
                   "keep the files here (default: a temporary folder)");
    sc->add_flag("--json", json, "one JSON object per line");

    return bde::tool::runTool(kTool, app, argc, argv, [&] {
        std::vector<bde::bench::Result> results;
        if (c->parsed()) results = bde::bench::runConvertBench(convert);
        if (kc->parsed()) {
            results = bde::bench::runKnnBench(knn);
            for (auto& r : bde::bench::runPclSearchBench(knn)) results.push_back(r);
        }
        if (rc->parsed()) results = bde::bench::runRaysBench(rays);
        if (nc->parsed()) results = bde::bench::runNormalsBench(normals);
        if (rb->parsed() && converging) {
            converge.threads = renderOpts.threads;
            results = bde::bench::runConvergeBench(converge);
        } else if (rb->parsed()) {
            results = bde::bench::runRenderBench(renderOpts);
        }
        if (vb->parsed()) results = bde::bench::runViewBench(viewOpts);
        if (sc->parsed()) results = bde::bench::runScaleBench(scale);
        if (json) {
            for (const auto& r : results) bde::bench::printJson(r);
        } else {
            bde::bench::printTable(results);
        }
    });
}

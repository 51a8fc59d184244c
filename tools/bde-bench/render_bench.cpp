// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "render_bench.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "bde/io/cloud_io.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "bench_clouds.h"

namespace bde::bench {

namespace {

// The thesis's Table 6.1 (seconds, one thread of a 2011 laptop), by surfel count.
const std::map<std::size_t, std::pair<double, double>> kThesis = {{148, {0.29, 1.01}},
                                                                  {548, {0.33, 2.74}},
                                                                  {2116, {0.40, 9.46}},
                                                                  {8324, {1.68, 35.9}},
                                                                  {33028, {16.9, 152}}};

// A seeded subset of n bunny points, with normals estimated and oriented outwards.
PointCloud bunnySubset(const PointCloud& bunny, std::size_t n) {
    std::vector<std::size_t> order(bunny.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(1);
    std::shuffle(order.begin(), order.end(), rng);
    PointCloud c;
    for (std::size_t k = 0; k < std::min(n, order.size()); ++k)
        c.positions.insert(c.positions.end(), &bunny.positions[3 * order[k]],
                           &bunny.positions[3 * order[k]] + 3);
    normals::NormalOptions no;
    no.k = 12;
    normals::NormalResult r = normals::estimateNormals(c.positions.data(), c.size(), no);
    normals::orientByMinimumSpanningTree(c.positions.data(), c.size(), r.normals.data());
    c.normals = std::move(r.normals);
    c.width = static_cast<std::uint32_t>(c.size());
    return c;
}

SceneDesc tableScene(bool tree, int threads) {
    SceneDesc s;
    s.camera.position = {-0.02f, 0.11f, 0.45f};
    s.camera.lookAt = {-0.02f, 0.11f, 0.0f};
    s.camera.angleY = 30;
    s.render.width = 640;
    s.render.height = 360;
    s.render.illumination = RenderSettings::Illumination::Hard;
    s.render.accelerator =
        tree ? RenderSettings::Accelerator::Bvh : RenderSettings::Accelerator::None;
    s.render.threads = threads;
    s.render.ambient = {0.1f, 0.1f, 0.1f};
    s.material.diffuse = {0.8f, 0.7f, 0.6f};
    s.material.ambient = s.material.diffuse;
    s.lights.push_back({{0.3f, 0.4f, 0.5f}, {0.6f, 0.6f, 0.6f}});
    s.objects.push_back({"bunny", {}, std::nullopt, false, 0});
    return s;
}

// Table 6.1: the bunny subsets, hard shadows, with the tree (radii and build included)
// and, with --brute-force, without.
void addTable61(const PointCloud& bunny, const RenderBenchOptions& o,
                std::vector<Result>& results) {
    for (std::size_t n : o.sizes) {
        std::vector<PointCloud> clouds;
        clouds.push_back(bunnySubset(bunny, n));
        std::vector<double> withTree, without, renderOnly;
        for (int r = 0; r < o.repeat; ++r)
            for (bool tree : {true, false}) {
                if (!tree && !o.bruteForce) continue;
                SceneDesc desc = tableScene(tree, o.threads);
                auto start = bde::Clock::now();  // build (radii, tree) and render
                render::BuildReport report;
                render::RenderScene scene = render::buildRenderScene(desc, clouds, report);
                render::RenderStats stats;
                render::renderImage(scene, desc, stats);
                (tree ? withTree : without).push_back(secondsSince(start));
                if (tree) renderOnly.push_back(stats.seconds);
            }
        auto thesis = kThesis.count(n) ? kThesis.at(n) : std::pair<double, double>{0, 0};
        char note[240];
        std::snprintf(note, sizeof note,
                      "%zu surfels, 640x360 hard; times include radii and tree; rendering alone "
                      "%.3f s; thesis (2011, 1 thread): %.2f s with tree, %.1f s without",
                      clouds[0].size(), median(renderOnly), thesis.first, thesis.second);
        if (o.bruteForce)
            results.push_back({"render", "table6.1_" + std::to_string(n), median(withTree), "brute",
                               median(without), note});
        else
            results.push_back(
                {"render", "table6.1_" + std::to_string(n), median(withTree), "", 0.0, note});
    }
}

// The table scene under Monte Carlo light transport: `samples` paths a pixel to depth 3
// under a white sky.
SceneDesc monteCarloScene(int samples, int threads) {
    SceneDesc desc = tableScene(true, threads);
    desc.render.illumination = RenderSettings::Illumination::MonteCarlo;
    desc.render.samples = samples;
    desc.render.maxDepth = 3;
    desc.render.ambient = {1, 1, 1};
    return desc;
}

// Builds the scene and returns the median of o.repeat renders; `stats` holds the last one's.
double medianRender(const SceneDesc& desc, const std::vector<PointCloud>& clouds,
                    const RenderBenchOptions& o, render::RenderStats& stats) {
    render::BuildReport report;
    const render::RenderScene scene = render::buildRenderScene(desc, clouds, report);
    std::vector<double> times;
    for (int r = 0; r < o.repeat; ++r) {
        render::renderImage(scene, desc, stats);
        times.push_back(stats.seconds);
    }
    return median(times);
}

// Figure 9.9: time against samples per pixel.
void addSamplesCurve(const PointCloud& bunny, const RenderBenchOptions& o,
                     std::vector<Result>& results) {
    std::vector<PointCloud> clouds;
    clouds.push_back(bunnySubset(bunny, 33028));
    for (int samples : {1, 4, 16, 64}) {
        render::RenderStats stats;
        const double seconds = medianRender(monteCarloScene(samples, o.threads), clouds, o, stats);
        char note[160];
        std::snprintf(note, sizeof note,
                      "33028 surfels, 640x360 Monte Carlo depth 3, %d paths/pixel; %.2f Mrays/s",
                      samples, double(stats.rays()) / seconds / 1e6);
        results.push_back(
            {"render", "fig9.9_samples_" + std::to_string(samples), seconds, "", 0.0, note});
    }
}

// Monte Carlo throughput on 500,000 surfels (the wavy surface under a sky).
Result monteCarloThroughput(const RenderBenchOptions& o) {
    std::vector<PointCloud> big;
    big.push_back(wavySurface(500000));
    SceneDesc desc = monteCarloScene(16, o.threads);
    desc.camera.position = {0, -2.2f, 2.2f};
    desc.camera.lookAt = {0, 0, 0};
    desc.camera.up = {0, 0, 1};
    desc.camera.angleY = 50;
    desc.render.surfelRadius = 2.0f / std::sqrt(500000.0f);
    desc.lights = {{{0.5f, 0.5f, 2}, {2, 2, 2}}};
    render::RenderStats stats;
    const double seconds = medianRender(desc, big, o, stats);
    char note[200];
    std::snprintf(note, sizeof note,
                  "500000 disc surfels, 640x360 MC 16 paths depth 3: %zu rays, %.2f Mrays/s "
                  "(bench rays: same kinds vs Embree)",
                  stats.rays(), double(stats.rays()) / seconds / 1e6);
    return {"render", "mc_500k", seconds, "", 0.0, note};
}

}  // namespace

std::vector<Result> runRenderBench(const RenderBenchOptions& o) {
    PointCloud bunny = io::readCloud(o.bunny);
    std::vector<Result> results;
    addTable61(bunny, o, results);
    if (!o.curve) return results;
    addSamplesCurve(bunny, o, results);
    results.push_back(monteCarloThroughput(o));
    return results;
}

}  // namespace bde::bench

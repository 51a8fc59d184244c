// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "converge_bench.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/io/scene_xml.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

namespace bde::bench {
namespace {

// A sampler configuration of the comparison, each adding one thing to the one before.
struct Configuration {
    const char* name;
    RenderSettings::Sampler sampler;
    bool importance, adaptive, denoise;
};
constexpr Configuration kConfigurations[] = {
    {"random", RenderSettings::Sampler::Random, false, false, false},
    {"qmc", RenderSettings::Sampler::Qmc, false, false, false},
    {"qmc+importance", RenderSettings::Sampler::Qmc, true, false, false},
    {"+adaptive", RenderSettings::Sampler::Qmc, true, true, false},
    {"+denoise", RenderSettings::Sampler::Qmc, true, true, true},
};

// The demo room as scenes/cornell_mc.xml describes it, with the bunny's normals made as
// the demo makes them (bde-normals -k 16 --orient mst), at size x size.
SceneDesc demoRoom(const ConvergeBenchOptions& o, std::vector<PointCloud>& clouds) {
    const std::string xmlPath = o.scenes + "/cornell_mc.xml";
    std::string xml(io::readFileOrStdin(xmlPath).view());
    const std::string bunnyPath =
        (std::filesystem::temp_directory_path() / "bde-bench-bunny-normals.ply").string();
    PointCloud bunny = io::readCloud(o.data + "/bun_zipper.ply");
    normals::NormalOptions no;
    normals::NormalResult n = normals::estimateNormals(bunny.positions.data(), bunny.size(), no);
    normals::orientByMinimumSpanningTree(bunny.positions.data(), bunny.size(), n.normals.data());
    bunny.normals = std::move(n.normals);
    io::writeCloud(bunny, bunnyPath);
    const std::string demoPath = "../out/bunny_normals.ply";
    xml.replace(xml.find(demoPath), demoPath.size(), bunnyPath);
    SceneDesc scene = io::readSceneFromMemory(xml, xmlPath);
    scene.render.width = scene.render.height = o.size;
    scene.render.threads = o.threads;
    for (const SceneObjectDesc& object : scene.objects)
        clouds.push_back(io::readCloud(object.path));
    std::filesystem::remove(bunnyPath);
    return scene;
}

double rmsError(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::pow(a.rgb[i] - b.rgb[i], 2);
    return std::sqrt(sum / a.rgb.size());
}

// Every configuration at every path count against the reference, for one scene.
void convergeScene(const std::string& name, SceneDesc scene, const std::vector<PointCloud>& clouds,
                   const ConvergeBenchOptions& o, std::vector<Result>& results) {
    render::BuildReport report;
    const render::RenderScene built = render::buildRenderScene(scene, clouds, report);
    SceneDesc reference = scene;
    reference.render.samples = o.referenceSamples;
    render::RenderStats stats;
    const Image truth = render::renderImage(built, reference, stats);
    const double referenceSeconds = stats.seconds;
    for (const Configuration& c : kConfigurations)
        for (int samples : o.samples) {
            SceneDesc desc = scene;
            desc.render.sampler = c.sampler;
            desc.render.importance = c.importance;
            desc.render.adaptive = c.adaptive;
            desc.render.denoise = c.denoise;
            desc.render.samples = samples;
            desc.render.minSamples = std::min(samples, 8);
            desc.render.noiseThreshold = 0.02f;
            ImagePasses passes;
            const Image image = render::renderImage(built, desc, stats, {}, &passes);
            double mean = 0;
            for (std::uint32_t n : passes.samples) mean += n;
            mean /= double(passes.samples.size());
            char note[200];
            std::snprintf(note, sizeof note,
                          "rms error %.5f; %.1f paths/pixel of %d; reference %d paths (%.1f s)",
                          rmsError(image, truth), mean, samples, o.referenceSamples,
                          referenceSeconds);
            results.push_back({"render", name + "_" + c.name + "_" + std::to_string(samples),
                               stats.seconds, "", 0.0, note});
        }
}

}  // namespace

std::vector<Result> runConvergeBench(const ConvergeBenchOptions& o) {
    std::vector<PointCloud> clouds;
    SceneDesc room = demoRoom(o, clouds);
    std::vector<Result> results;
    convergeScene("room", room, clouds, o, results);
    // The glossy variant: the bunny (the last object) as a polished surface.
    SceneObjectDesc& bunny = room.objects.back();
    Material glossy = bunny.material.value_or(room.material);
    glossy.specular = {0.6f, 0.6f, 0.6f};
    glossy.phong = 200;
    bunny.material = glossy;
    convergeScene("glossy", room, clouds, o, results);
    return results;
}

}  // namespace bde::bench

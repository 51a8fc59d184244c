// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "converge_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "bench_scenes.h"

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
    // The denoiser on plain qmc: in a diffuse room the best of them.
    {"qmc+denoise", RenderSettings::Sampler::Qmc, false, false, true},
};

// The reference and where its lights are: pixels within kLightReach pixels of one that
// sees emission directly (the lamp and its rim, where a pixel's error is mostly how much
// of it the lamp covers, which only more camera samples settle and no denoiser can).
struct Reference {
    Image image;
    std::vector<bool> nearLight;
    double seconds = 0;
};
constexpr int kLightReach = 4;

std::vector<bool> nearLights(const Image& emission) {
    const int w = emission.width, h = emission.height;
    std::vector<bool> near(std::size_t(w) * h, false);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* e = emission.pixel(x, y);
            if (!(e[0] + e[1] + e[2] > 0)) continue;
            for (int j = std::max(0, y - kLightReach); j <= std::min(h - 1, y + kLightReach); ++j)
                for (int i = std::max(0, x - kLightReach); i <= std::min(w - 1, x + kLightReach);
                     ++i)
                    near[std::size_t(j) * w + i] = true;
        }
    return near;
}

// Root-mean-square errors against the reference: of the linear radiance; of what a PNG
// shows (each channel clamped to [0, 1], the display-referred error); and of the linear
// radiance away from the lights (their rims left out of the sum, the mean still over all
// pixels, so that the two parts' squares add up to the whole).
struct Errors {
    double linear = 0, display = 0, awayFromLights = 0;
};

Errors errorsOf(const Image& image, const Reference& reference) {
    Errors e;
    const std::vector<float>& truth = reference.image.rgb;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const double d = image.rgb[i] - truth[i];
        e.linear += d * d;
        e.display +=
            std::pow(std::clamp(image.rgb[i], 0.0f, 1.0f) - std::clamp(truth[i], 0.0f, 1.0f), 2);
        if (!reference.nearLight[i / 3]) e.awayFromLights += d * d;
    }
    const double n = double(truth.size());
    return {std::sqrt(e.linear / n), std::sqrt(e.display / n), std::sqrt(e.awayFromLights / n)};
}

// The reference: qmc + importance at the reference's paths, with another seed than the
// renders it judges (qmc sequences of one seed share their first points).
Reference referenceOf(const render::RenderScene& built, const SceneDesc& scene,
                      const ConvergeBenchOptions& o) {
    SceneDesc desc = scene;
    desc.render.samples = o.referenceSamples;
    desc.render.seed = scene.render.seed + 1000;
    render::RenderStats stats;
    ImagePasses passes;
    Reference r;
    r.image = render::renderImage(built, desc, stats, {}, &passes);
    r.nearLight = nearLights(passes.emission);
    r.seconds = stats.seconds;
    return r;
}

// Every configuration at every path count against the reference, for one scene.
void convergeScene(const std::string& name, SceneDesc scene, const std::vector<PointCloud>& clouds,
                   const ConvergeBenchOptions& o, std::vector<Result>& results) {
    render::BuildReport report;
    const render::RenderScene built = render::buildRenderScene(scene, clouds, report);
    const Reference reference = referenceOf(built, scene, o);
    render::RenderStats stats;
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
            const Errors e = errorsOf(image, reference);
            char note[240];
            std::snprintf(note, sizeof note,
                          "rms error %.5f, display %.5f, away from lights %.5f; %.1f "
                          "paths/pixel of %d; reference %d paths (%.1f s)",
                          e.linear, e.display, e.awayFromLights, mean, samples, o.referenceSamples,
                          reference.seconds);
            results.push_back({"render", name + "_" + c.name + "_" + std::to_string(samples),
                               stats.seconds, "", 0.0, note});
        }
}

}  // namespace

std::vector<Result> runConvergeBench(const ConvergeBenchOptions& o) {
    std::vector<PointCloud> clouds;
    SceneDesc room = demoRoom(o.scenes, o.data, clouds);
    room.render.width = room.render.height = o.size;
    room.render.threads = o.threads;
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

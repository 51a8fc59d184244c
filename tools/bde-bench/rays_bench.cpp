// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "rays_bench.h"

#include <omp.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>

#include "bde/core/error.h"
#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_tree.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "bench_clouds.h"
#include "bench_scenes.h"
#include "embree_discs.h"

namespace bde::bench {

namespace {

struct RaySet {
    std::string name;
    std::vector<Ray> rays;
    std::vector<std::uint32_t> from;  // the surfel a bounce ray leaves (UINT32_MAX: none)
};

constexpr float kTNear = 1e-4f;  // offset for bounce rays, for every tracer alike

// Pinhole camera rays over the surface, seen from above at 45 degrees.
RaySet primaryRays(std::size_t count) {
    RaySet s{"primary", {}, {}};
    const std::size_t side = static_cast<std::size_t>(std::sqrt(double(count)));
    const Eigen::Vector3f eye(0, -2.2f, 2.2f), target(0, 0, 0);
    const Eigen::Vector3f w = (target - eye).normalized();
    const Eigen::Vector3f u = w.cross(Eigen::Vector3f::UnitZ()).normalized(), v = u.cross(w);
    const float half = std::tan(0.5f * 50.0f * float(M_PI) / 180.0f);
    for (std::size_t y = 0; y < side; ++y)
        for (std::size_t x = 0; x < side; ++x) {
            const float px = (2 * (x + 0.5f) / side - 1) * half,
                        py = (1 - 2 * (y + 0.5f) / side) * half;
            s.rays.push_back({eye, (w + px * u + py * v).normalized()});
            s.from.push_back(UINT32_MAX);
        }
    return s;
}

// Diffuse bounces: from random surfel centres, cosine-distributed about the normal (on
// the side facing up, as a path leaving the lit face would).
RaySet bounceRays(const PointCloud& cloud, std::size_t count) {
    RaySet s{"bounce", {}, {}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t k = static_cast<std::uint32_t>(rng() % cloud.size());
        Eigen::Vector3f n = Eigen::Map<const Eigen::Vector3f>(&cloud.normals[3 * k]);
        if (n.z() < 0) n = -n;
        const float r1 = u(rng), r2 = u(rng), phi = 2 * float(M_PI) * r1, sr = std::sqrt(r2);
        const Eigen::Vector3f b1 = n.unitOrthogonal(), b2 = n.cross(b1);
        const Eigen::Vector3f d =
            (sr * std::cos(phi)) * b1 + (sr * std::sin(phi)) * b2 + std::sqrt(1 - r2) * n;
        s.rays.push_back({cloud.position(k), d.normalized()});
        s.from.push_back(k);
    }
    return s;
}

// A tracer: traces rays [0, count) of a set with `threads` threads, writing the hit's t
// (infinity for none) or, for any-hit, 1 or 0.
struct Tracer {
    std::string name;
    std::function<void(const RaySet&, std::size_t count, bool any, int threads,
                       std::vector<float>&)>
        trace;
    std::size_t maxRays = SIZE_MAX;  // brute force traces a sample only
};

constexpr float kMiss = std::numeric_limits<float>::infinity();

// Share of rays on which two tracers agree: the same miss, or hits at the same distance
// to 1e-5 relative. Overlapping discs are often hit at t that differ only in the last
// bits, where each tracer's arithmetic picks its own "closest" surfel; comparing t says
// whether they see the same surface.
double agreement(const std::vector<float>& a, const std::vector<float>& b, std::size_t n) {
    std::size_t same = 0;
    for (std::size_t i = 0; i < n; ++i)
        same += a[i] == b[i] || std::abs(a[i] - b[i]) <= 1e-5f * std::max(1.0f, std::abs(a[i]));
    return n ? 100.0 * double(same) / double(n) : 100.0;
}

}  // namespace

namespace {

// One scene of the bench: the wavy height field of disc surfels (radius twice the mean
// spacing), made into surfels and a tree by buildRenderScene as bde-render makes them,
// and the scene description its Monte Carlo paths render (comparePaths).
struct DiscScene {
    PointCloud cloud;
    SceneDesc desc;
    render::RenderScene scene;
    const SurfelView& view() const { return scene.view(); }
    double buildSeconds = 0;   // the BVH's, as bde-render builds it
    double kdTreeSeconds = 0;  // scene.tree()'s, built beside it
};

// Builds the k-d tree of a scene made with its default accelerator (the BVH), with the
// scene's leaf size, so that both can trace it.
double addKdTree(render::RenderScene& scene, const SceneDesc& desc) {
    const auto start = Clock::now();
    const auto traced = scene.accelerator();
    scene.useAccelerator(RenderSettings::Accelerator::KdTree,
                         static_cast<std::uint32_t>(desc.render.kdNodes));
    const double seconds = secondsSince(start);
    scene.useAccelerator(traced);
    return seconds;
}

DiscScene discScene(std::size_t size, std::size_t rays) {
    DiscScene d;
    d.cloud = wavySurface(size);
    SceneDesc& desc = d.desc;
    desc.camera.position = {0, -2.2f, 2.2f};
    desc.camera.angleY = 50;
    desc.camera.up = Eigen::Vector3f::UnitZ();
    desc.render.samples = 4;  // one camera ray per path, `rays` paths in all
    const int side = std::max(16, int(std::sqrt(double(rays) / desc.render.samples)));
    desc.render.width = desc.render.height = side;
    desc.render.illumination = RenderSettings::Illumination::MonteCarlo;
    desc.render.maxDepth = 3;
    desc.render.surfelRadius = 2.0f / std::sqrt(float(size));
    desc.lights.push_back({{0.5f, 0.5f, 2.0f}, Eigen::Vector3f::Constant(4)});
    desc.objects.resize(1);
    render::BuildReport report;
    d.scene = render::buildRenderScene(desc, {d.cloud}, report);
    d.buildSeconds = report.treeSeconds;
    d.kdTreeSeconds = addKdTree(d.scene, desc);
    return d;
}

// One of BDE's trees (kdtree::SurfelTree or SurfelBvh) as a tracer.
template <typename Accel>
Tracer accelTracer(const std::string& name, const Accel& accel) {
    return {
        name,
        [&accel](const RaySet& s, std::size_t n, bool any, int threads, std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
            for (std::size_t i = 0; i < n; ++i) {
                const float tMin = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                if (any) {
                    out[i] = kdtree::anyHit(accel, s.rays[i], tMin, 1e30f, s.from[i]) ? 1.0f : 0.0f;
                } else {
                    auto h = kdtree::closestHit(accel, s.rays[i], tMin, 1e30f, s.from[i]);
                    out[i] = h ? h->t : kMiss;
                }
            }
        }};
}

Tracer bruteTracer(const DiscScene& d) {
    return {"brute",
            [&d](const RaySet& s, std::size_t n, bool any, int threads, std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
                for (std::size_t i = 0; i < n; ++i) {
                    const float tMin = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                    auto h =
                        kdtree::closestHitBruteForce(d.view(), s.rays[i], tMin, 1e30f, s.from[i]);
                    out[i] = any ? float(h.has_value()) : (h ? h->t : kMiss);
                }
            },
            4096};
}

#ifdef BDE_HAVE_EMBREE
Tracer embreeTracer(const EmbreeDiscs& embree) {
    return {"embree", [&embree](const RaySet& s, std::size_t n, bool any, int threads,
                                std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
                for (std::size_t i = 0; i < n; ++i) {
                    // The same tMin as BDE's; no filter (the offset keeps the origin out).
                    const float tMin = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                    if (any) {
                        out[i] = embree.occluded(s.rays[i], tMin, 1e30f, UINT32_MAX) ? 1.0f : 0.0f;
                    } else {
                        auto h = embree.closest(s.rays[i], tMin, 1e30f, UINT32_MAX);
                        out[i] = h ? h->t : kMiss;
                    }
                }
            }};
}
#endif

// Every tracer on one ray set (closest or any hit), interleaved over the repetitions;
// one result per peer against each of ours.
void compareOnRaySet(const std::vector<Tracer>& tracers, const RaySet& set, bool any, int threads,
                     int repeat, const std::string& label, std::vector<Result>& results) {
    std::map<std::string, std::vector<double>> times;
    std::map<std::string, std::vector<float>> answers;
    for (int r = 0; r < repeat; ++r)
        for (const Tracer& t : tracers) {
            const std::size_t n = std::min(t.maxRays, set.rays.size());
            auto& out = answers[t.name];
            out.assign(set.rays.size(), 0);
            const auto start = Clock::now();
            t.trace(set, n, any, threads, out);
            // Seconds for the whole set (brute force: extrapolated).
            times[t.name].push_back(secondsSince(start) * double(set.rays.size()) / double(n));
        }
    // Each of ours (the BVH, "bde", and the k-d tree, "bde_kdtree") against each peer.
    for (const Tracer& us : tracers) {
        if (us.name.rfind("bde", 0) != 0) continue;
        const double ours = median(times[us.name]);
        for (const Tracer& t : tracers) {
            if (t.name.rfind("bde", 0) == 0) continue;
            const std::size_t n = std::min(t.maxRays, set.rays.size());
            char note[200];
            std::snprintf(note, sizeof note,
                          "ours %.2f Mrays/s, %s %.2f; same surface %.2f%% of %zu rays",
                          set.rays.size() / ours / 1e6, t.name.c_str(),
                          set.rays.size() / median(times[t.name]) / 1e6,
                          agreement(answers[us.name], answers[t.name], n), n);
            results.push_back({"rays", label + (us.name == "bde" ? "" : "_kdtree"), ours, t.name,
                               median(times[t.name]), note});
        }
    }
}

#ifdef BDE_HAVE_EMBREE
// The renderer's own Monte Carlo paths (camera rays, a shadow ray per light and vertex,
// emitter sampling where the scene asks for it, bounces to its depth) over the scene,
// traced once by BDE's tree and once by Embree through render::RayQueries: the same
// integrator, so the two cannot drift apart.
void comparePathsOnce(const std::string& label, const SceneDesc& sceneDesc,
                      const render::RenderScene& scene, const EmbreeDiscs& embree, int threads,
                      int repeat, std::vector<Result>& results) {
    SceneDesc desc = sceneDesc;
    desc.render.threads = threads;
    std::vector<double> tOurs, tEmbree;
    render::RenderStats ours, theirs;
    Image a, b;
    for (int r = 0; r < repeat; ++r) {
        a = render::renderImage(scene, desc, ours);
        tOurs.push_back(ours.seconds);
        b = render::renderImage(scene, desc, embree, theirs);
        tEmbree.push_back(theirs.seconds);
    }
    double difference = 0, total = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        difference += std::abs(a.rgb[i] - b.rgb[i]), total += a.rgb[i];
    char note[220];
    std::snprintf(note, sizeof note,
                  "the renderer's paths: ours %.2f Mrays/s, embree %.2f; %zu vs %zu rays, images "
                  "differ by %.3f%%",
                  ours.rays() / median(tOurs) / 1e6, theirs.rays() / median(tEmbree) / 1e6,
                  ours.rays(), theirs.rays(), total > 0 ? 100 * difference / total : 0.0);
    results.push_back({"rays", label + "_paths_t" + std::to_string(threads), median(tOurs),
                       "embree", median(tEmbree), note});
}

// comparePathsOnce through the BVH (the renderer's default) and the k-d tree (built
// beside it by addKdTree).
void comparePaths(const std::string& label, const SceneDesc& sceneDesc, render::RenderScene& scene,
                  const EmbreeDiscs& embree, int threads, int repeat,
                  std::vector<Result>& results) {
    using Accelerator = RenderSettings::Accelerator;
    for (Accelerator accelerator : {Accelerator::Bvh, Accelerator::KdTree}) {
        scene.useAccelerator(accelerator);  // both built already
        comparePathsOnce(label + (accelerator == Accelerator::KdTree ? "_kdtree" : ""), sceneDesc,
                         scene, embree, threads, repeat, results);
    }
    scene.useAccelerator(Accelerator::Bvh);
}

// A closed scene (bench_scenes.h) made as bde-render makes it, at an image size that
// gives about `paths` paths, its paths compared at each thread count, and both builds.
void closedSceneCases(const std::string& label, SceneDesc desc, std::vector<PointCloud> clouds,
                      const RaysBenchOptions& o, std::vector<Result>& results) {
    // Plain path tracing: one camera ray per path, no filter over the image.
    desc.render.antialias = desc.render.denoise = desc.render.blend = false;
    desc.render.adaptive = false;
    desc.render.samples = 4;
    desc.render.width = desc.render.height =
        std::max(16, int(std::sqrt(double(o.rays) / desc.render.samples)));
    render::BuildReport report;
    render::RenderScene scene = render::buildRenderScene(desc, clouds, report);
    const double kdTreeSeconds = addKdTree(scene, desc);
    const EmbreeDiscs embree(scene.view());
    for (int threads : o.threads)
        comparePaths(label, desc, scene, embree, threads, o.repeat, results);
    char note[160];
    std::snprintf(note, sizeof note, "%zu disc surfels, build time (both on all threads)",
                  scene.view().count);
    results.push_back(
        {"rays", label + "_build", report.treeSeconds, "embree", embree.buildSeconds(), note});
    results.push_back(
        {"rays", label + "_build_kdtree", kdTreeSeconds, "embree", embree.buildSeconds(), note});
}
#endif

}  // namespace

std::vector<Result> runRaysBench(const RaysBenchOptions& o) {
    std::vector<Result> results;
    for (std::size_t size : o.sizes) {
        DiscScene d = discScene(size, o.rays);
        std::vector<Tracer> tracers{accelTracer("bde", d.scene.bvh()),
                                    accelTracer("bde_kdtree", d.scene.tree())};
        if (size <= 50000) tracers.push_back(bruteTracer(d));
#ifdef BDE_HAVE_EMBREE
        const EmbreeDiscs embree(d.view());
        tracers.push_back(embreeTracer(embree));
#endif
        const RaySet sets[2] = {primaryRays(o.rays), bounceRays(d.cloud, o.rays)};
        for (const RaySet& set : sets)
            for (bool any : {false, true})
                for (int threads : o.threads)
                    compareOnRaySet(tracers, set, any, threads, o.repeat,
                                    std::to_string(size) + "_" + set.name +
                                        (any ? "_anyhit" : "_closest") + "_t" +
                                        std::to_string(threads),
                                    results);
#ifdef BDE_HAVE_EMBREE
        if (size >= 500000)
            for (int threads : o.threads)
                comparePaths(std::to_string(size), d.desc, d.scene, embree, threads, o.repeat,
                             results);
        char note[160];
        std::snprintf(note, sizeof note, "%zu disc surfels, build time (both on all threads)",
                      size);
        results.push_back({"rays", std::to_string(size) + "_build", d.buildSeconds, "embree",
                           embree.buildSeconds(), note});
        results.push_back({"rays", std::to_string(size) + "_build_kdtree", d.kdTreeSeconds,
                           "embree", embree.buildSeconds(), note});
#endif
    }
#ifdef BDE_HAVE_EMBREE
    // Closed scenes: every path bounces to its last vertex.
    if (o.closed) {
        std::vector<PointCloud> clouds;
        SceneDesc room = demoRoom(o.scenes, o.data, clouds);
        closedSceneCases("cornell", room, std::move(clouds), o, results);
        for (std::size_t size : o.sizes) {
            clouds.clear();
            SceneDesc sphere = closedSphere(size, clouds);
            closedSceneCases("sphere_" + std::to_string(size), sphere, std::move(clouds), o,
                             results);
            clouds.clear();
            SceneDesc box = closedRoom(size, clouds);
            closedSceneCases("room_" + std::to_string(size), box, std::move(clouds), o, results);
        }
    }
#endif
    return results;
}

}  // namespace bde::bench

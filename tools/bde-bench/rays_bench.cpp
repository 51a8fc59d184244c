// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "rays_bench.h"

#include <omp.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>

#ifdef BDE_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include "bde/core/error.h"
#include "bde/kdtree/surfel_tree.h"

#include "bench_clouds.h"

namespace bde::bench {

namespace {

using kdtree::Ray;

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
        Eigen::Vector3f t =
            std::abs(n.x()) > 0.5f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
        const Eigen::Vector3f b1 = n.cross(t).normalized(), b2 = n.cross(b1);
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

// The rays of a Monte Carlo render, traced by any tracer: camera rays, then at every
// vertex a shadow ray to a point light and a cosine bounce (per-path PCG stream), to
// depth 3. `closest(ray, tMin, from)` returns the surfel hit (UINT32_MAX for none) and
// its t; `occluded(ray, tMin, tMax, from)` the any-hit answer. Returns the rays traced.
template <typename Closest, typename Occluded>
std::size_t tracePaths(const PointCloud& cloud, const RaySet& camera, int threads, Closest closest,
                       Occluded occluded) {
    const Eigen::Vector3f light(0.5f, 0.5f, 2.0f);
    std::size_t rays = 0;
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads) reduction(+ : rays)
    for (std::size_t i = 0; i < camera.rays.size(); ++i) {
        std::mt19937 rng(static_cast<unsigned>(i));
        std::uniform_real_distribution<float> u(0, 1);
        Ray ray = camera.rays[i];
        std::uint32_t from = UINT32_MAX;
        for (int depth = 0; depth <= 3; ++depth) {
            float t;
            ++rays;
            const std::uint32_t hit = closest(ray, from == UINT32_MAX ? 0.0f : kTNear, from, t);
            if (hit == UINT32_MAX) break;
            const Eigen::Vector3f p = ray.origin + t * ray.direction;
            Eigen::Vector3f n =
                Eigen::Map<const Eigen::Vector3f>(&cloud.normals[3 * std::size_t(hit)]);
            if (n.dot(ray.direction) > 0) n = -n;
            ++rays;
            occluded(Ray{p, light - p}, kTNear, 1.0f, hit);
            const float r1 = u(rng), r2 = u(rng), phi = 2 * float(M_PI) * r1, sr = std::sqrt(r2);
            const Eigen::Vector3f a =
                std::abs(n.x()) > 0.5f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
            const Eigen::Vector3f b1 = n.cross(a).normalized(), b2 = n.cross(b1);
            ray = Ray{
                p, (sr * std::cos(phi)) * b1 + (sr * std::sin(phi)) * b2 + std::sqrt(1 - r2) * n};
            from = hit;
        }
    }
    return rays;
}

}  // namespace

std::vector<Result> runRaysBench(const RaysBenchOptions& o) {
    std::vector<Result> results;
    for (std::size_t size : o.sizes) {
        // ---- the scene: a wavy height field of disc surfels, radius twice the mean spacing
        PointCloud cloud = wavySurface(size);
        const float radius = 2.0f / std::sqrt(float(size));
        kdtree::SurfelView view{
            cloud.positions.data(),   cloud.normals.data(), nullptr, radius, size,
            kdtree::SurfelShape::Disc};
        auto t0 = bde::Clock::now();
        kdtree::SurfelTree tree = kdtree::buildSurfelTree(view, {});
        const double ourBuild = secondsSince(t0);

        std::vector<Tracer> tracers;
        tracers.push_back(
            {"bde",
             [&](const RaySet& s, std::size_t n, bool any, int threads, std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
                 for (std::size_t i = 0; i < n; ++i) {
                     const float tMin = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                     if (any) {
                         out[i] =
                             kdtree::anyHit(tree, s.rays[i], tMin, 1e30f, s.from[i]) ? 1.0f : 0.0f;
                     } else {
                         auto h = kdtree::closestHit(tree, s.rays[i], tMin, 1e30f, s.from[i]);
                         out[i] = h ? h->t : kMiss;
                     }
                 }
             }});
        if (size <= 50000)
            tracers.push_back({"brute",
                               [&](const RaySet& s, std::size_t n, bool any, int threads,
                                   std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
                                   for (std::size_t i = 0; i < n; ++i) {
                                       const float tMin = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                                       auto h = kdtree::closestHitBruteForce(view, s.rays[i], tMin,
                                                                             1e30f, s.from[i]);
                                       out[i] = any ? float(h.has_value()) : (h ? h->t : kMiss);
                                   }
                               },
                               4096});
        double embreeBuild = 0;
#ifdef BDE_HAVE_EMBREE
        RTCDevice device = rtcNewDevice(nullptr);
        RTCScene scene = rtcNewScene(device);
        t0 = bde::Clock::now();
        {
            RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT);
            auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                                  RTC_FORMAT_FLOAT4, 16, size));
            auto* nrm = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_NORMAL, 0,
                                                                    RTC_FORMAT_FLOAT3, 12, size));
            for (std::size_t i = 0; i < size; ++i) {
                for (int a = 0; a < 3; ++a) v[4 * i + a] = cloud.positions[3 * i + a];
                v[4 * i + 3] = radius;
                for (int a = 0; a < 3; ++a) nrm[3 * i + a] = cloud.normals[3 * i + a];
            }
            rtcCommitGeometry(geom);
            rtcAttachGeometry(scene, geom);
            rtcReleaseGeometry(geom);
            rtcCommitScene(scene);
        }
        embreeBuild = secondsSince(t0);
        tracers.push_back(
            {"embree",
             [&](const RaySet& s, std::size_t n, bool any, int threads, std::vector<float>& out) {
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
                 for (std::size_t i = 0; i < n; ++i) {
                     RTCIntersectContext ctx;
                     rtcInitIntersectContext(&ctx);
                     RTCRayHit rh;
                     const Ray& r = s.rays[i];
                     rh.ray.org_x = r.origin.x(), rh.ray.org_y = r.origin.y(),
                     rh.ray.org_z = r.origin.z();
                     rh.ray.dir_x = r.direction.x(), rh.ray.dir_y = r.direction.y(),
                     rh.ray.dir_z = r.direction.z();
                     rh.ray.tnear = s.from[i] == UINT32_MAX ? 0.0f : kTNear;
                     rh.ray.tfar = 1e30f;
                     rh.ray.mask = 0xffffffffu;
                     rh.ray.flags = 0;
                     rh.ray.time = 0;
                     if (any) {
                         rtcOccluded1(scene, &ctx, &rh.ray);
                         out[i] = rh.ray.tfar < 0 ? 1.0f : 0.0f;
                     } else {
                         rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                         rtcIntersect1(scene, &ctx, &rh);
                         out[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kMiss : rh.ray.tfar;
                     }
                 }
             }});
#endif
        const RaySet sets[2] = {primaryRays(o.rays), bounceRays(cloud, o.rays)};
        for (const RaySet& set : sets)
            for (bool any : {false, true})
                for (int threads : o.threads) {
                    std::map<std::string, std::vector<double>> times;
                    std::map<std::string, std::vector<float>> answers;
                    for (int r = 0; r < o.repeat; ++r)
                        for (const Tracer& t : tracers) {
                            const std::size_t n = std::min(t.maxRays, set.rays.size());
                            auto& out = answers[t.name];
                            out.assign(set.rays.size(), 0);
                            auto start = bde::Clock::now();
                            t.trace(set, n, any, threads, out);
                            // Seconds for the whole set (brute force: extrapolated).
                            times[t.name].push_back(secondsSince(start) * double(set.rays.size()) /
                                                    double(n));
                        }
                    const double ours = median(times["bde"]);
                    const std::string label = std::to_string(size) + "_" + set.name +
                                              (any ? "_anyhit" : "_closest") + "_t" +
                                              std::to_string(threads);
                    for (const Tracer& t : tracers) {
                        if (t.name == "bde") continue;
                        const std::size_t n = std::min(t.maxRays, set.rays.size());
                        char note[200];
                        std::snprintf(note, sizeof note,
                                      "ours %.2f Mrays/s, %s %.2f; same surface %.2f%% of %zu rays",
                                      set.rays.size() / ours / 1e6, t.name.c_str(),
                                      set.rays.size() / median(times[t.name]) / 1e6,
                                      agreement(answers["bde"], answers[t.name], n), n);
                        results.push_back(
                            {"rays", label, ours, t.name, median(times[t.name]), note});
                    }
                }
#ifdef BDE_HAVE_EMBREE
        // ---- the rays of a Monte Carlo render, traced by both
        if (size >= 500000)
            for (int threads : o.threads) {
                std::vector<double> tOurs, tEmbree;
                std::size_t raysOurs = 0, raysEmbree = 0;
                for (int r = 0; r < o.repeat; ++r) {
                    auto start = bde::Clock::now();
                    raysOurs = tracePaths(
                        cloud, sets[0], threads,
                        [&](const Ray& ray, float tMin, std::uint32_t from, float& t) {
                            auto h = kdtree::closestHit(tree, ray, tMin, 1e30f, from);
                            if (!h) return UINT32_MAX;
                            t = h->t;
                            return h->surfel;
                        },
                        [&](const Ray& ray, float tMin, float tMax, std::uint32_t from) {
                            return kdtree::anyHit(tree, ray, tMin, tMax, from);
                        });
                    tOurs.push_back(secondsSince(start));
                    start = bde::Clock::now();
                    raysEmbree = tracePaths(
                        cloud, sets[0], threads,
                        [&](const Ray& ray, float tMin, std::uint32_t, float& t) {
                            RTCIntersectContext ctx;
                            rtcInitIntersectContext(&ctx);
                            RTCRayHit rh;
                            rh.ray.org_x = ray.origin.x(), rh.ray.org_y = ray.origin.y(),
                            rh.ray.org_z = ray.origin.z();
                            rh.ray.dir_x = ray.direction.x(), rh.ray.dir_y = ray.direction.y(),
                            rh.ray.dir_z = ray.direction.z();
                            rh.ray.tnear = tMin, rh.ray.tfar = 1e30f, rh.ray.mask = 0xffffffffu,
                            rh.ray.flags = 0, rh.ray.time = 0;
                            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                            rtcIntersect1(scene, &ctx, &rh);
                            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return UINT32_MAX;
                            t = rh.ray.tfar;
                            return rh.hit.primID;
                        },
                        [&](const Ray& ray, float tMin, float tMax, std::uint32_t) {
                            RTCIntersectContext ctx;
                            rtcInitIntersectContext(&ctx);
                            RTCRay rr;
                            rr.org_x = ray.origin.x(), rr.org_y = ray.origin.y(),
                            rr.org_z = ray.origin.z();
                            rr.dir_x = ray.direction.x(), rr.dir_y = ray.direction.y(),
                            rr.dir_z = ray.direction.z();
                            rr.tnear = tMin, rr.tfar = tMax, rr.mask = 0xffffffffu, rr.flags = 0,
                            rr.time = 0;
                            rtcOccluded1(scene, &ctx, &rr);
                            return rr.tfar < 0;
                        });
                    tEmbree.push_back(secondsSince(start));
                }
                const double ours = median(tOurs),
                             theirs = median(tEmbree) * double(raysOurs) / double(raysEmbree);
                char pnote[200];
                std::snprintf(pnote, sizeof pnote,
                              "Monte Carlo paths (camera, shadow, 3 bounces): ours %.2f Mrays/s, "
                              "embree %.2f; %zu vs %zu rays",
                              raysOurs / ours / 1e6, raysEmbree / median(tEmbree) / 1e6, raysOurs,
                              raysEmbree);
                results.push_back({"rays",
                                   std::to_string(size) + "_paths_t" + std::to_string(threads),
                                   ours, "embree", theirs, pnote});
            }
#endif
        char note[160];
        std::snprintf(note, sizeof note, "%zu disc surfels, build time (both on all threads)",
                      size);
#ifdef BDE_HAVE_EMBREE
        results.push_back(
            {"rays", std::to_string(size) + "_build", ourBuild, "embree", embreeBuild, note});
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
#else
        (void)embreeBuild;
        (void)ourBuild;
#endif
    }
    return results;
}

}  // namespace bde::bench

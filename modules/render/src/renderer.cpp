// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The integrators. Light transport follows docs/scene-xml.md: two-sided surfels shaded
// with the normal turned towards the ray; BRDF f = kd / pi + ks (m + 8) / (8 pi)
// max(0, n.h)^m; a point light adds f I cos / d^2 when unoccluded. Path tracing samples
// bounces cosine-weighted about the normal (the thesis's hemisphere mapping with m = 1),
// so the throughput update is f cos / pdf = pi f; point lights are reached by
// next-event estimation at every vertex, emission and the environment by the bounces.
#include "bde/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "bde/core/error.h"
#include "bde/core/threads.h"
#include "bde/core/timing.h"
#include "bde/render/camera.h"
#include "bde/render/denoise.h"

#include "adaptive.h"
#include "sampler.h"
#include "shading.h"

namespace bde::render {

namespace {

using detail::Surface;
using detail::Vec;
using kdtree::Hit;
using kdtree::Ray;

constexpr int kTile = 16;
// Two surfels are "nearly parallel", parts of one sheet of surface, when their normals'
// |cos| exceeds this (60 degrees): the two faces of a thin object (|cos| near 1, but
// facing apart) are told apart by the sign, a crease by the angle.
constexpr float kNearlyParallel = 0.5f;
// How far (in radii of the surfel a ray leaves) another surfel still counts as its
// overlapping neighbour on the same surface: discs whose centres are closer than 2 r overlap.
constexpr float kNeighbourReach = 2.0f;
// A shadow ray to a point light stops this fraction short of it (the light is a point; a
// surfel through it must not shadow the light from itself).
constexpr float kShortOfLight = 1e-5f;

struct Counters {
    std::size_t camera = 0, shadow = 0, bounce = 0;
};

// Ray queries through the scene's tree, or by brute force when kd_accel is off (one
// predictable branch per ray, not a virtual call). Every function
// below that traces is a template over its tracer, so that renderImage with RayQueries
// (bde-bench's Embree) runs the very same paths.
struct TreeTracer {
    const RenderScene& s;

    std::optional<Hit> closest(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        switch (s.tracing) {
            case RenderScene::Tracing::Bvh:
                return kdtree::closestHit(s.bvh, r, tMin, tMax, ignore);
            case RenderScene::Tracing::KdTree:
                return kdtree::closestHit(s.tree, r, tMin, tMax, ignore);
            default:
                return kdtree::closestHitBruteForce(s.view, r, tMin, tMax, ignore);
        }
    }
    bool occluded(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        switch (s.tracing) {
            case RenderScene::Tracing::Bvh:
                return kdtree::anyHit(s.bvh, r, tMin, tMax, ignore);
            case RenderScene::Tracing::KdTree:
                return kdtree::anyHit(s.tree, r, tMin, tMax, ignore);
            default:
                return kdtree::closestHitBruteForce(s.view, r, tMin, tMax, ignore).has_value();
        }
    }
};

// Where a secondary ray starts: on surfel `surfel` (normal n facing the side the ray
// leaves into, radius r). Overlapping discs of one surface cross each other's planes, so
// a ray leaving one of them can meet a neighbour from behind just above the origin and
// be trapped under the surface, or shadow itself. Such a hit is closer than 2 r, on a
// surfel nearly parallel to the origin's (|cos| > 0.5), and reaches it from the side
// opposite to n (the neighbour's normal, turned to agree with n, points along the ray).
// It is stepped over. Hits on a neighbour's front stay: on a concave surface a ray
// leaving at a grazing angle rightly meets the surface again close by.
struct Origin {
    std::uint32_t surfel;
    Vec n;
    float radius;
};

bool isNeighbour(const RenderScene& s, const Origin& o, const Ray& ray, const Hit& h) {
    if (h.t * ray.direction.norm() >= kNeighbourReach * o.radius) return false;
    const Vec nh = s.view.shape == kdtree::SurfelShape::Disc
                       ? Vec(Eigen::Map<const Vec>(&s.normals[3 * std::size_t(h.surfel)]))
                       : (ray.origin + h.t * ray.direction -
                          Eigen::Map<const Vec>(&s.positions[3 * std::size_t(h.surfel)]))
                             .normalized();
    const float alignment = nh.dot(o.n);
    return std::abs(alignment) > kNearlyParallel && alignment * nh.dot(ray.direction) > 0;
}

constexpr int kMaxNeighbourSteps = 8;

template <class Tracer>
std::optional<Hit> closestFrom(const RenderScene& s, const Tracer& tracer, const Origin& o,
                               const Ray& ray, float tMin, float tMax) {
    std::uint32_t ignore = o.surfel;
    for (int step = 0; step < kMaxNeighbourSteps; ++step) {
        auto hit = tracer.closest(ray, tMin, tMax, ignore);
        if (!hit || !isNeighbour(s, o, ray, *hit)) return hit;
        tMin = hit->t;
        ignore = hit->surfel;
    }
    return tracer.closest(ray, tMin, tMax, ignore);
}

template <class Tracer>
bool occludedFrom(const RenderScene& s, const Tracer& tracer, const Origin& o, const Ray& ray,
                  float tMin, float tMax) {
    if (!tracer.occluded(ray, tMin, tMax, o.surfel)) return false;  // the common case: one query
    return closestFrom(s, tracer, o, ray, tMin, tMax).has_value();
}

Surface surfaceAt(const RenderScene& s, const Ray& ray, const Hit& hit) {
    Surface f;
    f.surfel = hit.surfel;
    f.p = ray.origin + hit.t * ray.direction;
    const std::size_t i = hit.surfel;
    if (s.view.shape == kdtree::SurfelShape::Disc) {
        f.n = Eigen::Map<const Vec>(&s.normals[3 * i]);
    } else {
        f.n = (f.p - Eigen::Map<const Vec>(&s.positions[3 * i])).normalized();
    }
    if (f.n.dot(ray.direction) > 0) f.n = -f.n;  // two-sided
    f.material = &s.materials[s.material[i]];
    f.albedo = Eigen::Map<const Vec>(&s.albedo[3 * i]);
    f.radius = s.radii[i];
    return f;
}

// The thesis's blend of overlapping surfels (section 8.5): every disc the ray meets within
// one radius behind the closest hit, and nearly parallel to it (|cos| > 0.5, so the two
// faces of a thin object stay apart), contributes its normal and albedo with the weight
// w = 1 - d / r, d being the distance of its hit point from its centre. The shading
// normal then varies smoothly across the seams instead of jumping from disc to disc.
constexpr int kMaxBlended = 8;

template <class Tracer>
void blendSurface(const RenderScene& s, const Tracer& tracer, const Ray& ray, const Hit& first,
                  Surface& f) {
    auto weightOf = [&](std::uint32_t i, float t) {
        const Vec c = Eigen::Map<const Vec>(&s.positions[3 * std::size_t(i)]);
        const float d = (ray.origin + t * ray.direction - c).norm();
        return std::max(0.0f, 1.0f - d / s.radii[i]);
    };
    const Vec n0 = Eigen::Map<const Vec>(&s.normals[3 * std::size_t(first.surfel)]);
    float w = weightOf(first.surfel, first.t);
    Vec normal = w * n0;
    Vec albedo = w * f.albedo;
    float total = w;
    const float tEnd = first.t + f.radius / ray.direction.norm();
    float t = first.t;
    std::uint32_t last = first.surfel;
    for (int k = 0; k < kMaxBlended; ++k) {
        auto h = tracer.closest(ray, t, tEnd, last);
        if (!h) break;
        t = h->t;
        last = h->surfel;
        const Vec ni = Eigen::Map<const Vec>(&s.normals[3 * std::size_t(h->surfel)]);
        const float alignment = ni.dot(n0);
        if (std::abs(alignment) <= kNearlyParallel) continue;
        w = weightOf(h->surfel, h->t);
        normal += (alignment < 0 ? -w : w) * ni;
        albedo += w * Vec(Eigen::Map<const Vec>(&s.albedo[3 * std::size_t(h->surfel)]));
        total += w;
    }
    if (!(total > 0) || normal.squaredNorm() == 0) return;
    f.n = normal.normalized();
    if (f.n.dot(ray.direction) > 0) f.n = -f.n;
    f.albedo = albedo / total;
}

// The offset that keeps a ray from meeting the surfel it leaves through its neighbours.
float leaveEpsilon(const Surface& f) { return 1e-3f * f.radius; }

// Light from every point light at f, with shadow rays.
template <class Tracer>
Vec directLight(const RenderScene& s, const Tracer& tracer, const Surface& f, const Vec& wo,
                Counters& c) {
    Vec sum = Vec::Zero();
    for (const PointLight& light : s.lights) {
        const Vec toLight = light.position - f.p;
        const float d2 = toLight.squaredNorm();
        if (d2 == 0) continue;
        const float d = std::sqrt(d2);
        const Vec wi = toLight / d;
        const float cosine = f.n.dot(wi);
        if (cosine <= 0) continue;
        ++c.shadow;
        // t runs over [0, 1] from the point to the light along toLight.
        if (occludedFrom(s, tracer, Origin{f.surfel, f.n, f.radius}, Ray{f.p, toLight},
                         leaveEpsilon(f) / d, 1.0f - kShortOfLight))
            continue;
        sum += brdf(f, wo, wi).cwiseProduct(light.intensity) * (cosine / d2);
    }
    return sum;
}

// How many emissive discs contain y, a point on emitter e's disc (so at least 1): discs
// whose plane passes within half a radius of y and whose rim encloses it. Drawing from
// each disc and counting 1 / cover sums every point of the discs' union once, so that
// overlapping surfels give the emitting surface's light, not a multiple of it. Only
// discs that overlap e's can contain y: the list the scene keeps for e.
int emitterCover(const RenderScene& s, std::size_t e, const Vec& y) {
    constexpr float kSameSurface = 0.5f;  // plane distance / radius still on the disc
    int cover = 0;
    for (std::uint32_t q = s.emitterOverlapStart[e]; q < s.emitterOverlapStart[e + 1]; ++q) {
        const std::size_t k = s.emitters[s.emitterOverlaps[q]];
        const Vec v = y - Eigen::Map<const Vec>(&s.positions[3 * k]);
        const float along = Eigen::Map<const Vec>(&s.normals[3 * k]).dot(v), r = s.radii[k];
        cover += std::abs(along) <= kSameSurface * r && v.squaredNorm() - along * along <= r * r;
    }
    return std::max(cover, 1);
}

// The power heuristic (beta = 2) weight of a strategy of density `a` against one of
// density `b` that could have made the same sample (Veach 1997, section 9.2.4).
float powerHeuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    return a2 > 0 ? a2 / (a2 + b2) : 0.0f;
}

// The density (solid angle at x) with which emitter sampling draws the point y on
// emissive disc j, seen from x along the unit direction wi: P(j) cover(y) / (pi r^2)
// per area, times d^2 / cos_y. Zero where emitterLight never samples (y within its two
// radii), where bounce rays do not count the emitter either.
float emitterPdf(const RenderScene& s, const Vec& x, const Vec& y, const Vec& wi, std::uint32_t j) {
    const auto at = std::lower_bound(s.emitters.begin(), s.emitters.end(), j);
    if (at == s.emitters.end() || *at != j) return 0.0f;
    const std::size_t e = std::size_t(at - s.emitters.begin());
    const float probability = s.emitterCdf[e] - (e ? s.emitterCdf[e - 1] : 0.0f);
    const float d2 = (y - x).squaredNorm(), r = s.radii[j];
    if (!(d2 > kNeighbourReach * kNeighbourReach * r * r)) return 0.0f;
    const float cosY = std::abs(Eigen::Map<const Vec>(&s.normals[3 * std::size_t(j)]).dot(wi));
    if (!(cosY > 0)) return 0.0f;
    return probability * float(emitterCover(s, e, y)) / (detail::kPi * r * r) * d2 / cosY;
}

// Light from one emissive disc chosen in proportion to its power, at a point y chosen
// uniformly on it: f L_e cos_x cos_y / d^2 x pi r^2 / (probability x cover(y)), weighted
// against the bounce sampler by the power heuristic when `mis` (the bounce sampler then
// counts the emission it meets with the complementary weight). The shadow ray stops two
// radii short of the emitter, whose overlapping neighbours would otherwise hide it.
template <class Tracer>
Vec emitterLight(const RenderScene& s, const Tracer& tracer, const Surface& f, const Vec& wo,
                 bool mis, detail::PixelSampler& sampler, Counters& c) {
    const float u = sampler.next(), u1 = sampler.next(), u2 = sampler.next();
    const std::size_t e = std::min<std::size_t>(
        std::lower_bound(s.emitterCdf.begin(), s.emitterCdf.end(), u) - s.emitterCdf.begin(),
        s.emitters.size() - 1);
    const std::uint32_t j = s.emitters[e];
    if (j == f.surfel) return Vec::Zero();
    const float probability = s.emitterCdf[e] - (e ? s.emitterCdf[e - 1] : 0.0f);
    if (!(probability > 0)) return Vec::Zero();
    const Vec centre = Eigen::Map<const Vec>(&s.positions[3 * std::size_t(j)]);
    const Vec nj = Eigen::Map<const Vec>(&s.normals[3 * std::size_t(j)]);
    const float r = s.radii[j] * std::sqrt(u1), phi = 2 * detail::kPi * u2;
    const kdtree::TangentFrame frame = kdtree::tangentFrame(nj);
    const Vec y = centre + (r * std::cos(phi)) * frame.b1 + (r * std::sin(phi)) * frame.b2;
    const Vec toLight = y - f.p;
    const float d2 = toLight.squaredNorm(), d = std::sqrt(d2);
    if (!(d > kNeighbourReach * s.radii[j])) return Vec::Zero();
    const Vec wi = toLight / d;
    const float cosX = f.n.dot(wi), cosY = std::abs(nj.dot(wi));  // emitters are two-sided
    if (cosX <= 0 || cosY <= 0) return Vec::Zero();
    ++c.shadow;
    if (occludedFrom(s, tracer, Origin{f.surfel, f.n, f.radius}, Ray{f.p, toLight},
                     leaveEpsilon(f) / d, 1.0f - kNeighbourReach * s.radii[j] / d))
        return Vec::Zero();
    const float cover = float(emitterCover(s, e, y));
    const float area = detail::kPi * s.radii[j] * s.radii[j];
    float weight = 1.0f;
    if (mis) {
        const float pdf = probability * cover / area * d2 / cosY;
        weight = powerHeuristic(pdf, detail::bouncePdf(f, wo, wi));
    }
    const Vec emitted = s.materials[s.material[j]].emission;
    return brdf(f, wo, wi).cwiseProduct(emitted) *
           (weight * cosX * cosY / d2 * area / (probability * cover));
}

// What the first hits of a pixel's samples saw, summed: the passes' inputs.
struct FirstHits {
    Vec albedo = Vec::Zero(), normal = Vec::Zero(), emission = Vec::Zero();
    double distance = 0;
    int hits = 0;
    double variance = 0;  // of the pixel's mean luminance, set by the pixel's loop

    void add(const Surface& f, float distance_) {
        albedo += f.albedo;
        normal += f.n;
        emission += f.material->emission;
        distance += distance_;
        ++hits;
    }
};

// One bounce from a surface: the direction, the factor f cos / pdf the throughput takes,
// and the direction's density (for weighting the emission the bounce ray meets).
struct Bounce {
    Vec wi, weight;
    float pdf;
};

// Cosine sampling (f cos / pdf = pi f) for diffuse surfels and without importance; with
// it, the lobe mixture of shading.h for surfels with a specular lobe (one more sampler
// dimension, for the lobe choice, unless the surfel has no diffuse part).
Bounce sampleBounce(const Surface& f, const Vec& wo, bool importance,
                    detail::PixelSampler& sampler) {
    const float ps = importance ? detail::specularShare(f) : 0.0f;
    const bool phong = ps > 0 && (ps >= 1 || sampler.next() < ps);
    const float u1 = sampler.next(), u2 = sampler.next();
    if (ps == 0) {
        const Vec wi = detail::cosineDirection(f.n, u1, u2);
        return {wi, detail::kPi * brdf(f, wo, wi), std::max(0.0f, f.n.dot(wi)) * detail::kInvPi};
    }
    const Vec wi =
        phong ? detail::phongDirection(f, wo, u1, u2) : detail::cosineDirection(f.n, u1, u2);
    const float cosine = f.n.dot(wi), pdf = detail::bouncePdf(f, wo, wi);
    if (!(cosine > 0 && pdf > 0)) return {wi, Vec::Zero(), 0.0f};  // below the surface
    return {wi, brdf(f, wo, wi) * (cosine / pdf), pdf};
}

template <class Tracer>
struct Integrator {
    const RenderScene& s;
    const RenderSettings& rs;
    Tracer tracer;

    // The light arriving along a camera ray; without `withEmission` the first hit's own
    // emission is left out (the caller estimates it apart, by seenEmission).
    Vec radiance(const Ray& ray, float tMin, float tMax, detail::PixelSampler& sampler, Counters& c,
                 FirstHits& first, bool withEmission = true) const {
        ++c.camera;
        return shade(ray, tracer.closest(ray, tMin, tMax, UINT32_MAX), sampler, c, first,
                     withEmission);
    }

    // The emission a camera ray's first hit shows, and nothing else.
    Vec seenEmission(const Ray& ray, float tMin, float tMax, Counters& c) const {
        ++c.camera;
        const auto hit = tracer.closest(ray, tMin, tMax, UINT32_MAX);
        return hit ? s.materials[s.material[hit->surfel]].emission : Vec(Vec::Zero());
    }

    // The light arriving along a camera ray whose first hit (if any) is known; the hit is
    // added to `first`.
    Vec shade(Ray ray, std::optional<Hit> hit, detail::PixelSampler& sampler, Counters& c,
              FirstHits& first, bool withEmission = true) const {
        if (!hit) return rs.ambient;  // the environment is also the background
        Surface f = surfaceAt(s, ray, *hit);
        if (rs.blend && s.view.shape == kdtree::SurfelShape::Disc)
            blendSurface(s, tracer, ray, *hit, f);
        first.add(f, hit->t * ray.direction.norm());
        const Vec wo = -ray.direction;
        switch (rs.illumination) {
            case RenderSettings::Illumination::Unlit:
                return f.albedo;
            case RenderSettings::Illumination::Hard:
                return f.material->emission + directLight(s, tracer, f, wo, c) +
                       rs.ambient.cwiseProduct(f.material->ambient);
            case RenderSettings::Illumination::MonteCarlo:
                break;
        }
        return pathRadiance(ray, f, sampler, c, withEmission);
    }

    // Path tracing from the first hit f. Emitter sampling at vertex d stands for the
    // bounce from d meeting an emitter, so it happens only where that bounce may
    // (d < max_depth); without importance the bounce rays then never count emission
    // (today's estimator: each emitter path counted once, by the estimation), with it
    // both count, weighted by the power heuristic (multiple importance sampling).
    Vec pathRadiance(Ray ray, Surface f, detail::PixelSampler& sampler, Counters& c,
                     bool withEmission) const {
        Vec L = withEmission ? f.material->emission : Vec(Vec::Zero()), beta = Vec::Ones();
        const bool emitterSampling = !s.emitters.empty(), mis = emitterSampling && rs.importance;
        for (int depth = 0;; ++depth) {
            const Vec wo = -ray.direction;
            L += beta.cwiseProduct(directLight(s, tracer, f, wo, c));
            if (depth == rs.maxDepth) break;
            if (emitterSampling)
                L += beta.cwiseProduct(emitterLight(s, tracer, f, wo, mis, sampler, c));
            const Bounce b = sampleBounce(f, wo, rs.importance, sampler);
            beta = beta.cwiseProduct(b.weight);
            if (rs.roulette && depth >= 3) {  // unbiased: survivors carry 1 / q
                const float q = std::min(0.95f, beta.maxCoeff());
                if (!(sampler.next() < q)) break;
                beta /= q;
            }
            if (beta.maxCoeff() <= 0) break;
            ray = Ray{f.p, b.wi};
            ++c.bounce;
            const auto hit = closestFrom(s, tracer, Origin{f.surfel, f.n, f.radius}, ray,
                                         leaveEpsilon(f), std::numeric_limits<float>::infinity());
            if (!hit) {
                L += beta.cwiseProduct(rs.ambient);
                break;
            }
            const Vec from = f.p;
            f = surfaceAt(s, ray, *hit);
            const Vec& emission = f.material->emission;
            if (!emitterSampling) {
                L += beta.cwiseProduct(emission);
            } else if (mis && emission.squaredNorm() > 0) {
                // Where emitter sampling cannot reach (within two radii of the emitter)
                // the bounce does not count it either, as without MIS: the overlapping
                // discs of one emitting surface would light each other.
                const float light = emitterPdf(s, from, f.p, b.wi, f.surfel);
                if (light > 0) L += powerHeuristic(b.pdf, light) * beta.cwiseProduct(emission);
            }
        }
        return L;
    }
};

ImagePasses emptyPasses(int width, int height) {
    ImagePasses p;
    p.albedo = Image(width, height);
    p.normal = Image(width, height);
    p.depth.assign(std::size_t(width) * height, ImagePasses::kNoDepth);
    p.samples.assign(std::size_t(width) * height, 0);
    p.variance.assign(std::size_t(width) * height, 0.0f);
    p.emission = Image(width, height);
    return p;
}

// Pixel (x, y) of the passes (of the crop, when rendering one).
void storePasses(ImagePasses& p, int x, int y, const FirstHits& first, int samples,
                 float exposure) {
    const std::size_t k = std::size_t(y) * p.albedo.width + x;
    const Vec albedo = first.albedo / float(samples), normal = first.normal / float(samples);
    std::copy_n(albedo.data(), 3, p.albedo.pixel(x, y));
    std::copy_n(normal.data(), 3, p.normal.pixel(x, y));
    const Vec emission = first.emission * (exposure / float(samples));
    std::copy_n(emission.data(), 3, p.emission.pixel(x, y));
    if (first.hits) p.depth[k] = float(first.distance / first.hits);
    p.samples[k] = std::uint32_t(samples);
    p.variance[k] = float(first.variance * exposure * exposure);
}

// The pixels to render: the crop, else the whole image.
PixelRect renderedPixels(const RenderSettings& rs) {
    return rs.crop.value_or(PixelRect{0, 0, rs.width, rs.height});
}

// Every pixel of the crop (or the image) over OpenMP tiles of kTile x kTile (dynamic:
// costs vary across the image): `pixelSum(x, y, counters, first)`, in the whole image's
// coordinates, returns the sum of the pixel's samples and their number and adds their
// first hits to `first`; the pixel is exposure x their mean, and the passes (when asked
// for) the means of the first hits. Counters merge into stats; progress runs from `from`
// to 1 by tiles done. The result does not depend on the thread count, nor a pixel's on
// the crop.
template <class PixelSum>
Image shadePixels(const RenderSettings& rs, RenderStats& stats, const Progress& progress,
                  double from, ImagePasses* passes, PixelSum pixelSum) {
    const PixelRect r = renderedPixels(rs);
    Image image(r.width(), r.height());
    if (passes) *passes = emptyPasses(r.width(), r.height());
    const int tilesX = (r.width() + kTile - 1) / kTile, tilesY = (r.height() + kTile - 1) / kTile;
    const int tiles = tilesX * tilesY;
    ProgressMeter meter(progressPart(progress, from, 1), std::size_t(tiles));
    Counters total;
#pragma omp parallel
    {
        Counters c;
#pragma omp for schedule(dynamic, 1)
        for (int t = 0; t < tiles; ++t) {
            if (meter.stopped()) continue;  // the progress threw: the rest is skipped
            const int x0 = r.x0 + (t % tilesX) * kTile, y0 = r.y0 + (t / tilesX) * kTile;
            for (int y = y0; y < std::min(y0 + kTile, r.y1); ++y)
                for (int x = x0; x < std::min(x0 + kTile, r.x1); ++x) {
                    FirstHits first;
                    const auto [sum, count] = pixelSum(x, y, c, first);
                    const Vec value = (rs.exposure / float(count)) * sum;
                    std::copy_n(value.data(), 3, image.pixel(x - r.x0, y - r.y0));
                    if (passes) storePasses(*passes, x - r.x0, y - r.y0, first, count, rs.exposure);
                }
            meter.add(1);
        }
#pragma omp critical
        {
            total.camera += c.camera;
            total.shadow += c.shadow;
            total.bounce += c.bounce;
        }
    }
    meter.finish();
    stats.cameraRays = total.camera;
    stats.shadowRays = total.shadow;
    stats.bounceRays = total.bounce;
    return image;
}

// The thesis's projective camera: every surfel is splatted into a depth buffer (the
// pixels its footprint covers, each tested against the surfel exactly as a ray would
// be), then every pixel's front-most surfel is shaded (no camera rays). With AA the
// buffer has 2 x 2 samples per pixel. With a crop, only the crop's pixels are buffered.
template <class Tracer>
Image renderSplatted(const RenderScene& scene, const SceneDesc& desc,
                     const Integrator<Tracer>& integrator, RenderStats& stats,
                     const Progress& progress, ImagePasses* passes) {
    const RenderSettings& rs = desc.render;
    const int ss = rs.antialias ? 2 : 1;
    const Camera camera(desc.camera, rs.width * ss, rs.height * ss);
    const PixelRect crop = renderedPixels(rs);
    const PixelRect b{crop.x0 * ss, crop.y0 * ss, crop.x1 * ss, crop.y1 * ss};  // the buffer
    const int W = b.width();
    std::vector<float> depth(std::size_t(W) * b.height(), std::numeric_limits<float>::infinity());
    std::vector<std::uint32_t> front(std::size_t(W) * b.height(), UINT32_MAX);
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const Vec centre = Eigen::Map<const Vec>(&scene.positions[3 * i]);
        if (!camera.mayBeSeen(centre, scene.radii[i])) continue;  // frustum culling
        const Eigen::Vector2f c = camera.project(centre);
        const float reach = scene.radii[i] / camera.pixelSize() + 1;
        // Clipped in float to one pixel beyond the buffer before the int conversion, which a
        // radius from a file (1e30) would overflow; a surfel beside the buffer stays empty.
        const auto pixel = [](float v, int lo, int hi) {
            return int(std::clamp(v, float(lo - 1), float(hi + 1)));
        };
        const int x0 = std::max(b.x0, pixel(std::floor(c.x() - reach), b.x0, b.x1 - 1)),
                  x1 = std::min(b.x1 - 1, pixel(std::ceil(c.x() + reach), b.x0, b.x1 - 1));
        const int y0 = std::max(b.y0, pixel(std::floor(c.y() - reach), b.y0, b.y1 - 1)),
                  y1 = std::min(b.y1 - 1, pixel(std::ceil(c.y() + reach), b.y0, b.y1 - 1));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const Ray ray = camera.ray(float(x) + 0.5f, float(y) + 0.5f);
                float tMin, tMax;
                camera.clip(ray, tMin, tMax);
                const std::size_t k = std::size_t(y - b.y0) * W + std::size_t(x - b.x0);
                const float t =
                    kdtree::intersectSurfel(scene.view, i, ray, tMin, std::min(tMax, depth[k]));
                if (t >= 0) {
                    depth[k] = t;
                    front[k] = static_cast<std::uint32_t>(i);
                }
            }
    }
    if (progress) progress(0.5);
    const bool mc = rs.illumination == RenderSettings::Illumination::MonteCarlo;
    const int samples = mc ? rs.samples : 1;
    return shadePixels(
        rs, stats, progress, 0.5, passes, [&](int x, int y, Counters& c, FirstHits& first) {
            const int subs = ss * ss;
            detail::PixelSampler sampler(rs.sampler, rs.seed, std::uint64_t(y) * rs.width + x,
                                         samples * subs);
            Ray rays[4];
            std::optional<Hit> hits[4];
            for (int sub = 0; sub < subs; ++sub) {
                const int X = x * ss + sub % ss, Y = y * ss + sub / ss;
                const std::size_t k = std::size_t(Y - b.y0) * W + std::size_t(X - b.x0);
                rays[sub] = camera.ray(float(X) + 0.5f, float(Y) + 0.5f);
                if (front[k] != UINT32_MAX) hits[sub] = Hit{depth[k], front[k]};
            }
            // The sub-pixel positions take turns, so that an adaptive stop leaves them
            // evenly sampled; sample sub x samples + i is that position's i-th path.
            detail::PixelConvergence convergence(rs);
            Vec sum = Vec::Zero();
            int n = 0;
            while (n < samples * subs) {
                const int sub = n % subs, i = n / subs;
                sampler.startSample(sub * samples + i);
                const Vec value = integrator.shade(rays[sub], hits[sub], sampler, c, first);
                sum += value;
                ++n;
                if (convergence.add(value) && n % subs == 0) break;
            }
            first.variance = convergence.varianceOfMean();
            return std::make_pair(sum, n);
        });
}

// Camera rays per path with which a pixel that may show an emitter estimates the emission
// it shows (Monte Carlo with AA; see emissionFootprint).
constexpr int kEmissionRaysPerPath = 4;

// Their samples' stream, apart from the paths' ("emission" in ASCII, xor the seed).
constexpr std::uint64_t kEmissionStream = 0x656d697373696f6eull;

// The pixels whose area may show an emissive surfel (the projections of the emitters'
// bounding spheres, conservatively). With AA in Monte Carlo, such a pixel estimates the
// emission it shows directly from kEmissionRaysPerPath camera rays per path of its own,
// and its paths count only the light reflected at their first hits: the pixel is the sum
// of the two estimates, each unbiased. At a lamp's rim, where a pixel's value is mostly
// the fraction of it the lamp covers (and no denoiser can tell that fraction), the error
// then falls as with 4x the paths, for the cost of camera rays alone. Which pixels do so
// depends on the geometry only, never on the samples, so the split adds no bias.
// The footprint covers `r`, the pixels rendered, row-major.
std::vector<std::uint8_t> emissionFootprint(const RenderScene& s, const Camera& camera,
                                            const PixelRect& r) {
    std::vector<std::uint8_t> footprint(std::size_t(r.width()) * r.height(), 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!(s.materials[s.material[i]].emission.maxCoeff() > 0)) continue;
        const auto box = camera.imageBounds(Eigen::Map<const Vec>(&s.positions[3 * i]), s.radii[i]);
        const Eigen::Vector2f lo = box ? box->min() : Eigen::Vector2f(0, 0);
        const Eigen::Vector2f hi = box ? box->max() : Eigen::Vector2f(float(r.x1), float(r.y1));
        // Clipped to the pixels in floats first: a sphere just before the camera's plane
        // projects far beyond any int.
        const float fx0 = std::max(float(r.x0), std::floor(lo.x())),
                    fx1 = std::min(float(r.x1 - 1), hi.x());
        const float fy0 = std::max(float(r.y0), std::floor(lo.y())),
                    fy1 = std::min(float(r.y1 - 1), hi.y());
        if (!(fx0 <= fx1 && fy0 <= fy1)) continue;  // beside the pixels (or NaN)
        const int x0 = int(fx0) - r.x0, x1 = int(fx1) - r.x0;
        for (int y = int(fy0) - r.y0; y <= int(fy1) - r.y0; ++y)
            std::fill_n(&footprint[std::size_t(y) * r.width() + std::size_t(x0)], x1 - x0 + 1,
                        std::uint8_t(1));
    }
    return footprint;
}

// Ray casting from the perspective camera: MC paths per pixel (spread over the pixel with
// AA, through its centre without), or one ray per pixel (four on a 2 x 2 grid with AA).
template <class Tracer>
Image renderCast(const RenderScene& scene, const SceneDesc& desc,
                 const Integrator<Tracer>& integrator, RenderStats& stats, const Progress& progress,
                 ImagePasses* passes) {
    const RenderSettings& rs = desc.render;
    const Camera camera(desc.camera, rs.width, rs.height);
    const bool mc = rs.illumination == RenderSettings::Illumination::MonteCarlo;
    const int samples = mc ? rs.samples : (rs.antialias ? 4 : 1);
    const PixelRect crop = renderedPixels(rs);
    const std::vector<std::uint8_t> footprint =
        mc && rs.antialias ? emissionFootprint(scene, camera, crop) : std::vector<std::uint8_t>();
    // The emission a pixel shows, from its own camera rays spread over the pixel.
    const auto seenEmission = [&](int x, int y, Counters& c) {
        const int rays = kEmissionRaysPerPath * samples;
        detail::PixelSampler sampler(rs.sampler, rs.seed ^ kEmissionStream,
                                     std::uint64_t(y) * rs.width + x, rays);
        Vec sum = Vec::Zero();
        for (int i = 0; i < rays; ++i) {
            sampler.startSample(i);
            const float dx = sampler.next(), dy = sampler.next();
            const Ray ray = camera.ray(float(x) + dx, float(y) + dy);
            float tMin, tMax;
            camera.clip(ray, tMin, tMax);
            sum += integrator.seenEmission(ray, tMin, tMax, c);
        }
        return Vec(sum / float(rays));
    };
    return shadePixels(
        rs, stats, progress, 0.0, passes, [&](int x, int y, Counters& c, FirstHits& first) {
            const bool split =
                !footprint.empty() &&
                footprint[std::size_t(y - crop.y0) * crop.width() + std::size_t(x - crop.x0)];
            detail::PixelSampler sampler(rs.sampler, rs.seed, std::uint64_t(y) * rs.width + x,
                                         samples);
            detail::PixelConvergence convergence(rs);
            Vec sum = Vec::Zero();
            int taken = 0;
            while (taken < samples) {
                const int i = taken++;
                sampler.startSample(i);
                float dx = 0.5f, dy = 0.5f;
                if (rs.antialias) {
                    if (mc) {
                        dx = sampler.next(), dy = sampler.next();
                    } else {
                        dx = 0.25f + 0.5f * float(i % 2), dy = 0.25f + 0.5f * float(i / 2);
                    }
                }
                const Ray ray = camera.ray(float(x) + dx, float(y) + dy);
                float tMin, tMax;
                camera.clip(ray, tMin, tMax);
                const Vec value = integrator.radiance(ray, tMin, tMax, sampler, c, first, !split);
                sum += value;
                if (convergence.add(value)) break;
            }
            first.variance = convergence.varianceOfMean();
            if (split) {  // the pixel's mean is the paths' plus the emission's
                first.emission = float(taken) * seenEmission(x, y, c);
                sum += first.emission;
            }
            return std::make_pair(sum, taken);
        });
}

// A crop must be pixels of the image; the denoiser needs the whole image.
void checkCrop(const RenderSettings& rs) {
    if (!rs.crop) return;
    const PixelRect& c = *rs.crop;
    if (!(0 <= c.x0 && c.x0 < c.x1 && c.x1 <= rs.width && 0 <= c.y0 && c.y0 < c.y1 &&
          c.y1 <= rs.height))
        throw UsageError("crop " + std::to_string(c.x0) + "," + std::to_string(c.y0) + "," +
                         std::to_string(c.x1) + "," + std::to_string(c.y1) +
                         ": expected x0,y0,x1,y1 with 0 <= x0 < x1 <= " + std::to_string(rs.width) +
                         " and 0 <= y0 < y1 <= " + std::to_string(rs.height));
    if (rs.denoise && rs.illumination == RenderSettings::Illumination::MonteCarlo)
        throw UsageError(
            "a crop cannot be denoised on its own (the filter reaches across it): render it "
            "without denoise and denoise the assembled image (bde-render --merge does)");
}

template <class Tracer>
Image renderWith(const RenderScene& scene, const SceneDesc& desc, const Tracer& tracer,
                 RenderStats& stats, const Progress& progress, ImagePasses* passes) {
    const auto start = Clock::now();
    checkCrop(desc.render);
    const ThreadBudget budget(desc.render.threads);
    const Integrator<Tracer> integrator{scene, desc.render, tracer};
    // The denoiser needs the passes even when the caller does not.
    const bool denoising =
        desc.render.denoise && desc.render.illumination == RenderSettings::Illumination::MonteCarlo;
    ImagePasses own;
    ImagePasses* p = passes ? passes : denoising ? &own : nullptr;
    Image image = desc.camera.model == CameraDesc::Model::Orthographic
                      ? renderSplatted(scene, desc, integrator, stats, progress, p)
                      : renderCast(scene, desc, integrator, stats, progress, p);
    if (denoising) {
        Image denoised = denoise(image, *p);
        p->noisy = std::move(image);
        image = std::move(denoised);
    }
    stats.seconds = secondsSince(start);
    return image;
}

// An outside tracer's answers, in the shape the integrator asks for them.
struct QueriesTracer {
    const RayQueries& queries;
    std::optional<Hit> closest(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        return queries.closest(r, tMin, tMax, ignore);
    }
    bool occluded(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        return queries.occluded(r, tMin, tMax, ignore);
    }
};

}  // namespace

RayQueries::~RayQueries() = default;

Image renderImage(const RenderScene& scene, const SceneDesc& desc, RenderStats& stats,
                  const Progress& progress, ImagePasses* passes) {
    return renderWith(scene, desc, TreeTracer{scene}, stats, progress, passes);
}

Image renderImage(const RenderScene& scene, const SceneDesc& desc, const RayQueries& queries,
                  RenderStats& stats, const Progress& progress) {
    return renderWith(scene, desc, QueriesTracer{queries}, stats, progress, nullptr);
}

}  // namespace bde::render

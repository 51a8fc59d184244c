// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The path integrator: the radiance along one camera ray, over any tracer (the scene's
// tree, or bde-bench's outside queries). Light transport follows docs/scene-xml.md:
// two-sided surfels shaded with the normal turned towards the ray; BRDF f = kd / pi +
// ks (m + 8) / (8 pi) max(0, n.h)^m; a point light adds f I cos / d^2 when unoccluded.
// Path tracing samples bounces cosine-weighted about the normal (the thesis's hemisphere
// mapping with m = 1), so the throughput update is f cos / pdf = pi f; point lights are
// reached by next-event estimation at every vertex, emission and the environment by the
// bounces. The pixel loops, cameras and splatting that call it are renderer.cpp's.
// Private to modules/render.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "adaptive.h"
#include "sampler.h"
#include "shading.h"

namespace bde::render::detail {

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

inline bool isNeighbour(const RenderScene& s, const Origin& o, const Ray& ray, const Hit& h) {
    if (h.t * ray.direction.norm() >= kNeighbourReach * o.radius) return false;
    const Vec nh = s.view().shape == SurfelShape::Disc
                       ? Vec(Eigen::Map<const Vec>(&s.normals()[3 * std::size_t(h.surfel)]))
                       : (ray.origin + h.t * ray.direction -
                          Eigen::Map<const Vec>(&s.positions()[3 * std::size_t(h.surfel)]))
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

inline Surface surfaceAt(const RenderScene& s, const Ray& ray, const Hit& hit) {
    Surface f;
    f.surfel = hit.surfel;
    f.p = ray.origin + hit.t * ray.direction;
    const std::size_t i = hit.surfel;
    if (s.view().shape == SurfelShape::Disc) {
        f.n = Eigen::Map<const Vec>(&s.normals()[3 * i]);
    } else {
        f.n = (f.p - Eigen::Map<const Vec>(&s.positions()[3 * i])).normalized();
    }
    if (f.n.dot(ray.direction) > 0) f.n = -f.n;  // two-sided
    f.material = &s.materials()[s.material()[i]];
    f.albedo = Eigen::Map<const Vec>(&s.albedo()[3 * i]);
    f.radius = s.radii()[i];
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
        const Vec c = Eigen::Map<const Vec>(&s.positions()[3 * std::size_t(i)]);
        const float d = (ray.origin + t * ray.direction - c).norm();
        return std::max(0.0f, 1.0f - d / s.radii()[i]);
    };
    const Vec n0 = Eigen::Map<const Vec>(&s.normals()[3 * std::size_t(first.surfel)]);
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
        const Vec ni = Eigen::Map<const Vec>(&s.normals()[3 * std::size_t(h->surfel)]);
        const float alignment = ni.dot(n0);
        if (std::abs(alignment) <= kNearlyParallel) continue;
        w = weightOf(h->surfel, h->t);
        normal += (alignment < 0 ? -w : w) * ni;
        albedo += w * Vec(Eigen::Map<const Vec>(&s.albedo()[3 * std::size_t(h->surfel)]));
        total += w;
    }
    if (!(total > 0) || normal.squaredNorm() == 0) return;
    f.n = normal.normalized();
    if (f.n.dot(ray.direction) > 0) f.n = -f.n;
    f.albedo = albedo / total;
}

// The offset that keeps a ray from meeting the surfel it leaves through its neighbours.
inline float leaveEpsilon(const Surface& f) { return 1e-3f * f.radius; }

// Light from every point light at f, with shadow rays.
template <class Tracer>
Vec directLight(const RenderScene& s, const Tracer& tracer, const Surface& f, const Vec& wo,
                Counters& c) {
    Vec sum = Vec::Zero();
    for (const PointLight& light : s.lights()) {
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
inline int emitterCover(const RenderScene& s, std::size_t e, const Vec& y) {
    constexpr float kSameSurface = 0.5f;  // plane distance / radius still on the disc
    int cover = 0;
    for (std::uint32_t q = s.emitterOverlapStart()[e]; q < s.emitterOverlapStart()[e + 1]; ++q) {
        const std::size_t k = s.emitters()[s.emitterOverlaps()[q]];
        const Vec v = y - Eigen::Map<const Vec>(&s.positions()[3 * k]);
        const float along = Eigen::Map<const Vec>(&s.normals()[3 * k]).dot(v), r = s.radii()[k];
        cover += std::abs(along) <= kSameSurface * r && v.squaredNorm() - along * along <= r * r;
    }
    return std::max(cover, 1);
}

// The power heuristic (beta = 2) weight of a strategy of density `a` against one of
// density `b` that could have made the same sample (Veach 1997, section 9.2.4).
inline float powerHeuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    return a2 > 0 ? a2 / (a2 + b2) : 0.0f;
}

// The density (solid angle at x) with which emitter sampling draws the point y on
// emissive disc j, seen from x along the unit direction wi: P(j) cover(y) / (pi r^2)
// per area, times d^2 / cos_y. Zero where emitterLight never samples (y within its two
// radii), where bounce rays do not count the emitter either.
inline float emitterPdf(const RenderScene& s, const Vec& x, const Vec& y, const Vec& wi,
                        std::uint32_t j) {
    const auto at = std::lower_bound(s.emitters().begin(), s.emitters().end(), j);
    if (at == s.emitters().end() || *at != j) return 0.0f;
    const std::size_t e = std::size_t(at - s.emitters().begin());
    const float probability = s.emitterCdf()[e] - (e ? s.emitterCdf()[e - 1] : 0.0f);
    const float d2 = (y - x).squaredNorm(), r = s.radii()[j];
    if (!(d2 > kNeighbourReach * kNeighbourReach * r * r)) return 0.0f;
    const float cosY = std::abs(Eigen::Map<const Vec>(&s.normals()[3 * std::size_t(j)]).dot(wi));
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
        std::lower_bound(s.emitterCdf().begin(), s.emitterCdf().end(), u) - s.emitterCdf().begin(),
        s.emitters().size() - 1);
    const std::uint32_t j = s.emitters()[e];
    if (j == f.surfel) return Vec::Zero();
    const float probability = s.emitterCdf()[e] - (e ? s.emitterCdf()[e - 1] : 0.0f);
    if (!(probability > 0)) return Vec::Zero();
    const Vec centre = Eigen::Map<const Vec>(&s.positions()[3 * std::size_t(j)]);
    const Vec nj = Eigen::Map<const Vec>(&s.normals()[3 * std::size_t(j)]);
    const float r = s.radii()[j] * std::sqrt(u1), phi = 2 * detail::kPi * u2;
    const TangentFrame frame = tangentFrame(nj);
    const Vec y = centre + (r * std::cos(phi)) * frame.b1 + (r * std::sin(phi)) * frame.b2;
    const Vec toLight = y - f.p;
    const float d2 = toLight.squaredNorm(), d = std::sqrt(d2);
    if (!(d > kNeighbourReach * s.radii()[j])) return Vec::Zero();
    const Vec wi = toLight / d;
    const float cosX = f.n.dot(wi), cosY = std::abs(nj.dot(wi));  // emitters are two-sided
    if (cosX <= 0 || cosY <= 0) return Vec::Zero();
    ++c.shadow;
    if (occludedFrom(s, tracer, Origin{f.surfel, f.n, f.radius}, Ray{f.p, toLight},
                     leaveEpsilon(f) / d, 1.0f - kNeighbourReach * s.radii()[j] / d))
        return Vec::Zero();
    const float cover = float(emitterCover(s, e, y));
    const float area = detail::kPi * s.radii()[j] * s.radii()[j];
    float weight = 1.0f;
    if (mis) {
        const float pdf = probability * cover / area * d2 / cosY;
        weight = powerHeuristic(pdf, detail::bouncePdf(f, wo, wi));
    }
    const Vec emitted = s.materials()[s.material()[j]].emission;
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
inline Bounce sampleBounce(const Surface& f, const Vec& wo, bool importance,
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
        return hit ? s.materials()[s.material()[hit->surfel]].emission : Vec(Vec::Zero());
    }

    // The light arriving along a camera ray whose first hit (if any) is known; the hit is
    // added to `first`.
    Vec shade(Ray ray, std::optional<Hit> hit, detail::PixelSampler& sampler, Counters& c,
              FirstHits& first, bool withEmission = true) const {
        if (!hit) return rs.ambient;  // the environment is also the background
        Surface f = surfaceAt(s, ray, *hit);
        if (rs.blend && s.view().shape == SurfelShape::Disc) blendSurface(s, tracer, ray, *hit, f);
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
        const bool emitterSampling = !s.emitters().empty(), mis = emitterSampling && rs.importance;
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

}  // namespace bde::render::detail

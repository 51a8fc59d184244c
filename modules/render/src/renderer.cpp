// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Rendering an image: the pixel loops (tiles on OpenMP threads, the passes each pixel
// keeps), the projective camera's ray casting and the orthographic splatting, each
// calling the path integrator (integrator.h) through the scene's tracer.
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
#include "bde/render/ray_queries.h"

#include "adaptive.h"
#include "integrator.h"
#include "sampler.h"
#include "shading.h"

namespace bde::render {

namespace {

using detail::Counters;
using detail::FirstHits;
using detail::Integrator;
using detail::Surface;
using detail::Vec;

constexpr int kTile = 16;

// Ray queries through the scene's tree, or by brute force without one (one
// predictable branch per ray, not a virtual call). Every function
// below that traces is a template over its tracer, so that renderImage with RayQueries
// (bde-bench's Embree) runs the very same paths.
struct TreeTracer {
    const RenderScene& s;

    std::optional<Hit> closest(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        switch (s.accelerator()) {
            case RenderSettings::Accelerator::Bvh:
                return kdtree::closestHit(s.bvh(), r, tMin, tMax, ignore);
            case RenderSettings::Accelerator::KdTree:
                return kdtree::closestHit(s.tree(), r, tMin, tMax, ignore);
            default:
                return kdtree::closestHitBruteForce(s.view(), r, tMin, tMax, ignore);
        }
    }
    bool occluded(const Ray& r, float tMin, float tMax, std::uint32_t ignore) const {
        switch (s.accelerator()) {
            case RenderSettings::Accelerator::Bvh:
                return kdtree::anyHit(s.bvh(), r, tMin, tMax, ignore);
            case RenderSettings::Accelerator::KdTree:
                return kdtree::anyHit(s.tree(), r, tMin, tMax, ignore);
            default:
                return kdtree::closestHitBruteForce(s.view(), r, tMin, tMax, ignore).has_value();
        }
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
        const Vec centre = Eigen::Map<const Vec>(&scene.positions()[3 * i]);
        if (!camera.mayBeSeen(centre, scene.radii()[i])) continue;  // frustum culling
        const Eigen::Vector2f c = camera.project(centre);
        const float reach = scene.radii()[i] / camera.pixelSize() + 1;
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
                    intersectSurfel(scene.view(), i, ray, tMin, std::min(tMax, depth[k]));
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
        if (!(s.materials()[s.material()[i]].emission.maxCoeff() > 0)) continue;
        const auto box =
            camera.imageBounds(Eigen::Map<const Vec>(&s.positions()[3 * i]), s.radii()[i]);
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

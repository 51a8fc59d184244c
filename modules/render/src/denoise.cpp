// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/denoise.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "bde/core/error.h"

namespace bde::render {
namespace {

using Vec = Eigen::Vector3f;

// Albedo below this is treated as this (a black surfel's light is not demodulated away).
constexpr float kMinAlbedo = 0.01f;
// The B3 spline of the a-trous transform (Dammertz et al. 2010, section 3).
constexpr float kB3[5] = {1.0f / 16, 1.0f / 4, 3.0f / 8, 1.0f / 4, 1.0f / 16};

float luminance(const Vec& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); }

// What the filter reads per pixel.
struct Guide {
    int width, height;
    std::vector<Vec> normal;   // unit, or zero
    std::vector<float> depth;  // kNoDepth: nothing seen
    std::vector<Vec> albedo;   // at least kMinAlbedo per channel
};

Guide guideOf(const ImagePasses& p) {
    Guide g{p.albedo.width, p.albedo.height, {}, p.depth, {}};
    const std::size_t n = std::size_t(g.width) * g.height;
    g.normal.resize(n);
    g.albedo.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec nrm = Eigen::Map<const Vec>(&p.normal.rgb[3 * i]);
        g.normal[i] = nrm.squaredNorm() > 0 ? nrm.normalized() : Vec::Zero();
        g.albedo[i] = Eigen::Map<const Vec>(&p.albedo.rgb[3 * i]).cwiseMax(kMinAlbedo);
    }
    return g;
}

void checkPasses(const Image& noisy, const ImagePasses& p) {
    const std::size_t n = std::size_t(noisy.width) * noisy.height;
    if (p.albedo.rgb.size() != 3 * n || p.normal.rgb.size() != 3 * n || p.depth.size() != n ||
        p.variance.size() != n)
        throw InternalError(
            "denoise: the albedo, normal, depth and variance passes must be the "
            "image's size");
}

// The variance the luminance weight reads: a 3 x 3 Gaussian of the seen pixels' own
// (SVGF, section 4.4: one pixel's estimate from a few samples is itself noisy, and an
// underestimate would keep that pixel's noise as if it were an edge).
std::vector<float> prefilteredVariance(const Guide& g, const std::vector<float>& variance) {
    constexpr float kGauss[3] = {0.25f, 0.5f, 0.25f};
    std::vector<float> out(variance.size());
#pragma omp parallel for schedule(static)
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const std::size_t p = std::size_t(y) * g.width + x;
            float sum = 0, weights = 0;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i) {
                    const int qx = x + i, qy = y + j;
                    if (qx < 0 || qy < 0 || qx >= g.width || qy >= g.height) continue;
                    const std::size_t q = std::size_t(qy) * g.width + qx;
                    if (g.depth[q] >= ImagePasses::kNoDepth) continue;
                    sum += kGauss[i + 1] * kGauss[j + 1] * variance[q];
                    weights += kGauss[i + 1] * kGauss[j + 1];
                }
            out[p] = weights > 0 ? sum / weights : variance[p];
        }
    return out;
}

// One a-trous level at `step`: every seen pixel becomes the weighted mean of the seen
// pixels of its 5 x 5 footprint; the variance is carried as sum w^2 var / (sum w)^2.
void filterLevel(const Guide& g, int step, const DenoiseOptions& o, const std::vector<Vec>& in,
                 const std::vector<float>& varIn, std::vector<Vec>& out,
                 std::vector<float>& varOut) {
    const std::vector<float> guideVariance = prefilteredVariance(g, varIn);
#pragma omp parallel for schedule(static)
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const std::size_t p = std::size_t(y) * g.width + x;
            out[p] = in[p];
            varOut[p] = varIn[p];
            if (g.depth[p] >= ImagePasses::kNoDepth) continue;
            const float lp = luminance(in[p]);
            const float lumScale =
                o.sigmaLuminance * std::sqrt(std::max(guideVariance[p], 0.0f)) + 1e-6f;
            const float depthScale = o.sigmaDepth * g.depth[p] * float(step) + 1e-6f;
            Vec sum = Vec::Zero();
            float weights = 0, variance = 0;
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i) {
                    const int qx = x + i * step, qy = y + j * step;
                    if (qx < 0 || qy < 0 || qx >= g.width || qy >= g.height) continue;
                    const std::size_t q = std::size_t(qy) * g.width + qx;
                    if (g.depth[q] >= ImagePasses::kNoDepth) continue;
                    const float wn =
                        std::pow(std::max(0.0f, g.normal[p].dot(g.normal[q])), o.normalPower);
                    const float wz = std::exp(-std::abs(g.depth[p] - g.depth[q]) / depthScale);
                    const float wl = std::exp(-std::abs(lp - luminance(in[q])) / lumScale);
                    const float w = kB3[i + 2] * kB3[j + 2] * wn * wz * wl;
                    sum += w * in[q];
                    weights += w;
                    variance += w * w * varIn[q];
                }
            if (weights > 0) {
                out[p] = sum / weights;
                varOut[p] = variance / (weights * weights);
            }
        }
}

}  // namespace

Image denoise(const Image& noisy, const ImagePasses& passes, const DenoiseOptions& options) {
    checkPasses(noisy, passes);
    const Guide g = guideOf(passes);
    const std::size_t n = std::size_t(noisy.width) * noisy.height;
    // Demodulate: the lighting alone, whose variance is the luminance's over the albedo's.
    std::vector<Vec> light(n), next(n);
    std::vector<float> variance(n), nextVariance(n);
    // The emission the camera sees directly has no noise: it is set aside, and only the
    // light reflected at the first hit is filtered (a lamp would bleed into its ceiling).
    const auto emitted = [&](std::size_t i) {
        return passes.emission.rgb.empty()
                   ? Vec(Vec::Zero())
                   : Vec(Eigen::Map<const Vec>(&passes.emission.rgb[3 * i]));
    };
    for (std::size_t i = 0; i < n; ++i) {
        light[i] =
            (Eigen::Map<const Vec>(&noisy.rgb[3 * i]) - emitted(i)).cwiseQuotient(g.albedo[i]);
        const float a = luminance(g.albedo[i]);
        variance[i] = passes.variance[i] / (a * a);
    }
    for (int level = 0; level < options.iterations; ++level) {
        filterLevel(g, 1 << level, options, light, variance, next, nextVariance);
        light.swap(next);
        variance.swap(nextVariance);
    }
    Image out(noisy.width, noisy.height);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec value = g.depth[i] >= ImagePasses::kNoDepth
                              ? Vec(Eigen::Map<const Vec>(&noisy.rgb[3 * i]))  // as it was
                              : Vec(light[i].cwiseProduct(g.albedo[i]) + emitted(i));
        std::copy_n(value.data(), 3, &out.rgb[3 * i]);
    }
    return out;
}

}  // namespace bde::render

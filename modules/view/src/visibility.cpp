// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/view/visibility.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

namespace bde::view {

namespace {

// A depth-buffer entry: the depth's bits above the point's global index, so that one
// integer comparison orders by depth, then by index (later wins ties). Depth is mapped to
// [0, 1], where a non-negative float's bits order as the float does.
using Entry = std::uint64_t;
constexpr Entry kEmpty = std::numeric_limits<Entry>::max();

Entry entryOf(float depth01, std::uint32_t globalIndex) {
    std::uint32_t bits;
    std::memcpy(&bits, &depth01, sizeof bits);
    // Invert the index so that, at equal depth, the larger index compares smaller.
    return (Entry(bits) << 32) | Entry(~globalIndex);
}

// Relative width of the band around clip planes, and pixels around square edges, where
// float rounding here and on the GPU may disagree.
constexpr float kClipSlack = 1e-5f;
constexpr float kPixelSlack = 1.0f / 64;  // rasterizers snap to 1/256 pixel or coarser
// Depths (in [0, 1]) closer than this may compare either way in a 24-bit depth buffer.
constexpr float kDepthSlack = 1.0f / (1 << 22);

// The pixels (of `size`) whose centres lie within `half` of window coordinate c: `first`
// to `last` certainly, `looseFirst` to `looseLast` if rounding went the other way.
struct PixelRange {
    int first = 0, last = -1, looseFirst = 0, looseLast = -1;
};
PixelRange coveredPixels(float c, float half, int size) {
    const float lo = c - half - 0.5f, hi = c + half - 0.5f;
    auto clampTo = [&](float v) { return int(std::clamp(v, -1.0f, float(size))); };
    PixelRange r;
    r.first = std::max(0, clampTo(std::ceil(lo + kPixelSlack)));
    r.last = std::min(size - 1, clampTo(std::floor(hi - kPixelSlack)));
    r.looseFirst = std::max(0, clampTo(std::ceil(lo - kPixelSlack)));
    r.looseLast = std::min(size - 1, clampTo(std::floor(hi + kPixelSlack)));
    return r;
}

// Where one point lands: its depth entry, the pixels it certainly covers (written into
// the depth buffer when `certain`) and those it may cover (checked against it).
struct Footprint {
    bool clipped = true, certain = false;
    Entry entry = kEmpty;
    PixelRange xs, ys;
};

// A point is clipped by its centre, as OpenGL says. Where float rounding could decide
// either way (the centre on a clip plane, a pixel centre on the edge of its square), the
// point never hides another, but is kept where it might show: the result is a superset
// of what the GPU shows, never missing a point it draws.
Footprint footprintOf(const Eigen::Vector4f& clip, std::uint32_t globalIndex, int width, int height,
                      float half) {
    Footprint f;
    const float w = clip.w();
    if (!(w > 0)) return f;
    const float slack = w * kClipSlack;
    const float ax = std::abs(clip.x()), ay = std::abs(clip.y()), az = std::abs(clip.z());
    if (az > w + slack) return f;
    // Window coordinates (origin at the bottom left, as OpenGL's).
    const float xw = (clip.x() / w + 1.0f) * 0.5f * float(width);
    const float yw = (clip.y() / w + 1.0f) * 0.5f * float(height);
    f.xs = coveredPixels(xw, half, width);
    f.ys = coveredPixels(yw, half, height);
    if (f.xs.looseFirst > f.xs.looseLast || f.ys.looseFirst > f.ys.looseLast) return f;
    f.clipped = false;
    f.entry = entryOf(std::clamp((clip.z() / w + 1.0f) * 0.5f, 0.0f, 1.0f), globalIndex);
    // A centre just outside the sides: drawn by some drivers (Mesa's guard band), clipped
    // by others.
    f.certain = ax < w - slack && ay < w - slack && az < w - slack;
    return f;
}

// Calls visit(thread, globalIndex, footprint) for every point of every cloud, on every
// core (OpenMP threads numbered from 0).
template <typename Visit>
void forEachFootprint(const std::vector<VisibilityInput>& clouds,
                      const Eigen::Matrix4d& worldToClip, int width, int height, float half,
                      Visit visit) {
    std::uint32_t first = 0;
    for (const VisibilityInput& cloud : clouds) {
        // Fold the cloud's shift into its matrix: clip = M (p + shift).
        Eigen::Matrix4d m = worldToClip;
        m.col(3) += worldToClip.topLeftCorner<4, 3>() * cloud.shift;
        const Eigen::Matrix4f mf = m.cast<float>();
#pragma omp parallel for schedule(static)
        for (std::int64_t i = 0; i < std::int64_t(cloud.count); ++i) {
            const float* p = cloud.positions + 3 * i;
            const std::uint32_t g = first + std::uint32_t(i);
            visit(
                omp_get_thread_num(), g,
                footprintOf(mf * Eigen::Vector4f(p[0], p[1], p[2], 1.0f), g, width, height, half));
        }
        first += std::uint32_t(cloud.count);
    }
}

float depthOf(Entry e) {
    const std::uint32_t bits = std::uint32_t(e >> 32);
    float d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> visiblePoints(const std::vector<VisibilityInput>& clouds,
                                                      const Eigen::Matrix4d& worldToClip, int width,
                                                      int height, float pointSize) {
    const float half = 0.5f * pointSize;
    const std::size_t w = std::size_t(width);
    std::vector<std::atomic<Entry>> depth(w * std::size_t(height));
    for (auto& d : depth) d.store(kEmpty, std::memory_order_relaxed);
    // Pass 1: the nearest point certainly covering each pixel.
    forEachFootprint(clouds, worldToClip, width, height, half,
                     [&](int, std::uint32_t, const Footprint& f) {
                         if (f.clipped || !f.certain) return;
                         for (int y = f.ys.first; y <= f.ys.last; ++y)
                             for (int x = f.xs.first; x <= f.xs.last; ++x) {
                                 std::atomic<Entry>& d = depth[std::size_t(y) * w + std::size_t(x)];
                                 Entry seen = d.load(std::memory_order_relaxed);
                                 while (f.entry < seen && !d.compare_exchange_weak(seen, f.entry)) {
                                 }
                             }
                     });
    // Pass 2: every point that wins a pixel it may cover, or comes within the depth
    // buffer's resolution of its winner (the GPU's 24-bit depth test may order those
    // otherwise than these floats), or may cover a pixel no certain point covers.
    std::vector<std::vector<std::uint32_t>> keptBy{std::size_t(omp_get_max_threads())};
    forEachFootprint(
        clouds, worldToClip, width, height, half,
        [&](int thread, std::uint32_t g, const Footprint& f) {
            if (f.clipped) return;
            const float mine = depthOf(f.entry);
            for (int y = f.ys.looseFirst; y <= f.ys.looseLast; ++y)
                for (int x = f.xs.looseFirst; x <= f.xs.looseLast; ++x) {
                    const Entry d =
                        depth[std::size_t(y) * w + std::size_t(x)].load(std::memory_order_relaxed);
                    if (d == kEmpty || d >= f.entry || mine - depthOf(d) < kDepthSlack) {
                        keptBy[std::size_t(thread)].push_back(g);
                        return;
                    }
                }
        });
    // Per cloud, in ascending order.
    std::vector<std::uint32_t> kept;
    for (const auto& part : keptBy) kept.insert(kept.end(), part.begin(), part.end());
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    std::vector<std::vector<std::uint32_t>> out(clouds.size());
    std::uint32_t first = 0;
    std::size_t k = 0;
    for (std::uint32_t g : kept) {
        while (g >= first + clouds[k].count) first += std::uint32_t(clouds[k++].count);
        out[k].push_back(g - first);
    }
    return out;
}

}  // namespace bde::view

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Per-pixel sample streams (private to render). Every pixel's stream depends only on the
// pixel and the scene seed, as pbrt's IndependentSampler does, so images do not depend on
// the thread count: random (PCG32), deterministic (a fixed regular pattern) and qmc
// (Halton with a per-pixel Cranley-Patterson rotation).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "bde/core/scene.h"

namespace bde::render::detail {

inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// O'Neill's PCG32 (XSH RR), the generator of pbrt-v4's RNG.
class Pcg32 {
  public:
    void seed(std::uint64_t stream, std::uint64_t state) {
        inc_ = (stream << 1u) | 1u;
        state_ = 0;
        next();
        state_ += state;
        next();
    }
    std::uint32_t next() {
        const std::uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        const std::uint32_t shifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
        const std::uint32_t rot = std::uint32_t(old >> 59u);
        return (shifted >> rot) | (shifted << ((~rot + 1u) & 31));
    }
    float uniform() { return float(next() >> 8) * 0x1p-24f; }  // [0, 1)

  private:
    std::uint64_t state_ = 0, inc_ = 1;
};

class PixelSampler {
  public:
    static constexpr int kQmcDimensions = 32;

    PixelSampler(RenderSettings::Sampler kind, std::uint64_t seed, std::uint64_t pixel, int samples)
        : kind_(kind),
          samples_(samples),
          pixelHash_(splitmix64(seed * 0x2545F4914F6CDD1Dull ^ splitmix64(pixel))) {
        rng_.seed(pixelHash_, splitmix64(pixelHash_));
    }
    /// Starts sample `index` of the pixel: dimensions count from 0 again.
    void startSample(int index) {
        index_ = index;
        dimension_ = 0;
    }
    /// The next dimension of the current sample, in [0, 1).
    float next() {
        const int d = dimension_++;
        switch (kind_) {
            case RenderSettings::Sampler::Random:
                return rng_.uniform();
            case RenderSettings::Sampler::Qmc: {
                if (d >= kQmcDimensions) return rng_.uniform();
                float u = radicalInverse(d, std::uint64_t(index_)) + rotation(d);
                return u >= 1.0f ? u - 1.0f : u;
            }
            case RenderSettings::Sampler::Deterministic: {
                // A fixed regular pattern, the same in every pixel: the first two
                // dimensions (the position in the pixel) on a square grid, the others on
                // N regular steps visited with a prime stride.
                const int side = std::max(1, int(std::ceil(std::sqrt(double(samples_)))));
                if (d == 0) return (float(index_ % side) + 0.5f) / float(side);
                if (d == 1) return (float((index_ / side) % side) + 0.5f) / float(side);
                const std::uint64_t j =
                    (std::uint64_t(index_) * 7919u + std::uint64_t(d) * 104729u) %
                    std::uint64_t(samples_);
                return (float(j) + 0.5f) / float(samples_);
            }
        }
        return 0.0f;
    }

  private:
    static constexpr std::uint64_t kPrimes[kQmcDimensions] = {
        2,  3,  5,  7,  11, 13, 17, 19, 23, 29,  31,  37,  41,  43,  47,  53,
        59, 61, 67, 71, 73, 79, 83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
    static float radicalInverse(int d, std::uint64_t i) {
        const std::uint64_t base = kPrimes[d];
        const double inv = 1.0 / double(base);
        double f = inv, r = 0;
        while (i > 0) {
            r += double(i % base) * f;
            i /= base;
            f *= inv;
        }
        return float(std::min(r, 0.99999994));
    }
    float rotation(int d) const {
        return float(splitmix64(pixelHash_ + std::uint64_t(d) * 0x9E3779B97F4A7C15ull) >> 40) *
               0x1p-24f;
    }

    RenderSettings::Sampler kind_;
    int samples_;
    std::uint64_t pixelHash_;
    Pcg32 rng_;
    int index_ = 0, dimension_ = 0;
};

}  // namespace bde::render::detail

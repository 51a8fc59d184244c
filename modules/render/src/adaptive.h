// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Adaptive sampling (private to render): the thesis's "adaptive" sampler (9.3.5) as a
// noise threshold in the manner of Cycles'. A pixel's samples stop once at least
// min_samples are taken and the relative standard error of its mean luminance,
// sqrt(var / n) / max(mean, kDarkFloor), is below noise_threshold; otherwise it runs to
// `samples`. The estimate uses only the pixel's own samples, which depend only on the
// pixel and the seed, so where a pixel stops does not depend on the thread count. (The
// thesis's alternative, subdividing a pixel where neighbouring samples differ, needs
// sample positions that the path sampler does not keep; per-pixel variance is the
// criterion Cycles' adaptive sampling is built on.)

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "bde/core/scene.h"

namespace bde::render::detail {

class PixelConvergence {
  public:
    /// Luminance below this counts as this dark: black pixels stop on an absolute error.
    static constexpr double kDarkFloor = 1e-3;

    explicit PixelConvergence(const RenderSettings& rs)
        : adaptive_(rs.adaptive && rs.illumination == RenderSettings::Illumination::MonteCarlo),
          threshold_(rs.noiseThreshold),
          minSamples_(rs.minSamples) {}

    /// Adds one sample's radiance; true when the pixel has converged and may stop.
    bool add(const Eigen::Vector3f& radiance) {
        // Welford's running mean and variance of the luminance (Rec. 709 weights).
        const double y = 0.2126 * radiance.x() + 0.7152 * radiance.y() + 0.0722 * radiance.z();
        ++n_;
        const double delta = y - mean_;
        mean_ += delta / double(n_);
        m2_ += delta * (y - mean_);
        if (!adaptive_ || n_ < std::max(minSamples_, 2)) return false;
        return std::sqrt(varianceOfMean()) < threshold_ * std::max(std::abs(mean_), kDarkFloor);
    }

    /// The variance of the mean luminance so far: the sample variance over n (0 below two
    /// samples).
    double varianceOfMean() const { return n_ > 1 ? m2_ / double(n_ - 1) / double(n_) : 0.0; }

  private:
    bool adaptive_;
    double threshold_;
    int minSamples_;
    int n_ = 0;
    double mean_ = 0, m2_ = 0;
};

}  // namespace bde::render::detail

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An edge-avoiding denoiser for Monte Carlo renders, on the CPU without learned models:
// the a-trous wavelet filter of Dammertz et al. 2010 ("Edge-avoiding a-trous wavelet
// transform for fast global illumination filtering") with the variance-guided luminance
// weight of Schied et al. 2017 (SVGF, its spatial part), applied to the demodulated
// image (radiance / first-hit albedo), so that texture and albedo edges are kept exactly
// and only the lighting is smoothed; the emission the camera sees directly is set aside
// and added back unfiltered. Guided by the passes: albedo, normal, depth and the variance
// of each pixel's mean.

#include "bde/core/image.h"

namespace bde::render {

struct DenoiseOptions {
    int iterations = 5;        ///< a-trous levels: steps 1, 2, 4, ... (a 5 x 5 B3 kernel each)
    float sigmaLuminance = 4;  ///< luminance weight: exp(-|l_p - l_q| / (s sqrt(var_p)))
    float normalPower = 128;   ///< normal weight: max(0, n_p . n_q)^s
    float sigmaDepth = 0.02f;  ///< depth weight: exp(-|z_p - z_q| / (s z_p step))
};

/// The denoised image. `passes` must hold albedo, normal, depth and variance of `noisy`'s
/// size (renderImage fills them; emission too, else none is assumed); pixels that saw nothing
/// (depth kNoDepth) are copied and never mixed into others. Deterministic; OpenMP over rows.
Image denoise(const Image& noisy, const ImagePasses& passes, const DenoiseOptions& options = {});

}  // namespace bde::render

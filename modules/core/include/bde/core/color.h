// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// sRGB transfer functions (IEC 61966-2-1): point colours are stored sRGB-encoded, the
// renderer works in linear RGB, PNG output is encoded again.

#include <algorithm>
#include <cmath>

namespace bde {

/// Linear [0, 1] (clamped) to sRGB-encoded [0, 1].
inline float linearToSrgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

/// sRGB-encoded [0, 1] to linear.
inline float srgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

}  // namespace bde

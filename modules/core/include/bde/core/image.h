// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A linear RGB float image (what the renderer makes and io writes as PFM or PNG), and an
// 8-bit sRGB one (what a screenshot is).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bde {

/// Row-major, top row first, 3 floats per pixel (linear radiance, unclamped).
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgb;

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3, 0.0f) {}
    float* pixel(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
    const float* pixel(int x, int y) const { return rgb.data() + 3 * (std::size_t(y) * width + x); }
};

/// Row-major, top row first, 3 bytes per pixel of 8-bit sRGB.
struct Image8 {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;

    Image8() = default;
    Image8(int w, int h) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3, 0) {}
    unsigned char* pixel(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
    const unsigned char* pixel(int x, int y) const {
        return rgb.data() + 3 * (std::size_t(y) * width + x);
    }
};

/// The pixels [x0, x1) x [y0, y1) of a larger image: a crop, or one part of a render
/// split among several processes.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool operator==(const PixelRect& o) const {
        return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
    }
};

/// Part `index` of `count` (0 <= index < count <= height) of a width x height image:
/// bands of whole rows, top to bottom, their heights differing by at most one row.
PixelRect imageBand(int width, int height, int index, int count);

/// The first-hit passes of a render, the inputs compositors and denoisers take, each
/// width x height row-major like the image; an empty pass was not asked for. Per pixel:
/// the mean over its samples of the first hit's diffuse albedo (linear) and shading
/// normal (world space, facing the camera; a sample that misses adds 0), the mean
/// distance along the camera ray of the samples that hit (kNoDepth when none did), the
/// number of samples taken, and the variance of the pixel's mean luminance (the sample
/// variance over n, exposure applied; 0 with one sample), which guides the denoiser, and
/// the emission the first hits show (exposure applied), which it leaves unfiltered.
struct ImagePasses {
    static constexpr float kNoDepth = 1e10f;  // as Cycles' depth pass for the background
    Image albedo, normal;
    std::vector<float> depth;
    std::vector<std::uint32_t> samples;
    std::vector<float> variance;
    Image emission;
    Image noisy;  ///< a denoised render's estimate before denoising (else empty)
};

/// Copies `part` into `whole` with its top left pixel at (x0, y0); it must lie inside.
void pasteImage(Image& whole, const Image& part, int x0, int y0);

/// Copies the passes of `part` that both hold into `whole` (an image `wholeWidth` wide) at
/// `where`, the part's rectangle.
void pastePasses(ImagePasses& whole, int wholeWidth, const ImagePasses& part,
                 const PixelRect& where);

/// The passes' names, as the scene's `passes`, bde-render's --passes, the EXR's layers and
/// the Python module spell them.
inline const std::vector<std::string>& passNames() {
    static const std::vector<std::string> names = {"albedo",   "normal",   "depth", "samples",
                                                   "variance", "emission", "noisy"};
    return names;
}

/// The passes of `all` that `names` asks for; the others are left empty.
ImagePasses selectPasses(ImagePasses all, const std::vector<std::string>& names);

}  // namespace bde

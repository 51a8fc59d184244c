// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/image.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace bde {

ImagePasses selectPasses(ImagePasses all, const std::vector<std::string>& names) {
    const auto wanted = [&](const char* name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    ImagePasses out;
    if (wanted("albedo")) out.albedo = std::move(all.albedo);
    if (wanted("normal")) out.normal = std::move(all.normal);
    if (wanted("depth")) out.depth = std::move(all.depth);
    if (wanted("samples")) out.samples = std::move(all.samples);
    if (wanted("variance")) out.variance = std::move(all.variance);
    if (wanted("emission")) out.emission = std::move(all.emission);
    if (wanted("noisy")) out.noisy = std::move(all.noisy);
    return out;
}

PixelRect imageBand(int width, int height, int index, int count) {
    const auto row = [&](int i) { return int(std::int64_t(height) * i / count); };
    return {0, row(index), width, row(index + 1)};
}

namespace {

// Rows of `part` (w values per pixel) into `whole` at `where`.
template <class T>
void pasteRows(std::vector<T>& whole, int wholeWidth, const std::vector<T>& part,
               const PixelRect& where, int values) {
    if (whole.empty() || part.empty()) return;
    const std::size_t rowValues = std::size_t(where.width()) * values;
    for (int y = 0; y < where.height(); ++y)
        std::copy_n(part.begin() + std::ptrdiff_t(y * rowValues), rowValues,
                    whole.begin() + std::ptrdiff_t((std::size_t(where.y0 + y) * wholeWidth +
                                                    std::size_t(where.x0)) *
                                                   values));
}

}  // namespace

void pasteImage(Image& whole, const Image& part, int x0, int y0) {
    pasteRows(whole.rgb, whole.width, part.rgb, {x0, y0, x0 + part.width, y0 + part.height}, 3);
}

void pastePasses(ImagePasses& whole, int w, const ImagePasses& part, const PixelRect& where) {
    pasteImage(whole.albedo, part.albedo, where.x0, where.y0);
    pasteImage(whole.normal, part.normal, where.x0, where.y0);
    pasteImage(whole.emission, part.emission, where.x0, where.y0);
    pasteImage(whole.noisy, part.noisy, where.x0, where.y0);
    pasteRows(whole.depth, w, part.depth, where, 1);
    pasteRows(whole.samples, w, part.samples, where, 1);
    pasteRows(whole.variance, w, part.variance, where, 1);
}

}  // namespace bde

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/image.h"

#include <algorithm>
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

}  // namespace bde

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Why a render may come out black, said before and after it instead of a silent exit 0:
// hard illumination with nothing to light it, no surfel in front of the camera, every
// pixel black. Each warning is one line for the tools to print.

#include <string>
#include <vector>

#include "bde/core/image.h"
#include "bde/core/scene.h"
#include "bde/render/render_scene.h"

namespace bde::render {

/// What in the built scene and its description will make a black or empty image.
std::vector<std::string> sceneWarnings(const RenderScene& scene, const SceneDesc& desc);

/// "every pixel is black" when nothing in the image is above zero; else nothing.
std::vector<std::string> imageWarnings(const Image& image);

}  // namespace bde::render

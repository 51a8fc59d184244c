// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-render --init: a complete, commented scene file for some clouds that renders a good
// first picture as it is.

#include <string>
#include <vector>

namespace bde::tool {

/// The scene XML: the clouds (paths as given), the camera that frames them written out as
/// numbers (render::frameCamera), one point light above and beside the camera, and every
/// <render> setting at its default with a line on what it does. `image` is the output.
/// Throws InputError for a cloud that cannot be read or has no points.
std::string initialScene(const std::vector<std::string>& clouds, const std::string& image);

}  // namespace bde::tool

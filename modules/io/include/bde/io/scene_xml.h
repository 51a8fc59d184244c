// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene file (docs/scene-xml.md): the thesis's attribute names and BDE's extensions,
// read with tinyxml2 into a SceneDesc. Unknown elements or attributes, bad numbers and
// missing files are errors naming the XML file, the line and the attribute (warnings
// with strict="false" on <scene>).

#include <string>
#include <vector>

#include "bde/core/scene.h"

namespace bde::io {

/// Reads a scene file. Relative paths are resolved against the file's folder. Throws
/// InputError for anything malformed.
SceneDesc readScene(const std::string& path);

/// Point lights from a light file (l_path): one per line, "x y z" (intensity 1 1 1) or
/// "x y z r g b"; blank lines and '#' comments skipped.
std::vector<PointLight> readLightFile(const std::string& path);

}  // namespace bde::io

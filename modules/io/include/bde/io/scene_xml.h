// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene file (docs/scene-xml.md): the thesis's attribute names and BDE's extensions,
// read with tinyxml2 into a SceneDesc. Unknown elements or attributes, bad numbers and
// missing files are errors naming the XML file, the line and the attribute (warnings
// with strict="false" on <scene>).

#include <string>
#include <string_view>
#include <vector>

#include "bde/core/scene.h"

namespace bde::io {

/// Reads a scene file. Relative paths are resolved against the file's folder. Throws
/// InputError for anything malformed.
SceneDesc readScene(const std::string& path);

/// readScene on the file's bytes: `path` names it in messages, and relative paths in it
/// resolve against its folder (the files they name are still read from disk).
SceneDesc readSceneFromMemory(std::string_view xml, const std::string& path);

/// Point lights from a light file (l_path): one per line, "x y z" (intensity 1 1 1) or
/// "x y z r g b"; blank lines and '#' comments skipped.
std::vector<PointLight> readLightFile(const std::string& path);

/// readLightFile on the file's bytes (`name` for messages). Positions and intensities
/// must be finite.
std::vector<PointLight> readLightsFromMemory(std::string_view text, const std::string& name);

}  // namespace bde::io

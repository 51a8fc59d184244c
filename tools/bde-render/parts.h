// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A render split among processes: bde-render --crop or --tile renders one part of the
// image into an OpenEXR file (its pixels placed by the data window, every pass, and what
// the whole render needs to finish: its fingerprint, the passes and denoising it asked
// for); bde-render --merge assembles the parts, denoises when asked, and writes the image
// the whole render would have written, bit for bit (every pixel's samples depend only on
// the pixel and the seed).

#include <string>
#include <vector>

#include "bde/core/image.h"
#include "bde/core/point_cloud.h"
#include "bde/core/scene.h"

namespace bde::tool {

/// What a part records of the render it belongs to.
struct PartSettings {
    std::string fingerprint;          ///< the scene and settings: equal for one render's parts
    std::vector<std::string> passes;  ///< the passes the finished image carries
    bool denoise = false;             ///< denoise the assembled image
    bool half = false;                ///< an .exr finished image in half floats
};

/// The fingerprint of a render: the scene file's bytes, the settings given beside it, the
/// lights as read (a light file's too), and what the scene's clouds bring to the image
/// (their points, normals, colours, radii, origins, and a BDE cloud's objects with their
/// transforms and materials, in the scene's order): parts rendered after any of them
/// changed are parts of another render.
std::string renderFingerprint(std::string_view sceneXml, const std::string& settings,
                              const std::vector<PointLight>& lights,
                              const std::vector<PointCloud>& clouds);

/// "I/N": part I (0 <= I < N) of N bands of rows (bde::imageBand). UsageError otherwise.
PixelRect parseTile(const std::string& text, int width, int height);

/// "x0,y0,x1,y1": the pixels [x0, x1) x [y0, y1). UsageError for other text.
PixelRect parseCrop(const std::string& text);

/// Writes one part: `image` and `passes` are the pixels `where` of a width x height image.
void writePart(const Image& image, const ImagePasses& passes, int width, int height,
               const PixelRect& where, const PartSettings& settings, const std::string& path);

/// The whole image assembled from its parts (denoised when the render asked for it, the
/// noisy estimate then in passes.noisy) and the settings they share. InputError naming
/// the file for a part that is not one, belongs to another render, or overlaps another;
/// naming the first pixel that no part covers.
struct MergedImage {
    Image image;
    ImagePasses passes;
    PartSettings settings;
};
MergedImage mergeParts(const std::vector<std::string>& paths);

}  // namespace bde::tool

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Images out (and back in, for tests and tools): PFM keeps linear float radiance; PNG is
// 8-bit sRGB of clamp(value, 0, 1); OpenEXR keeps linear half or float radiance with the
// render's passes as extra channels. All are written atomically.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bde/core/image.h"

namespace bde::io {

/// Writes a PFM (little-endian "PF" colour file, rows bottom to top as the format wants).
void writePfm(const Image& image, const std::string& path);

/// Reads a PFM written by writePfm or another tool (either byte order). Throws InputError.
Image readPfm(const std::string& path);
/// readPfm of a file's bytes in memory (`path` names it in errors).
Image readPfmFromMemory(std::string_view bytes, const std::string& path);

/// Writes an 8-bit sRGB PNG of the clamped image through libpng.
void writePng(const Image& image, const std::string& path);

/// Writes an 8-bit sRGB image (a screenshot, say) as PNG, as it is.
void writePng(const Image8& image, const std::string& path);

/// Reads a PNG as 8-bit sRGB (grey, palette and alpha expanded or dropped, 16-bit reduced).
/// Throws InputError naming the file.
Image8 readPng(const std::string& path);

/// Writes an OpenEXR file (ZIP compressed, scanlines): the image as channels R G B and
/// the passes present as albedo.R albedo.G albedo.B, normal.X normal.Y normal.Z, noisy.R
/// noisy.G noisy.B, Z (depth), samples.V and variance.V: the "pass.channel" names that
/// compositors and denoisers read (Blender's compositor shows them as the Image node's
/// Depth, albedo, normal, ... outputs). `half`: 16-bit floats for colour, albedo, normal
/// and noisy (depth, the sample count and the variance stay 32-bit float).
///
/// With `placement`, the image is the part `placement->window` of a larger image of
/// placement->width x height: OpenEXR's data window inside its display window, the
/// standard way a crop is stored (compositors place it), and `placement->attributes` are
/// written as string attributes of the header.
struct ExrPlacement {
    int width = 0, height = 0;  ///< the display window: the whole image
    PixelRect window;           ///< the data window: where the image lies in it
    std::map<std::string, std::string> attributes;
    std::vector<std::string> channels = {};  ///< as read: the header's channel names
};
void writeExr(const Image& image, const ImagePasses& passes, const std::string& path,
              bool half = false, const ExrPlacement* placement = nullptr);

/// Every channel of an OpenEXR file as float, by name (for tests and tools), and where
/// the pixels lie in the display window, with the header's string attributes. Throws
/// InputError naming the file for anything OpenEXR cannot read.
struct ExrChannels {
    int width = 0, height = 0;                           ///< of the data window
    std::map<std::string, std::vector<float>> channels;  ///< row-major, top row first
    std::map<std::string, bool> isHalf;                  ///< the channel's stored type
    ExrPlacement placement;  ///< display window size, data window, string attributes
};
ExrChannels readExr(const std::string& path);
/// readExr of a file's bytes in memory (`path` names it in errors). A header claiming more
/// than the file holds (an attribute's value, or a data window or a block of its lines
/// bigger than the file could hold compressed) is refused before anything of that size is
/// allocated, and so is a multi-part file (one part is read).
ExrChannels readExrFromMemory(std::string_view bytes, const std::string& path);
/// The placement of an OpenEXR file from its header alone (no pixel read or allocated),
/// refusing as readExr does a data window the file cannot hold.
ExrPlacement readExrPlacement(const std::string& path);
/// readExrPlacement of a file's bytes in memory.
ExrPlacement readExrPlacementFromMemory(std::string_view bytes, const std::string& path);

/// Writes PFM, PNG or OpenEXR (no passes) by the path's extension (.pfm, .png, .exr);
/// UsageError for others.
void writeImage(const Image& image, const std::string& path);

}  // namespace bde::io

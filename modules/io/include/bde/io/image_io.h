// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Images out (and PFM back in, for tests and tools): PFM keeps linear float radiance;
// PNG is 8-bit sRGB of clamp(value, 0, 1). Both are written atomically.

#include <string>

#include "bde/core/image.h"

namespace bde::io {

/// Writes a PFM (little-endian "PF" colour file, rows bottom to top as the format wants).
void writePfm(const Image& image, const std::string& path);

/// Reads a PFM written by writePfm or another tool (either byte order). Throws InputError.
Image readPfm(const std::string& path);

/// Writes an 8-bit sRGB PNG of the clamped image through libpng.
void writePng(const Image& image, const std::string& path);

/// Writes an 8-bit sRGB image (a screenshot, say) as PNG, as it is.
void writePng(const Image8& image, const std::string& path);

/// Reads a PNG as 8-bit sRGB (grey, palette and alpha expanded or dropped, 16-bit reduced).
/// Throws InputError naming the file.
Image8 readPng(const std::string& path);

/// Writes PFM or PNG by the path's extension (.pfm, .png); UsageError for others.
void writeImage(const Image& image, const std::string& path);

}  // namespace bde::io

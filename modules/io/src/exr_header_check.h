// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The checks an EXR file passes before OpenEXR 3.1 opens it: that library allocates what a
// header claims (an attribute's size, a preview's pixels, a string vector's strings, a
// block of scanlines or a tile as wide as the data window) before it can know that the
// file does not hold it.

#include <string>
#include <string_view>

#include <OpenEXR/ImfHeader.h>

namespace bde::io {

/// The header of the EXR file `bytes`, refused (InputError naming `path`, and the
/// attribute and its byte offset where one is at fault) before OpenEXR allocates what it
/// claims: a file of several parts (BDE reads one); an attribute whose value needs more
/// bytes than follow it, or whose declared size is not the size its type takes (OpenEXR
/// reads a known type by its layout, so a wrong size puts the next attribute elsewhere);
/// an idmanifest, which OpenEXR 3.1 misreads; a data window, or one block of it as
/// OpenEXR decodes it (lines of the window's width, 1 to 256 at a time by the
/// compression, or one tile), needing more bytes than the file could hold compressed.
/// An image OpenEXR opens after this allocates no more than about 2048 bytes per byte
/// of file.
Imf::Header readCheckedExrHeader(std::string_view bytes, const std::string& path);

}  // namespace bde::io

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The checks an EXR file passes before OpenEXR 3.1 opens it: that library allocates what a
// header claims (an attribute's size, a preview's pixels, a string vector's strings, a
// block of scanlines or a tile as wide as the data window) before it can know that the
// file does not hold it.
#ifndef BDE_IO_EXR_HEADER_CHECK_H
#define BDE_IO_EXR_HEADER_CHECK_H

#include <string>
#include <string_view>

#include <OpenEXR/ImfHeader.h>

namespace bde::io {

// Walks the header attributes of `bytes` as OpenEXR reads them and refuses, naming the
// attribute and its byte offset in `path`, one whose value needs more bytes than follow it
// or whose declared size is not the size its type takes (OpenEXR reads a known type by
// its layout, not by the size declared, so a wrong size puts the next attribute elsewhere).
// Says nothing of a header it cannot walk: OpenEXR's own error then says what is wrong.
void checkExrHeader(std::string_view bytes, const std::string& path);

/// The header of the EXR file `bytes`, walked by checkExrHeader, then read by OpenEXR
/// and refused (InputError naming `path`) when it is of several parts (BDE reads one),
/// or its data window, or one block of it as OpenEXR decodes it (lines of the window's
/// width, 1 to 256 at a time by the compression, or one tile), needs more bytes than the
/// file could hold compressed. An image OpenEXR opens after this allocates no more than
/// about 2048 bytes per byte of file.
Imf::Header readCheckedExrHeader(std::string_view bytes, const std::string& path);

}  // namespace bde::io

#endif  // BDE_IO_EXR_HEADER_CHECK_H

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// An EXR header walked as OpenEXR 3.1's Header::readFrom walks it, then read by OpenEXR
// and checked against the file's size. The layout (the OpenEXR file layout document):
// magic and version, then attributes of name\0 type\0 size value, ended by an empty name
// (a multi-part file, which BDE refuses, has several such headers).
#include "exr_header_check.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfTileDescription.h>
#include <OpenEXR/ImfVersion.h>

#include "bde/core/error.h"

namespace bde::io {
namespace {

// The bytes a value of each fixed-layout type takes, which OpenEXR reads whatever size
// the attribute declares (the file layout document's attribute types).
struct FixedType {
    std::string_view name;
    std::int64_t bytes;
};
constexpr FixedType kFixedTypes[] = {{"box2i", 16},
                                     {"box2f", 16},
                                     {"chromaticities", 32},
                                     {"compression", 1},
                                     {"deepImageState", 1},
                                     {"double", 8},
                                     {"envmap", 1},
                                     {"float", 4},
                                     {"int", 4},
                                     {"keycode", 28},
                                     {"lineOrder", 1},
                                     {"m33f", 36},
                                     {"m33d", 72},
                                     {"m44f", 64},
                                     {"m44d", 128},
                                     {"rational", 8},
                                     {"tiledesc", 9},
                                     {"timecode", 8},
                                     {"v2i", 8},
                                     {"v2f", 8},
                                     {"v2d", 16},
                                     {"v3i", 12},
                                     {"v3f", 12},
                                     {"v3d", 24}};

// The header's bytes read forward from `at`; a read past the end gives nothing.
struct HeaderCursor {
    std::string_view bytes;
    std::size_t at = 8;  // past the magic number and version

    bool atEnd() const { return at >= bytes.size(); }
    // A null-terminated name; empty when none ends before the file does.
    std::string_view text() {
        const std::size_t end = bytes.find('\0', at);
        if (end == std::string_view::npos) return {};
        const std::string_view s = bytes.substr(at, end - at);
        at = end + 1;
        return s;
    }
    bool int32(std::int32_t& value) {
        if (bytes.size() - at < 4) return false;
        std::memcpy(&value, bytes.data() + at, 4);  // little-endian, as EXR and x86-64
        at += 4;
        return true;
    }
};

// The bytes a channel list takes: per channel its name, then pixel type, pLinear and
// three reserved bytes, x and y sampling (16 bytes); an empty name ends it. -1 when the
// file ends first.
std::int64_t channelListBytes(std::string_view value) {
    HeaderCursor c{value, 0};
    for (;;) {
        const std::size_t start = c.at;
        const std::string_view name = c.text();
        if (c.at == start) return -1;  // no name ends
        if (name.empty()) return std::int64_t(c.at);
        if (value.size() - c.at < 16) return -1;
        c.at += 16;
    }
}

// The bytes a string vector takes, read as OpenEXR reads it (strings of a 4-byte size,
// while fewer than `declared` bytes are read); -1 when a string's size is negative or
// runs past the declared size (OpenEXR would allocate it first).
std::int64_t stringVectorBytes(std::string_view value, std::int64_t declared) {
    HeaderCursor c{value.substr(0, std::size_t(declared)), 0};
    while (std::int64_t(c.at) < declared) {
        std::int32_t size;
        if (!c.int32(size) || size < 0 || std::size_t(size) > c.bytes.size() - c.at) return -1;
        c.at += std::size_t(size);
    }
    return std::int64_t(c.at);
}

// The bytes the value of `type` takes as OpenEXR reads it, given its declared size and
// the file's bytes from the value on (at least `declared` of them); -1 when it cannot be
// read so.
std::int64_t valueBytes(std::string_view type, std::string_view value, std::int64_t declared) {
    for (const FixedType& t : kFixedTypes)
        if (type == t.name) return t.bytes;
    if (type == "chlist") return channelListBytes(value);
    if (type == "stringvector") return stringVectorBytes(value, declared);
    if (type == "preview") {  // width and height, then 4 bytes a pixel
        std::uint32_t side[2];
        if (declared < 8) return -1;
        std::memcpy(side, value.data(), 8);
        const std::uint64_t pixels = std::uint64_t(side[0]) * side[1];
        return pixels > std::uint64_t(declared) / 4 ? -1 : 8 + 4 * std::int64_t(pixels);
    }
    if (type == "floatvector") return declared - declared % 4;
    return declared;  // strings and types OpenEXR does not know: their declared bytes
}

constexpr std::uint32_t kMultipart = 0x1000;  // the version field's multi-part flag

// At most this many bytes of pixels per byte of file: deflate's limit is 1032 to 1 (ZIP,
// and DWA, PXR24 after it), RLE's 64 to 1, PIZ's and B44's below those. A data window
// needing more than the file can hold, compressed, is refused before it is allocated.
constexpr double kMostExpansion = 2048;
// Bytes a file of any size may ask for beyond that: a data window's (so that a tiny file
// is not refused for its header's own bytes), and one block's (a crop one pixel high and
// 16384 wide still decodes 16 of its lines at a time under ZIP).
constexpr double kWindowSlack = 1 << 20, kBlockSlack = 64 << 20;

// Scanlines OpenEXR decodes at once under each compression (the file layout document).
int linesPerBlock(Imf::Compression c) {
    switch (c) {
        case Imf::ZIP_COMPRESSION:
        case Imf::PXR24_COMPRESSION:
            return 16;
        case Imf::PIZ_COMPRESSION:
        case Imf::B44_COMPRESSION:
        case Imf::B44A_COMPRESSION:
        case Imf::DWAA_COMPRESSION:
            return 32;
        case Imf::DWAB_COMPRESSION:
            return 256;
        default:
            return 1;
    }
}

// A count held as a double (a forged one can pass any integer type), in digits.
std::string digits(double count) {
    char text[400];
    std::snprintf(text, sizeof text, "%.0f", count);
    return text;
}

// Refuses `pixels` of the header's channels needing more than `fileBytes` can justify.
void checkFits(const Imf::Header& header, double pixels, double slack, std::size_t fileBytes,
               const std::string& what, const std::string& path) {
    double perPixel = 0;
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c)
        perPixel += c.channel().type == Imf::HALF ? 2 : 4;
    // A file of no channels counts a byte a pixel: its window is still what a reader sizes.
    const double stored = pixels * std::max(perPixel, 1.0);
    if (stored > kMostExpansion * double(fileBytes) + slack)
        throw InputError(ErrorLocation{path, -1, -1, "dataWindow"},
                         what + digits(pixels) + " pixels need " + digits(stored) +
                             " bytes, more than a file of " + std::to_string(fileBytes) +
                             " bytes holds compressed");
}

// The data window and one decoded block of `header` against the file's size.
void checkDataFits(const Imf::Header& header, std::size_t fileBytes, const std::string& path) {
    const Imath::Box2i w = header.dataWindow();
    // As doubles: a forged window's sides overflow int (OpenEXR refuses it later).
    const double width = double(w.max.x) - w.min.x + 1, height = double(w.max.y) - w.min.y + 1;
    if (!(width >= 1 && height >= 1)) return;  // OpenEXR says what is wrong
    checkFits(header, width * height, kWindowSlack, fileBytes, "its ", path);
    const double block = header.hasTileDescription() ? double(header.tileDescription().xSize) *
                                                           header.tileDescription().ySize
                                                     : width * linesPerBlock(header.compression());
    checkFits(header, block, kBlockSlack, fileBytes,
              "one block it decodes at once (lines or a tile): its ", path);
}

// Walks the attributes of the one header of `bytes` as OpenEXR reads them, refusing,
// naming the attribute and its byte offset, one whose value needs more bytes than follow
// it or whose declared size is not the size its type takes (OpenEXR reads a known type by
// its layout, not by the size declared, so a wrong size puts the next attribute
// elsewhere). Returns where the header ends: the whole file for one that does not end,
// which OpenEXR's own error then describes.
std::size_t checkAttributes(std::string_view bytes, const std::string& path) {
    HeaderCursor c{bytes};
    while (!c.atEnd()) {
        const std::string_view name = c.text();
        if (name.empty()) return c.at;  // the empty name that ends the header
        const std::string_view type = c.text();
        std::int32_t size;
        if (!c.int32(size)) break;
        const ErrorLocation where{path, -1, long(c.at - 4), std::string(name)};
        const std::size_t left = bytes.size() - c.at;
        if (size < 0 || std::size_t(size) > left)
            throw InputError(where, "the header attribute claims " + std::to_string(size) +
                                        " bytes, the file holds " + std::to_string(left) +
                                        " after it");
        // OpenEXR 3.1 reads an 8-byte size, then the declared size less 4: always 4 bytes
        // past the value, so no file with one is read right.
        if (type == "idmanifest")
            throw InputError(where,
                             "an idmanifest attribute, which this OpenEXR (3.1) reads "
                             "past its value: expected none");
        const std::int64_t taken = valueBytes(type, bytes.substr(c.at), size);
        if (taken != size)
            throw InputError(where, "the header attribute of type " + std::string(type) +
                                        " claims " + std::to_string(size) +
                                        " bytes, its value takes " +
                                        (taken < 0 ? "more than that" : std::to_string(taken)));
        c.at += std::size_t(size);
    }
    return bytes.size();
}

}  // namespace

Imf::Header readCheckedExrHeader(std::string_view bytes, const std::string& path) {
    if (bytes.size() < 8 || !Imf::isImfMagic(bytes.data()))
        throw InputError(inFile(path), "not an OpenEXR file: expected its magic number");
    int version;
    std::memcpy(&version, bytes.data() + 4, 4);
    if (std::uint32_t(version) & kMultipart)
        throw InputError(inFile(path), "a multi-part OpenEXR file: expected one part");
    const std::size_t headerEnd = checkAttributes(bytes, path);
    Imf::Header header;
    try {
        Imf::StdISStream stream;
        stream.str(std::string(bytes.substr(0, headerEnd)));  // the header alone
        stream.seekg(8);                                      // past the magic number and version
        header.readFrom(stream, version);
        header.sanityCheck(header.hasTileDescription());
    } catch (const std::exception& e) {
        throw InputError(inFile(path), std::string("OpenEXR: ") + e.what());
    }
    checkDataFits(header, bytes.size(), path);
    return header;
}

}  // namespace bde::io

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// OpenEXR through Debian's libopenexr: scanline files encoded in memory (then written
// atomically, like every BDE output) and read back from memory.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>

#include "bde/core/error.h"
#include "bde/io/atomic_output.h"
#include "bde/io/file_util.h"
#include "bde/io/image_io.h"

#include "exr_header_check.h"

namespace bde::io {
namespace {

// One channel to write: its name and its values, row-major, as float or half.
struct Channel {
    std::string name;
    std::vector<float> values;
    bool half = false;
    std::vector<Imath::half> halves = {};
};

// Channel c of every pixel of an interleaved 3-channel image.
std::vector<float> component(const Image& image, int c) {
    std::vector<float> out(std::size_t(image.width) * image.height);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = image.rgb[3 * i + c];
    return out;
}

void addTriple(std::vector<Channel>& channels, const Image& image, const std::string& layer,
               const char* names, bool half) {
    if (image.rgb.empty()) return;
    for (int c = 0; c < 3; ++c) channels.push_back({layer + names[c], component(image, c), half});
}

std::vector<Channel> channelsOf(const Image& image, const ImagePasses& passes, bool half) {
    std::vector<Channel> channels;
    addTriple(channels, image, "", "RGB", half);
    addTriple(channels, passes.albedo, "albedo.", "RGB", half);
    addTriple(channels, passes.normal, "normal.", "XYZ", half);
    addTriple(channels, passes.emission, "emission.", "RGB", half);
    addTriple(channels, passes.noisy, "noisy.", "RGB", half);
    if (!passes.depth.empty()) channels.push_back({"Z", passes.depth});
    if (!passes.samples.empty())
        channels.push_back(
            {"samples.V", std::vector<float>(passes.samples.begin(), passes.samples.end())});
    if (!passes.variance.empty()) channels.push_back({"variance.V", passes.variance});
    const std::size_t n = std::size_t(image.width) * image.height;
    for (Channel& c : channels) {
        if (c.values.size() != n)
            throw InternalError("writeExr: the " + c.name + " pass is not the image's size");
        if (c.half) c.halves.assign(c.values.begin(), c.values.end());
    }
    return channels;
}

// The header of an image alone, or of a part placed in a larger one.
Imf::Header headerOf(const Image& image, const ExrPlacement* placement) {
    if (!placement) return Imf::Header(image.width, image.height);
    const PixelRect& w = placement->window;
    if (w.width() != image.width || w.height() != image.height)
        throw InternalError("writeExr: the data window is not the image's size");
    Imf::Header header(Imath::Box2i({0, 0}, {placement->width - 1, placement->height - 1}),
                       Imath::Box2i({w.x0, w.y0}, {w.x1 - 1, w.y1 - 1}));
    for (const auto& [name, value] : placement->attributes)
        header.insert(name, Imf::StringAttribute(value));
    return header;
}

// Where the file's pixels lie, and its string attributes.
// b - a (+ 1 for a window's size, `inclusive`) as an int; InputError beyond int's range
// (a forged window's corners near INT_MIN and INT_MAX).
int difference(int b, int a, bool inclusive, const std::string& path, const char* what) {
    const long long d = (long long)b - a + (inclusive ? 1 : 0);
    if (d < (inclusive ? 1 : INT_MIN) || d > INT_MAX)
        throw InputError(ErrorLocation{path, -1, -1, what},
                         "a window of corners " + std::to_string(a) + " and " + std::to_string(b) +
                             ", expected one of 1 to 2^31 - 1 pixels");
    return int(d);
}

ExrPlacement placementOf(const Imf::Header& header, const std::string& path) {
    ExrPlacement p;
    const Imath::Box2i display = header.displayWindow(), data = header.dataWindow();
    p.width = difference(display.max.x, display.min.x, true, path, "displayWindow");
    p.height = difference(display.max.y, display.min.y, true, path, "displayWindow");
    difference(data.max.x, data.min.x, true, path, "dataWindow");
    difference(data.max.y, data.min.y, true, path, "dataWindow");
    p.window = {difference(data.min.x, display.min.x, false, path, "dataWindow"),
                difference(data.min.y, display.min.y, false, path, "dataWindow"),
                difference(data.max.x, display.min.x, true, path, "dataWindow"),
                difference(data.max.y, display.min.y, true, path, "dataWindow")};
    for (auto a = header.begin(); a != header.end(); ++a)
        if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&a.attribute()))
            p.attributes[a.name()] = text->value();
    for (auto c = header.channels().begin(); c != header.channels().end(); ++c)
        p.channels.emplace_back(c.name());
    return p;
}

}  // namespace

void writeExr(const Image& image, const ImagePasses& passes, const std::string& path, bool half,
              const ExrPlacement* placement) {
    std::vector<Channel> channels = channelsOf(image, passes, half);
    std::string bytes;
    try {
        Imf::Header header = headerOf(image, placement);
        header.compression() = Imf::ZIP_COMPRESSION;
        Imf::FrameBuffer frame;
        for (Channel& c : channels) {
            const Imf::PixelType type = c.half ? Imf::HALF : Imf::FLOAT;
            header.channels().insert(c.name, Imf::Channel(type));
            char* base = c.half ? reinterpret_cast<char*>(c.halves.data())
                                : reinterpret_cast<char*>(c.values.data());
            const std::size_t size = c.half ? sizeof(Imath::half) : sizeof(float);
            // A slice's origin is pixel (0, 0) of the display window.
            const std::ptrdiff_t start =
                placement
                    ? std::ptrdiff_t(placement->window.y0) * image.width + placement->window.x0
                    : 0;
            frame.insert(c.name, Imf::Slice(type, base - start * std::ptrdiff_t(size), size,
                                            size * image.width));
        }
        Imf::StdOSStream stream;
        {
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(frame);
            file.writePixels(image.height);
        }  // the file's line offset table is written when it closes
        bytes = stream.str();
    } catch (const std::exception& e) {
        throw InternalError(path + ": OpenEXR: " + e.what());
    }
    writeFileAtomically(path, bytes);
}

ExrPlacement readExrPlacement(const std::string& path) {
    const FileBytes file = readFileOrStdin(path);
    return readExrPlacementFromMemory(file.view(), path);
}

ExrPlacement readExrPlacementFromMemory(std::string_view bytes, const std::string& path) {
    return placementOf(readCheckedExrHeader(bytes, path), path);
}

ExrChannels readExr(const std::string& path) {
    const FileBytes file = readFileOrStdin(path);
    return readExrFromMemory(file.view(), path);
}

ExrChannels readExrFromMemory(std::string_view bytes, const std::string& path) {
    readCheckedExrHeader(bytes, path);
    ExrChannels out;
    try {
        Imf::StdISStream stream;
        stream.str(std::string(bytes));
        Imf::InputFile input(stream);
        const Imath::Box2i window = input.header().dataWindow();
        out.placement = placementOf(input.header(), path);
        out.width = out.placement.window.width();
        out.height = out.placement.window.height();
        const std::size_t n = std::size_t(out.width) * std::size_t(out.height);
        Imf::FrameBuffer frame;
        for (auto c = input.header().channels().begin(); c != input.header().channels().end();
             ++c) {
            std::vector<float>& values = out.channels[c.name()];
            values.assign(n, 0.0f);
            out.isHalf[c.name()] = c.channel().type == Imf::HALF;
            // The slice's origin is pixel (0, 0) of the data window, which may not start at 0.
            char* origin = reinterpret_cast<char*>(values.data()) -
                           (std::ptrdiff_t(window.min.y) * out.width + window.min.x) *
                               std::ptrdiff_t(sizeof(float));
            frame.insert(c.name(), Imf::Slice(Imf::FLOAT, origin, sizeof(float),
                                              sizeof(float) * std::size_t(out.width)));
        }
        input.setFrameBuffer(frame);
        input.readPixels(window.min.y, window.max.y);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(inFile(path), std::string("OpenEXR: ") + e.what());
    }
    return out;
}

}  // namespace bde::io

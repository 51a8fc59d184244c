// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// OpenEXR through Debian's libopenexr: scanline files encoded in memory (then written
// atomically, like every BDE output) and read back from memory.
#include <cmath>
#include <exception>
#include <string>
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
ExrPlacement placementOf(const Imf::Header& header) {
    ExrPlacement p;
    const Imath::Box2i display = header.displayWindow(), data = header.dataWindow();
    p.width = display.max.x - display.min.x + 1;
    p.height = display.max.y - display.min.y + 1;
    p.window = {data.min.x - display.min.x, data.min.y - display.min.y,
                data.max.x - display.min.x + 1, data.max.y - display.min.y + 1};
    for (auto a = header.begin(); a != header.end(); ++a)
        if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&a.attribute()))
            p.attributes[a.name()] = text->value();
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
    FileBytes file = readFileOrStdin(path);
    try {
        Imf::StdISStream stream;
        stream.str(std::string(file.view()));
        Imf::InputFile input(stream);
        return placementOf(input.header());
    } catch (const std::exception& e) {
        throw InputError(inFile(path), std::string("OpenEXR: ") + e.what());
    }
}

ExrChannels readExr(const std::string& path) {
    FileBytes file = readFileOrStdin(path);
    ExrChannels out;
    try {
        Imf::StdISStream stream;
        stream.str(std::string(file.view()));
        Imf::InputFile input(stream);
        const Imath::Box2i window = input.header().dataWindow();
        out.width = window.max.x - window.min.x + 1;
        out.height = window.max.y - window.min.y + 1;
        out.placement = placementOf(input.header());
        const std::size_t n = std::size_t(out.width) * out.height;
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
    } catch (const std::exception& e) {
        throw InputError(inFile(path), std::string("OpenEXR: ") + e.what());
    }
    return out;
}

}  // namespace bde::io

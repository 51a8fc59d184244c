// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "parts.h"

#include <cstdint>
#include <cstdio>
#include <map>
#include <utility>

#include "bde/core/checksum.h"
#include "bde/core/error.h"
#include "bde/io/image_io.h"
#include "bde/render/denoise.h"

namespace bde::tool {
namespace {

// The header attributes a part carries beside its pixels.
constexpr const char* kFingerprint = "bde.render";
constexpr const char* kPasses = "bde.passes";
constexpr const char* kDenoise = "bde.denoise";
constexpr const char* kHalf = "bde.half";

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
    return out;
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        out.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

// Parses "a<sep>b<sep>..." into exactly `count` non-negative ints, or returns false.
bool parseInts(const std::string& text, char sep, int* values, int count) {
    std::size_t at = 0;
    for (int i = 0; i < count; ++i) {
        std::size_t end = i + 1 < count ? text.find(sep, at) : text.size();
        if (end == std::string::npos || end == at) return false;
        long long v = 0;
        for (std::size_t k = at; k < end; ++k) {
            if (text[k] < '0' || text[k] > '9' || v > 1000000000) return false;
            v = 10 * v + (text[k] - '0');
        }
        values[i] = int(v);
        at = end + 1;
    }
    return true;
}

// The part's colour or pass channels `layer` + names[c] as an interleaved image.
Image triple(const io::ExrChannels& exr, const std::string& path, const std::string& layer,
             const char* names) {
    Image out(exr.width, exr.height);
    for (int c = 0; c < 3; ++c) {
        const auto it = exr.channels.find(layer + names[c]);
        if (it == exr.channels.end())
            throw InputError(inFile(path), "expected the channel " + layer + names[c] +
                                               " that every part of a render holds");
        for (std::size_t i = 0; i < it->second.size(); ++i) out.rgb[3 * i + c] = it->second[i];
    }
    return out;
}

const std::vector<float>& single(const io::ExrChannels& exr, const std::string& path,
                                 const std::string& name) {
    const auto it = exr.channels.find(name);
    if (it == exr.channels.end())
        throw InputError(inFile(path),
                         "expected the channel " + name + " that every part of a render holds");
    return it->second;
}

// A part's passes (all that the renderer makes but the noisy estimate).
ImagePasses partPasses(const io::ExrChannels& exr, const std::string& path) {
    ImagePasses p;
    p.albedo = triple(exr, path, "albedo.", "RGB");
    p.normal = triple(exr, path, "normal.", "XYZ");
    p.emission = triple(exr, path, "emission.", "RGB");
    p.depth = single(exr, path, "Z");
    const std::vector<float>& samples = single(exr, path, "samples.V");
    p.samples.assign(samples.begin(), samples.end());
    p.variance = single(exr, path, "variance.V");
    return p;
}

ImagePasses wholePasses(int width, int height) {
    ImagePasses p;
    p.albedo = p.normal = p.emission = Image(width, height);
    p.depth.assign(std::size_t(width) * height, ImagePasses::kNoDepth);
    p.samples.assign(std::size_t(width) * height, 0);
    p.variance.assign(std::size_t(width) * height, 0.0f);
    return p;
}

PartSettings settingsOf(const std::map<std::string, std::string>& a) {
    PartSettings s;
    s.fingerprint = a.at(kFingerprint);
    const auto passes = a.find(kPasses);
    if (passes != a.end()) s.passes = split(passes->second);
    s.denoise = a.count(kDenoise) && a.at(kDenoise) == "true";
    s.half = a.count(kHalf) && a.at(kHalf) == "true";
    return s;
}

// Marks the part's pixels as `part`'s; InputError where another part has one.
void claimPixels(std::vector<int>& owner, int width, const PixelRect& w, int part,
                 const std::vector<std::string>& paths) {
    for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) {
            int& o = owner[std::size_t(y) * width + x];
            if (o)
                throw InputError(inFile(paths[part - 1]), "overlaps the part " + paths[o - 1] +
                                                              " at pixel (" + std::to_string(x) +
                                                              ", " + std::to_string(y) + ")");
            o = part;
        }
}

void expectCovered(const std::vector<int>& owner, int width, std::size_t parts) {
    std::size_t missing = 0, first = 0;
    for (std::size_t k = owner.size(); k-- > 0;)
        if (!owner[k]) ++missing, first = k;
    if (missing)
        throw InputError("the " + std::to_string(parts) + " parts do not cover pixel (" +
                         std::to_string(first % width) + ", " + std::to_string(first / width) +
                         ") nor " + std::to_string(missing - 1) +
                         " other pixels of the image: expected every part of the render");
}

}  // namespace

std::string renderFingerprint(std::string_view sceneXml, const std::string& settings,
                              const std::vector<PointCloud>& clouds) {
    std::uint64_t h = fnv1a(sceneXml.data(), sceneXml.size());
    for (const PointCloud& c : clouds) {
        const std::uint64_t size = c.size();
        h = fnv1aWords(&size, sizeof size, h);
        h = fnv1aWords(c.positions.data(), c.positions.size() * sizeof(float), h);
        h = fnv1aWords(c.normals.data(), c.normals.size() * sizeof(float), h);
        h = fnv1aWords(c.colors.data(), c.colors.size(), h);
        h = fnv1aWords(c.origin.data(), 3 * sizeof(double), h);
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return std::string("scene ") + hex + " " + settings;
}

PixelRect parseTile(const std::string& text, int width, int height) {
    int v[2];
    if (!parseInts(text, '/', v, 2) || v[1] < 1 || v[0] >= v[1])
        throw UsageError("--tile " + text + ": expected I/N with 0 <= I < N (part I of N)");
    if (v[1] > height)
        throw UsageError("--tile " + text + ": expected at most " + std::to_string(height) +
                         " parts, one row each");
    return imageBand(width, height, v[0], v[1]);
}

PixelRect parseCrop(const std::string& text) {
    int v[4];
    if (!parseInts(text, ',', v, 4))
        throw UsageError("--crop " + text + ": expected x0,y0,x1,y1 (pixels [x0, x1) x [y0, y1))");
    return {v[0], v[1], v[2], v[3]};
}

void writePart(const Image& image, const ImagePasses& passes, int width, int height,
               const PixelRect& where, const PartSettings& settings, const std::string& path) {
    io::ExrPlacement placement{width, height, where, {}};
    placement.attributes[kFingerprint] = settings.fingerprint;
    placement.attributes[kPasses] = joined(settings.passes);
    placement.attributes[kDenoise] = settings.denoise ? "true" : "false";
    placement.attributes[kHalf] = settings.half ? "true" : "false";
    io::writeExr(image, passes, path, false, &placement);
}

MergedImage mergeParts(const std::vector<std::string>& paths) {
    if (paths.empty()) throw UsageError("--merge: expected the parts' .exr files");
    MergedImage out;
    io::ExrPlacement first;
    std::vector<int> owner;  // the part (1-based) that holds each pixel, 0: none yet
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string& path = paths[i];
        io::ExrChannels exr = io::readExr(path);
        const io::ExrPlacement& p = exr.placement;
        if (!p.attributes.count(kFingerprint))
            throw InputError(inFile(path),
                             "not a part of a render: expected the bde.render attribute that "
                             "bde-render --tile or --crop writes");
        if (i == 0) {
            first = p;
            out.settings = settingsOf(p.attributes);
            out.image = Image(p.width, p.height);
            out.passes = wholePasses(p.width, p.height);
            owner.assign(std::size_t(p.width) * p.height, 0);
        } else if (p.attributes != first.attributes || p.width != first.width ||
                   p.height != first.height) {
            throw InputError(inFile(path), "a part of another render than " + paths[0] +
                                               ": the scene, its settings or the image differ");
        }
        const PixelRect& w = p.window;
        if (!(0 <= w.x0 && w.x1 <= p.width && 0 <= w.y0 && w.y1 <= p.height))
            throw InputError(inFile(path), "its data window lies outside its display window");
        claimPixels(owner, p.width, w, int(i) + 1, paths);
        pasteImage(out.image, triple(exr, path, "", "RGB"), w.x0, w.y0);
        pastePasses(out.passes, p.width, partPasses(exr, path), w);
    }
    expectCovered(owner, first.width, paths.size());
    if (out.settings.denoise) {
        Image denoised = render::denoise(out.image, out.passes);
        out.passes.noisy = std::move(out.image);
        out.image = std::move(denoised);
    }
    return out;
}

}  // namespace bde::tool

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "parts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <utility>
#include <vector>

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

// InputError naming the channel and pixel of the first value of `values` (a part's
// channel, `width` wide) that `fits` refuses: what no render writes.
template <class Fits>
void expectValues(const std::vector<float>& values, int width, const std::string& path,
                  const std::string& channel, const char* expected, Fits fits) {
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!fits(values[i])) {
            char text[64];
            std::snprintf(text, sizeof text, "%g", double(values[i]));
            throw InputError(inFile(path), "channel " + channel + ": pixel (" +
                                               std::to_string(i % std::size_t(width)) + ", " +
                                               std::to_string(i / std::size_t(width)) +
                                               ") of the part is " + text + ", expected " +
                                               expected);
        }
}

bool finiteNonNegative(float v) { return std::isfinite(v) && v >= 0; }

// A part's radiance, finite and not negative.
Image radianceOf(const io::ExrChannels& exr, const std::string& path) {
    for (const char* c : {"R", "G", "B"})
        expectValues(single(exr, path, c), exr.width, path, c, "a finite radiance of 0 or more",
                     finiteNonNegative);
    return triple(exr, path, "", "RGB");
}

// A part's passes (all that the renderer makes but the noisy estimate), each value one a
// render writes: finite, and counts whole numbers a uint32 holds.
ImagePasses partPasses(const io::ExrChannels& exr, const std::string& path) {
    for (const auto& [name, values] : exr.channels)
        expectValues(values, exr.width, path, name, "a finite number",
                     [](float v) { return std::isfinite(v); });
    ImagePasses p;
    p.albedo = triple(exr, path, "albedo.", "RGB");
    p.normal = triple(exr, path, "normal.", "XYZ");
    p.emission = triple(exr, path, "emission.", "RGB");
    p.depth = single(exr, path, "Z");
    const std::vector<float>& samples = single(exr, path, "samples.V");
    expectValues(samples, exr.width, path, "samples.V", "a whole number of samples", [](float v) {
        return v >= 0 && v <= 4294967040.0f && v == std::floor(v);  // the largest float below 2^32
    });
    p.samples.assign(samples.begin(), samples.end());
    p.variance = single(exr, path, "variance.V");
    expectValues(p.variance, exr.width, path, "variance.V", "a variance of 0 or more",
                 finiteNonNegative);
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
    for (const std::string& pass : s.passes)
        if (std::find(passNames().begin(), passNames().end(), pass) == passNames().end())
            throw InputError("the parts' " + std::string(kPasses) + " attribute names the pass '" +
                             pass + "', expected some of " + joined(passNames()));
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

// InputError naming the first pixel (in row order) that no window covers and how many
// others none does, found row by row from the windows alone (no image-sized array).
void expectCovered(const std::vector<PixelRect>& windows, int width, int height) {
    std::uint64_t missing = 0;
    std::optional<std::pair<int, int>> first;
    std::vector<std::pair<int, int>> spans;
    for (int y = 0; y < height; ++y) {
        spans.clear();
        for (const PixelRect& w : windows)
            if (w.y0 <= y && y < w.y1) spans.push_back({w.x0, w.x1});
        std::sort(spans.begin(), spans.end());
        int covered = 0;  // pixels [0, covered) of the row are covered
        for (const auto& [x0, x1] : spans) {
            if (x0 > covered) {
                if (!first) first = {covered, y};
                missing += std::uint64_t(x0 - covered);
            }
            covered = std::max(covered, x1);
        }
        if (covered < width) {
            if (!first) first = {covered, y};
            missing += std::uint64_t(width - covered);
        }
    }
    if (first)
        throw InputError("the " + std::to_string(windows.size()) + " parts do not cover pixel (" +
                         std::to_string(first->first) + ", " + std::to_string(first->second) +
                         ") nor " + std::to_string(missing - 1) +
                         " other pixels of the image: expected every part of the render");
}

// Every part's header, before any pixel is read or the image allocated: a part of one render
// (its attribute, display window and settings those of the first), its data window inside
// the display window, and all together covering the image. Returns the first's.
// The channels every part holds, whatever the finished image asks for.
constexpr const char* kPartChannels[] = {"R",        "G",          "B",          "albedo.R",
                                         "albedo.G", "albedo.B",   "normal.X",   "normal.Y",
                                         "normal.Z", "emission.R", "emission.G", "emission.B",
                                         "Z",        "samples.V",  "variance.V"};

void expectPartChannels(const io::ExrPlacement& p, const std::string& path) {
    for (const char* name : kPartChannels)
        if (std::find(p.channels.begin(), p.channels.end(), name) == p.channels.end())
            throw InputError(inFile(path), std::string("expected the channel ") + name +
                                               " that every part of a render holds");
}

io::ExrPlacement checkPlacements(const std::vector<std::string>& paths) {
    constexpr int kMaxSide = 16384;  // the scene contract's largest width and height
    io::ExrPlacement first;
    std::vector<PixelRect> windows;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string& path = paths[i];
        const io::ExrPlacement p = io::readExrPlacement(path);
        if (!p.attributes.count(kFingerprint))
            throw InputError(inFile(path),
                             "not a part of a render: expected the bde.render attribute that "
                             "bde-render --tile or --crop writes");
        if (i == 0) first = p;
        if (p.attributes != first.attributes || p.width != first.width || p.height != first.height)
            throw InputError(inFile(path), "a part of another render than " + paths[0] +
                                               ": the scene, its settings or the image differ");
        if (!(p.width >= 1 && p.height >= 1 && p.width <= kMaxSide && p.height <= kMaxSide))
            throw InputError(inFile(path), "its display window is " + std::to_string(p.width) +
                                               " x " + std::to_string(p.height) +
                                               ", expected a render's 1 to 16384 pixels a side");
        const PixelRect& w = p.window;
        if (!(0 <= w.x0 && w.x0 < w.x1 && w.x1 <= p.width && 0 <= w.y0 && w.y0 < w.y1 &&
              w.y1 <= p.height))
            throw InputError(inFile(path), "its data window lies outside its display window");
        expectPartChannels(p, path);
        windows.push_back(w);
    }
    expectCovered(windows, first.width, first.height);
    return first;
}

}  // namespace

namespace {

// A vector's values into the hash, its length first (so that arrays of different lengths
// never run together into the same bytes).
template <typename T>
std::uint64_t hashArray(const std::vector<T>& values, std::uint64_t h) {
    const std::uint64_t size = values.size();
    h = fnv1aWords(&size, sizeof size, h);
    return fnv1aWords(values.data(), values.size() * sizeof(T), h);
}

template <typename Vector>
std::uint64_t hashVector(const Vector& v, std::uint64_t h) {
    return fnv1aWords(v.data(), sizeof(typename Vector::Scalar) * std::size_t(v.size()), h);
}

// What a cloud's objects bring to the image: each one's transform and material.
std::uint64_t hashObjects(const std::vector<CloudObject>& objects, std::uint64_t h) {
    const std::uint64_t count = objects.size();
    h = fnv1aWords(&count, sizeof count, h);
    for (const CloudObject& o : objects) {
        for (const Eigen::Vector3f* v :
             {&o.transform.translate, &o.transform.rotate, &o.transform.scale, &o.material.ambient,
              &o.material.diffuse, &o.material.specular, &o.material.emission})
            h = hashVector(*v, h);
        h = fnv1aWords(&o.material.phong, sizeof o.material.phong, h);
    }
    return h;
}

}  // namespace

std::string renderFingerprint(std::string_view sceneXml, const std::string& settings,
                              const std::vector<PointLight>& lights,
                              const std::vector<PointCloud>& clouds) {
    std::uint64_t h = fnv1a(sceneXml.data(), sceneXml.size());
    // The lights as read: a light file's (l_path) among them.
    const std::uint64_t lightCount = lights.size();
    h = fnv1aWords(&lightCount, sizeof lightCount, h);
    for (const PointLight& l : lights) h = hashVector(l.intensity, hashVector(l.position, h));
    for (const PointCloud& c : clouds) {
        h = hashArray(c.positions, h);
        h = hashArray(c.normals, h);
        h = hashArray(c.colors, h);
        h = hashArray(c.radii, h);
        h = hashArray(c.objectIndex, h);
        h = hashObjects(c.objects, h);
        h = hashVector(c.origin, h);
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
    const io::ExrPlacement first = checkPlacements(paths);
    MergedImage out;
    out.settings = settingsOf(first.attributes);
    out.image = Image(first.width, first.height);
    out.passes = wholePasses(first.width, first.height);
    std::vector<int> owner(std::size_t(first.width) * first.height, 0);  // for overlaps
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const io::ExrChannels exr = io::readExr(paths[i]);
        const PixelRect& w = exr.placement.window;
        claimPixels(owner, first.width, w, int(i) + 1, paths);
        pasteImage(out.image, radianceOf(exr, paths[i]), w.x0, w.y0);
        pastePasses(out.passes, first.width, partPasses(exr, paths[i]), w);
    }
    if (out.settings.denoise) {
        Image denoised = render::denoise(out.image, out.passes);
        out.passes.noisy = std::move(out.image);
        out.image = std::move(denoised);
    }
    return out;
}

}  // namespace bde::tool

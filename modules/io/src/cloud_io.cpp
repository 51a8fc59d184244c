// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Format names, sniffing and the dispatch from readCloud/writeCloud to the per-format
// readers and writers (formats.h): a switch over Format in each direction, so that the
// compiler names every place a new format must be added.
#include "bde/io/cloud_io.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "bde/core/error.h"
#include "bde/io/atomic_output.h"
#include "bde/io/file_util.h"

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the binary writers assume a little-endian host");

std::string formatName(Format format) {
    switch (format) {
        case Format::Bde:
            return "bde";
        case Format::Pcd:
            return "pcd";
        case Format::Ply:
            return "ply";
        case Format::Xyz:
            return "xyz";
        case Format::Las:
            return "las";
    }
    return "?";
}

namespace {
constexpr Format kFormats[] = {Format::Bde, Format::Pcd, Format::Ply, Format::Xyz, Format::Las};
}

std::vector<std::string> formatNames() {
    std::vector<std::string> names;
    for (Format f : kFormats) names.push_back(formatName(f));
    return names;
}

Format parseFormat(std::string_view name) {
    for (Format f : kFormats)
        if (name == formatName(f)) return f;
    throw UsageError("unknown format '" + std::string(name) +
                     "', expected bde, pcd, ply, xyz or las");
}

std::optional<Format> formatFromExtension(std::string_view path) {
    auto dot = path.rfind('.');
    auto slash = path.rfind('/');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
        return std::nullopt;
    std::string ext(path.substr(dot + 1));
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == "bde") return Format::Bde;
    if (ext == "pcd") return Format::Pcd;
    if (ext == "ply") return Format::Ply;
    if (ext == "xyz" || ext == "txt" || ext == "asc") return Format::Xyz;
    if (ext == "las") return Format::Las;
    return std::nullopt;
}

Format sniffFormat(std::string_view head) {
    if (head.substr(0, 4) == "LASF") return Format::Las;  // LAZ too: readLas names it
    if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") return Format::Ply;
    // The first line that is neither blank nor a comment decides; PCD's own first line
    // is the comment "# .PCD v0.7 ...".
    if (head.substr(0, 6) == "# .PCD") return Format::Pcd;
    detail::TextScanner text(head, "");
    text.skipEmptyAndCommentLines();
    std::string_view first = text.peekToken();
    if (first == "VERSION" || first == "FIELDS") return Format::Pcd;
    long long version;
    if (text.tryNumber(version) && text.atLineEnd()) return Format::Bde;
    return Format::Xyz;
}

namespace {

bool endsWith(const std::string& name, const char* extension) {
    const std::size_t n = std::strlen(extension);
    if (name.size() < n) return false;
    std::string tail = name.substr(name.size() - n);
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return tail == extension;
}

// Files people bring that BDE does not read, recognised by their magic bytes (or, for the
// text meshes, their first keyword) and named with what to do instead: otherwise the XYZ
// fallback would answer "line 1: expected 3 values".
void refuseForeignFormats(std::string_view bytes, const std::string& name) {
    auto refuse = [&](const std::string& what) { throw InputError(inFile(name), what); };
    auto startsWith = [&](std::string_view magic) {
        return bytes.substr(0, magic.size()) == magic;
    };
    if (startsWith("LASF")) refuse("a LAS file, not XYZ text: read it as las (without --from xyz)");
    if (startsWith("ASTM-E57"))
        refuse(
            "an E57 file: BDE does not read E57; convert it first, e.g. pdal translate "
            "in.e57 out.ply, or export PLY from CloudCompare");
    if (startsWith("BDEKDTR"))
        refuse(
            "a BDE tree file (bde-kdbuild), not a cloud: give it to bde-render --tree, "
            "bde-normals --tree or bde-kdbuild --check");
    // Binary STL: an 80-byte header, a triangle count, 50 bytes per triangle.
    if (bytes.size() >= 84) {
        std::uint32_t triangles;
        std::memcpy(&triangles, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50 * std::uint64_t(triangles) && triangles > 0)
            refuse(
                "a binary STL mesh, not a point cloud: sample its surface into points "
                "first (CloudCompare's Sample Points on a Mesh, or export its vertices as PLY)");
    }
    detail::TextScanner text(bytes.substr(0, 4096), name);
    text.skipEmptyAndCommentLines();
    const std::string_view first = text.peekToken();
    if (first == "solid" && endsWith(name, ".stl"))
        refuse("an ASCII STL mesh, not a point cloud: sample its surface into points first");
    if (first == "v" || first == "vn" || first == "vt" || first == "f" || first == "mtllib" ||
        first == "o" || first == "g" || first == "usemtl")
        refuse(
            "a Wavefront OBJ mesh, not a point cloud: export its vertices as PLY (MeshLab, "
            "Blender) or sample its surface into points (CloudCompare)");
}

}  // namespace

namespace detail {

Format inputFormat(const std::string& path, std::string_view bytes, const ReadOptions& options) {
    if (options.format) return *options.format;
    // Content that is unmistakable (PLY magic, PCD header, BDE version line) wins;
    // otherwise the extension decides, so that a broken .bde file gets BDE's error
    // message rather than XYZ's.
    const Format sniffed = sniffFormat(bytes.substr(0, 4096));
    const auto ext = path != "-" ? formatFromExtension(path) : std::nullopt;
    return (sniffed == Format::Xyz && ext) ? *ext : sniffed;
}

void checkReadable(std::string_view bytes, const std::string& name, Format format) {
    // Wherever XYZ would read it (sniffed or asked for): these bytes are never XYZ.
    if (format == Format::Xyz) refuseForeignFormats(bytes, name);
    if (bytes.empty()) throw InputError(inFile(name), "empty file, expected a point cloud");
}

void nameObjects(PointCloud& cloud, const std::string& name) {
    // PCD and PLY carry an "object" index but not the objects: name them by number.
    if (!cloud.hasObjectIndex() || !cloud.objects.empty()) return;
    std::uint32_t most = *std::max_element(cloud.objectIndex.begin(), cloud.objectIndex.end());
    if (most > maxObjectIndex(cloud.size()))
        throw InputError(ErrorLocation{name, -1, -1, "object"},
                         "object index " + std::to_string(most) + " exceeds " +
                             std::to_string(maxObjectIndex(cloud.size())) +
                             " (the larger of 65535 and the point count)");
    for (std::uint32_t k = 0; k <= most; ++k)
        cloud.objects.push_back(CloudObject{"object " + std::to_string(k), {}, {}});
}

void keepOrDropInvalid(PointCloud& cloud, bool keepInvalid, ReadReport& report) {
    if (keepInvalid)
        report.invalidKept += countInvalid(cloud);
    else
        report.invalidDropped += removeInvalidPoints(cloud);
}

}  // namespace detail

PointCloud readCloudFromMemory(std::string_view bytes, const std::string& name,
                               const ReadOptions& options, ReadReport* report) {
    ReadReport local;
    ReadReport& r = report ? *report : local;
    r = ReadReport{};
    const Format format = options.format ? *options.format : sniffFormat(bytes.substr(0, 4096));
    detail::checkReadable(bytes, name, format);
    r.format = format;
    PointCloud cloud;
    switch (format) {
        case Format::Bde:
            cloud = detail::readBde(bytes, name, r, options.progress);
            break;
        case Format::Pcd:
            cloud = detail::readPcd(bytes, name, r, options.progress);
            break;
        case Format::Ply:
            cloud = detail::readPly(bytes, name, r, options.progress);
            break;
        case Format::Xyz:
            cloud = detail::readXyz(bytes, name, r, options.progress);
            break;
        case Format::Las:
            cloud = detail::readLas(bytes, name, r, options.progress);
            break;
    }
    detail::nameObjects(cloud, name);
    r.pointsRead = cloud.size();
    if (cloud.isOrganized()) cloud.pinhole = r.pinhole = cloud.fitPinhole();
    detail::keepOrDropInvalid(cloud, options.keepInvalid, r);
    cloud.validate();
    return cloud;
}

PointCloud readCloud(const std::string& path, const ReadOptions& options, ReadReport* report) {
    FileBytes file = readFileOrStdin(path);
    std::string_view bytes = file.view();
    ReadOptions resolved = options;
    resolved.format = detail::inputFormat(path, bytes, options);
    return readCloudFromMemory(bytes, path == "-" ? "<stdin>" : path, resolved, report);
}

namespace detail {

void checkEncoding(Format format, Encoding encoding) {
    if ((format == Format::Bde || format == Format::Xyz) && encoding != Encoding::Ascii)
        throw UsageError(formatName(format) + " is a text format; binary output needs pcd or ply");
    if (format == Format::Ply && encoding == Encoding::BinaryCompressed)
        throw UsageError("binary_compressed exists only for pcd");
    if (format == Format::Las && encoding != Encoding::Binary)
        throw UsageError("las is a binary format; ascii and binary_compressed need pcd or ply");
}

std::pair<Format, Encoding> outputFormat(const std::string& path, const WriteOptions& options) {
    Format format = Format::Bde;
    if (options.format) {
        format = *options.format;
    } else if (path != "-") {
        auto ext = formatFromExtension(path);
        if (!ext)
            throw UsageError(path +
                             ": cannot tell the output format from the extension; "
                             "expected .bde, .pcd, .ply, .xyz or .las, or give --to");
        format = *ext;
    }
    Encoding encoding = options.encoding;
    if (format == Format::Bde || format == Format::Xyz) encoding = Encoding::Ascii;
    return {format, encoding};
}

void encodeInto(const PointCloud& cloud, Format format, Encoding encoding, ByteSink& sink,
                std::vector<std::string>* notes, const Progress& progress) {
    cloud.validate();
    std::vector<std::string> local;
    std::vector<std::string>& n = notes ? *notes : local;
    checkEncoding(format, encoding);
    ProgressMeter meter(progress, cloud.size());
    sink.meter = &meter;
    switch (format) {
        case Format::Bde:
            writeBde(cloud, sink, n);
            break;
        case Format::Xyz:
            writeXyz(cloud, sink, n);
            break;
        case Format::Ply:
            writePly(cloud, encoding == Encoding::Binary, sink, n);
            break;
        case Format::Pcd:
            writePcd(cloud, encoding, sink, n);
            break;
        case Format::Las:
            writeLas(cloud, sink, n);
            break;
    }
    sink.finish();
    sink.meter = nullptr;
    meter.finish();
}

void writeToOutput(const PointCloud& cloud, Format format, Encoding encoding, AtomicOutput& out,
                   std::vector<std::string>* notes, const Progress& progress) {
    // Stream to the file in chunks: no second copy of a large cloud in memory.
    ByteSink sink;
    sink.flush = [&out](std::string_view chunk) { out.write(chunk); };
    sink.buffer.reserve(ByteSink::kChunk + 4096);
    encodeInto(cloud, format, encoding, sink, notes, progress);
}

}  // namespace detail

std::string encodeCloud(const PointCloud& cloud, Format format, Encoding encoding,
                        std::vector<std::string>* notes) {
    detail::ByteSink sink;
    detail::encodeInto(cloud, format, encoding, sink, notes, {});
    return std::move(sink.buffer);
}

void writeCloud(const PointCloud& cloud, const std::string& path, const WriteOptions& options,
                std::vector<std::string>* notes) {
    const auto [format, encoding] = detail::outputFormat(path, options);
    AtomicOutput out(path);
    detail::writeToOutput(cloud, format, encoding, out, notes, options.progress);
    out.commit();
}

}  // namespace bde::io

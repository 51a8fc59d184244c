// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading and writing point clouds: BDE ASCII (v1 read, v2 read and write), PCD (ascii,
// binary, binary_compressed), PLY (ascii, binary little/big endian), XYZ text and ASPRS
// LAS 1.0-1.4 (point formats 0-10 read, 0-3 and 6-8 written; uncompressed).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"

namespace bde::io {

/// The cloud file formats BDE reads and writes.
enum class Format { Bde, Pcd, Ply, Xyz, Las };

/// How the payload of a PCD or PLY file is encoded. BDE and XYZ are always ASCII.
enum class Encoding { Ascii, Binary, BinaryCompressed };

/// "bde", "pcd", "ply", "xyz", "las".
std::string formatName(Format format);
/// The names of every format, in Format order (for command-line choices).
std::vector<std::string> formatNames();
/// Parses a format name (as formatName gives); throws UsageError otherwise.
Format parseFormat(std::string_view name);
/// The format a path's extension names (.bde .pcd .ply .xyz .txt .asc .las, any case), if
/// any.
std::optional<Format> formatFromExtension(std::string_view path);
/// The format of a file from its first bytes: LAS or PLY magic, a PCD header, a BDE
/// version line (a lone integer), else XYZ.
Format sniffFormat(std::string_view head);

struct ReadOptions {
    std::optional<Format> format;  ///< unset: from the extension, else sniffed
    bool keepInvalid = false;      ///< keep NaN/Inf points (and an organized layout)
    Progress progress = {};        ///< how far the parsing is (see bde/core/progress.h)
};

/// What a read found, for the tools' one-line summaries.
struct ReadReport {
    Format format = Format::Bde;
    std::string encoding;            ///< "ascii", "binary", "binary_compressed", ...
    std::size_t pointsRead = 0;      ///< points in the file
    std::size_t invalidDropped = 0;  ///< points with NaN/Inf coordinates removed
    std::size_t invalidKept = 0;     ///< the same, kept because of keepInvalid
    std::vector<std::string> notes;  ///< things skipped or not representable, one line each
    /// An organized file's pinhole (PinholeFit over its grid), fitted before invalid points
    /// drop; the cloud read keeps it as PointCloud::pinhole. Not written to any file: it is
    /// fitted again wherever the grid is kept (--keep-invalid).
    std::optional<Pinhole> pinhole;
};

/// Reads a cloud from a file, or from standard input when path is "-". Throws InputError
/// naming the file, the line (or byte offset) and the field for any malformed input, and
/// never allocates more than the input's size justifies.
PointCloud readCloud(const std::string& path, const ReadOptions& options = {},
                     ReadReport* report = nullptr);

/// Reads a cloud from bytes already in memory; `name` is used in error messages.
PointCloud readCloudFromMemory(std::string_view bytes, const std::string& name,
                               const ReadOptions& options = {}, ReadReport* report = nullptr);

struct WriteOptions {
    std::optional<Format> format;          ///< unset: from the extension (stdout: BDE)
    Encoding encoding = Encoding::Binary;  ///< for PCD and PLY
    Progress progress = {};                ///< how far the writing is, by rows
};

/// Encodes a cloud in memory. Throws UsageError for an encoding the format lacks
/// (binary BDE or XYZ, compressed PLY). Notes on what the format cannot hold (normals
/// in XYZ without them, objects outside BDE) are appended to `notes` when given.
std::string encodeCloud(const PointCloud& cloud, Format format, Encoding encoding,
                        std::vector<std::string>* notes = nullptr);

/// Writes a cloud to a file atomically (a temporary file beside it, renamed on success),
/// or to standard output when path is "-". A failure leaves any existing file untouched.
void writeCloud(const PointCloud& cloud, const std::string& path, const WriteOptions& options = {},
                std::vector<std::string>* notes = nullptr);

}  // namespace bde::io

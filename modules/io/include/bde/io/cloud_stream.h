// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Clouds a chunk of points at a time, for files larger than memory: a streamed read, and a
// conversion whose peak memory is a few chunks whatever the file's size. Both give exactly
// what readCloud and writeCloud give (the same points, the same bytes).
//
// What streams: PCD (ascii, binary), PLY, XYZ, LAS and BDE in (version 2 without objects,
// its header lines before the points, as BDE writes it); PCD (ascii, binary), PLY, XYZ,
// BDE and LAS out (LAS in two passes: its header holds the bounds, and its point format
// and scales follow the values). Standard input is copied to an unlinked temporary file
// first (file_util.h), and then streams as a file does. What is held whole, with the
// whole-cloud functions' memory: binary_compressed PCD in (its body is one LZF block,
// decoded whole, then streamed) and out; BDE version 1 and BDE with objects in; clouds
// with an object index.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/io/cloud_io.h"

namespace bde::io {

/// Points per chunk: a million points of x y z, normals and colour are about 30 MB.
inline constexpr std::size_t kChunkPoints = std::size_t(1) << 20;

/// What a file says about all its points before the first chunk.
struct StreamInfo {
    Format format = Format::Bde;
    /// Points the file's header declares (invalid ones included); for BDE, its first points
    /// block's, for XYZ its point lines.
    std::size_t declared = 0;
    std::uint32_t width = 0, height = 1;  ///< the file's layout (height 1: unorganized)
    bool streamed = true;                 ///< false: the file was read whole (see above)
};

/// Receives the chunks of streamCloud.
class ChunkConsumer {
  public:
    virtual ~ChunkConsumer() = default;
    /// Before the first chunk; called again when the read starts over (a later chunk
    /// changed what the earlier ones were read with: the origin of double coordinates, the
    /// colour depth of LAS), and then whatever the consumer gathered is to be forgotten.
    virtual void begin(const StreamInfo& info) = 0;
    /// The next points in file order: every attribute, the file's origin, grid, objects and
    /// viewpoint; unorganized; invalid points dropped unless ReadOptions::keepInvalid.
    virtual void chunk(const PointCloud& chunk) = 0;
};

/// Reads a cloud file a chunk of at most `chunkPoints` points at a time. The chunks, one
/// after another, are readCloud's cloud bit for bit, and the report is readCloud's.
/// Throws what readCloud throws, possibly after some chunks were handed on.
ReadReport streamCloud(const std::string& path, const ReadOptions& options, ChunkConsumer& consumer,
                       std::size_t chunkPoints = kChunkPoints);

/// What convertCloud read and wrote.
struct ConvertReport {
    ReadReport read;
    std::size_t written = 0;              ///< points written
    std::uint32_t width = 0, height = 1;  ///< the layout written
    std::vector<std::string> fields;      ///< PointCloud::fieldNames of what was written
    bool streamed = false;                ///< false: through a whole cloud (see above)
};

/// writeCloud(readCloud(in)) in bounded memory where the formats allow (see above), writing
/// the same bytes. Notes of the read and of the write are appended to `notes`. A header
/// whose counts are only known at the end (invalid points dropped) is patched in the
/// temporary output file; standard output and devices get a counting pass first instead.
/// A streamed conversion reports to `converting` (over the input), one through a whole
/// cloud to the read and write options' progress.
ConvertReport convertCloud(const std::string& in, const std::string& out, const ReadOptions& read,
                           const WriteOptions& write, std::vector<std::string>* notes = nullptr,
                           const Progress& converting = {}, std::size_t chunkPoints = kChunkPoints);

}  // namespace bde::io

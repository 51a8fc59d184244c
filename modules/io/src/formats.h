// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The per-format readers and writers behind cloud_io.h. Private to modules/io. Readers
// take the whole file in memory, its display name and a Progress (over the bytes or rows
// parsed); writers put the file's bytes into a ByteSink.

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"

namespace bde::io::detail {

/// Where writers put their bytes: a buffer that is handed on in chunks of about 1 MiB
/// (to a file, say) when `flush` is set, or keeps everything otherwise. The rows written
/// are reported to `meter` when set.
struct ByteSink {
    static constexpr std::size_t kChunk = 1 << 20;
    std::string buffer;
    std::function<void(std::string_view)> flush;
    ProgressMeter* meter = nullptr;
    std::size_t rows = 0;

    /// Called by writers after each row: passes a full chunk on.
    void rowDone() {
        if (meter) meter->reached(++rows);
        if (flush && buffer.size() >= kChunk) {
            flush(buffer);
            buffer.clear();
        }
    }
    /// Passes on whatever is left.
    void finish() {
        if (flush && !buffer.empty()) {
            flush(buffer);
            buffer.clear();
        }
    }
};

/// What a streamed read takes from the whole file although the first chunks may not show
/// it. A first attempt decides from the chunks as they come; when a later chunk contradicts
/// what earlier ones were handed out with, the reader throws StreamRestart and the read
/// starts over with these decisions given.
struct StreamDecisions {
    std::optional<Eigen::Vector3d> origin;  ///< of double coordinates (WidePositions)
    /// XYZ: the first point with a coordinate from kLargeCoordinate on (the points before it
    /// were parsed as float, and the whole read keeps them so).
    std::size_t firstLargeXyz = std::numeric_limits<std::size_t>::max();
    bool wideColour = false;        ///< a wide colour channel exceeds 255 (ColourDepth)
    bool lasObjectAsExtra = false;  ///< LAS: some "object" value is not an index
    bool readWhole = false;         ///< the file cannot be streamed (BDE: see bdeChunks)
};

/// Thrown by a chunk reader whose chunk contradicts the decisions the chunks before it were
/// read with (see StreamDecisions).
struct StreamRestart {
    StreamDecisions decisions;
};

/// A cloud file's points a chunk at a time. Chunks are unorganized clouds with every
/// attribute of the file, its origin, grid, objects and viewpoint; the file's layout is in
/// `width` x `height`. Invalid points are kept (the caller drops them).
class PointChunks {
  public:
    virtual ~PointChunks() = default;
    /// Replaces `chunk` with the next at most `most` points. Returns false, with `chunk` an
    /// empty cloud of the file's fields, when no point is left. Throws InputError for what
    /// the whole read refuses, StreamRestart as StreamDecisions says.
    virtual bool next(PointCloud& chunk, std::size_t most) = 0;
    /// After the last chunk: the notes of the read that only its end knows (rounding, the
    /// origin), appended to report.notes.
    virtual void finish(ReadReport& report) = 0;
    /// Bytes of the file behind the points handed out: pages the reader will not read again.
    virtual std::size_t consumed() const = 0;
    /// The points the header declares (XYZ, which has none: its point lines, counted).
    virtual std::size_t declaredPoints() { return declared; }

    std::size_t declared = 0;
    /// Given by the caller: drops the file's pages before an offset from memory, for a
    /// reader that passes over the file ahead of its chunks (XYZ's count).
    std::function<void(std::size_t)> release;
    std::uint32_t width = 0, height = 1;  ///< the file's layout (height 1: unorganized)
};

/// Reads every chunk of `chunks` as one cloud with the file's layout: the whole-cloud
/// readers are this loop over their chunk readers.
PointCloud readAllChunks(PointChunks& chunks, ReadReport& report);

/// The chunk reader of each format (binary_compressed PCD is decoded whole first: its body
/// is one LZF block). Header notes go to report.notes, the encoding to report.encoding.
std::unique_ptr<PointChunks> pcdChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress);
std::unique_ptr<PointChunks> plyChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress);
std::unique_ptr<PointChunks> xyzChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress);
/// Version 2 BDE without objects, its header lines before the first points block (as
/// BDE writes it); null for version 1. Objects, or a header line after a block, throw
/// StreamRestart with readWhole.
std::unique_ptr<PointChunks> bdeChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const Progress& progress);
std::unique_ptr<PointChunks> lasChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress);

/// What a file's header says about the whole cloud, which a stream knows only at its end.
struct CloudSummary {
    std::size_t points = 0;
    std::uint32_t width = 0, height = 1;  ///< organized when height > 1
    bool dense = true;                    ///< no invalid point (PCD's is_dense)
    static CloudSummary of(const PointCloud& cloud);
};

/// A format's writer as the bytes before the points and the points, shared by the whole
/// cloud writers and the streamed conversion. A writer whose header needs every point
/// (LAS: bounds, point format, scales) sees them all first through observe().
class RowWriter {
  public:
    virtual ~RowWriter() = default;
    /// Whether header() needs observe() to have seen every point first.
    virtual bool needsStatistics() const { return false; }
    /// Takes in what the header needs from `chunk`'s points (in a first pass).
    virtual void observe(const PointCloud& chunk) { (void)chunk; }
    /// The bytes before the points of a cloud with `prototype`'s fields, origin, grid,
    /// objects and viewpoint, and `summary`'s count and layout. Notes what the format
    /// cannot hold.
    virtual std::string header(const PointCloud& prototype, const CloudSummary& summary,
                               std::vector<std::string>& notes) = 0;
    /// Appends `chunk`'s points (fields as the header's prototype).
    virtual void rows(const PointCloud& chunk, ByteSink& sink) = 0;
    /// After the last rows: notes on what changed on the way (values rounded to a grid).
    virtual void finish(std::vector<std::string>& notes) { (void)notes; }
};

/// The row writer of a format and encoding, or null where the writer needs the whole cloud
/// in memory: binary_compressed PCD (one LZF block). BDE's is for clouds without objects.
std::unique_ptr<RowWriter> rowWriter(Format format, Encoding encoding);
/// The statistics (if the writer needs them), the header (for CloudSummary::of(cloud)),
/// the rows and the closing notes of a whole cloud.
void writeAllRows(RowWriter& writer, const PointCloud& cloud, ByteSink& sink,
                  std::vector<std::string>& notes);
std::unique_ptr<RowWriter> pcdRowWriter(bool binary);
std::unique_ptr<RowWriter> plyRowWriter(bool binary);
std::unique_ptr<RowWriter> xyzRowWriter();
std::unique_ptr<RowWriter> bdeRowWriter();
std::unique_ptr<RowWriter> lasRowWriter();

PointCloud readBde(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeBde(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

PointCloud readXyz(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeXyz(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

PointCloud readPly(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writePly(const PointCloud& cloud, bool binary, ByteSink& sink,
              std::vector<std::string>& notes);

PointCloud readPcd(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writePcd(const PointCloud& cloud, Encoding encoding, ByteSink& sink,
              std::vector<std::string>& notes);

/// ASPRS LAS (las_read.cpp, las_write.cpp; the layout in las_layout.h).
PointCloud readLas(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeLas(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

/// The format to read `bytes` (from `path`, "-" for standard input) as: the options', else
/// unmistakable content (PLY magic, a PCD header, a BDE version line), else the extension,
/// else XYZ.
Format inputFormat(const std::string& path, std::string_view bytes, const ReadOptions& options);
/// Refuses, naming `name`, an empty file and files that are not clouds read as XYZ.
void checkReadable(std::string_view bytes, const std::string& name, Format format);
/// Names the objects of a cloud that has an object index but no objects (PCD and PLY) by
/// number, refusing an index above maxObjectIndex.
void nameObjects(PointCloud& cloud, const std::string& name);
/// Counts invalid points into report.invalidKept, or removes them into invalidDropped.
void keepOrDropInvalid(PointCloud& cloud, bool keepInvalid, ReadReport& report);

/// Refuses (UsageError) an encoding the format lacks.
void checkEncoding(Format format, Encoding encoding);
/// The format and encoding `options` ask for at `path` (the extension, else BDE for "-").
std::pair<Format, Encoding> outputFormat(const std::string& path, const WriteOptions& options);
/// Writes a whole cloud's bytes to `sink`, reporting rows to `progress`.
void encodeInto(const PointCloud& cloud, Format format, Encoding encoding, ByteSink& sink,
                std::vector<std::string>* notes, const Progress& progress);
/// encodeInto an output file, 1 MiB at a time.
void writeToOutput(const PointCloud& cloud, Format format, Encoding encoding, AtomicOutput& out,
                   std::vector<std::string>* notes, const Progress& progress);

/// The most complete rows `bytes` of text can hold when each of `columns` values needs at
/// least one character and one separator (the last row may lack its newline): the cap on
/// what a header's count may make a reader allocate. Readers allocate one row more, so
/// that a short last row fails with its own line number.
inline std::size_t maxAsciiRows(std::size_t bytes, std::size_t columns) {
    return (bytes + 1) / (2 * (columns == 0 ? 1 : columns));
}

}  // namespace bde::io::detail

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Per-point columns of PCD and PLY files: their scalar types, how a column maps onto a
// PointCloud attribute, and the row decoders shared by the ASCII and binary readers.
// Private to modules/io.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bde/core/point_cloud.h"

#include "colour_depth.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

enum class ScalarType : std::uint8_t {
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Float32,
    Float64
};

std::size_t scalarSize(ScalarType type);
bool isInteger(ScalarType type);

/// The most scalar columns a cloud file may declare (PCD FIELDS with their COUNTs, PLY
/// vertex properties, BDE fields): far above any scanner's, low enough that a lying header
/// costs milliseconds, not minutes or gigabytes.
constexpr std::size_t kMaxColumns = 4096;

/// One scalar column of a file's point rows. `offset` is its byte offset in a binary row.
struct Column {
    std::string name;
    ScalarType type = ScalarType::Float32;
    std::size_t offset = 0;
};

/// Where a decoded column value goes.
struct Binding {
    enum class Kind : std::uint8_t {
        Float,
        Byte,
        WideChannel,
        PackedRgb,
        UInt,
        Double,
        Skip
    } kind = Kind::Skip;
    ScalarType type = ScalarType::Float32;
    std::size_t offset = 0;          ///< byte offset in a binary row
    std::size_t stride = 1;          ///< elements per point in the destination array
    float* floats = nullptr;         ///< Kind::Float
    std::uint8_t* bytes = nullptr;   ///< Kind::Byte (one colour channel), Kind::PackedRgb
    std::uint32_t* uints = nullptr;  ///< Kind::UInt; Kind::WideChannel (values for ColourDepth)
    double* doubles = nullptr;       ///< Kind::Double (double positions, double extras)
    const std::string* name = nullptr;
    /// Values stored in a float that it cannot hold exactly (doubles, large integers).
    mutable std::size_t rounded = 0;
    /// Finite values (doubles) beyond float's range: the read is refused (ColumnRows).
    mutable std::size_t overflowed = 0;
};

/// True when column c would be bound to an attribute, not kept as an extra field (its
/// name and type; a float "red" is an extra field).
bool readsAsAttribute(const Column& c);

/// True when a column called `name` would be an attribute (x, nx, normal_x, red, rgb,
/// radius, intensity, object, ...) rather than an extra field, whatever its type.
bool namesAttribute(const std::string& name);

/// Prepares `cloud` for `n` points with the attributes the columns name (x y z, normals as
/// normal_x.. or nx.., rgb/rgba packed or red/green/blue, radius, curvature, intensity,
/// object; anything else becomes an ExtraField, double when its column is) and returns one
/// binding per column.
/// Throws InputError (at `where`) when x, y or z is missing or a column name repeats.
/// When `wide` is given and a coordinate column is double, x y z are decoded into `wide`
/// (3n doubles) for WidePositions. When `colourValues` is given and a colour channel is
/// wider than 8 bits, red green blue are decoded into it (3n values) for ColourDepth.
std::vector<Binding> bindColumns(const std::vector<Column>& columns, std::size_t n,
                                 PointCloud& cloud, const ErrorLocation& where,
                                 std::vector<double>* wide = nullptr,
                                 std::vector<std::uint32_t>* colourValues = nullptr);

/// The bits of the red, green and blue columns' types (8 for a byte; 16 for ushort, 15 for
/// short, 32 for uint, 31 for int: their non-negative range), for ColourDepth.
std::array<int, 3> channelBits(const std::vector<Column>& columns);

/// Coordinates from this magnitude on are kept relative to an origin (georeferenced
/// clouds): a float's step at 1024 is 0.12 mm in metres, so clouds within +-1024 of zero
/// keep their coordinates as they are. The one rule for every reader.
inline constexpr double kLargeCoordinate = 1024;

/// Parses one ASCII row of `bindings.size()` values into point i. Values of integer columns
/// must be integers in range (colour channels and object indices 0 or more); "nan"/"inf"
/// are accepted for float columns. Errors name the point `first + i + 1` (first: the index
/// in the file of the chunk's point 0).
void parseAsciiRow(TextScanner& text, const std::vector<Binding>& bindings, std::size_t i,
                   std::size_t first = 0);

/// The rows of an ASCII body as its header declares them, for ColumnRows.
struct AsciiRows {
    std::size_t count = 0;     ///< rows declared
    ErrorLocation declaredAt;  ///< where the count is, for "the file ends after" errors
    ErrorLocation fieldsAt;    ///< where the columns are named, for bindColumns' errors
    std::string row, rows;     ///< what one row is and what several are: "vertex", "vertices"
    bool skipComments = true;  ///< skip empty and '#' lines between rows (not PLY)
};

/// Rows a reader may allocate for `declared` rows of `columns` values when `bytes` of text
/// remain: at most maxAsciiRows + 1 (the extra row lets a short file fail at its own
/// line), so a count that lies never makes a reader allocate what it declares.
inline std::size_t asciiRowCapacity(std::size_t declared, std::size_t bytes, std::size_t columns) {
    return std::min(declared, maxAsciiRows(bytes, columns) + 1);
}

/// The error of a body shorter than its count: "declares N <rows>, the file ends after i".
[[noreturn]] void throwEndsEarly(const ErrorLocation& declaredAt, std::size_t declared,
                                 const std::string& rows, std::size_t read);

/// Double coordinates into float positions, a chunk of points at a time (a whole cloud is
/// one chunk), by the one rule for every reader: when any coordinate of the file reaches
/// kLargeCoordinate, the origin is the file's first finite point rounded down to whole
/// units, and positions = float(coordinate - origin); otherwise the origin stays zero. A
/// chunk that decides a non-zero origin after points were handed out with a zero one
/// cannot be fixed in place: apply() then says so, and the read starts over with the
/// origin given (see StreamRestart in formats.h).
class WidePositions {
  public:
    /// `forced`: the origin an earlier attempt found; unset: decided from the chunks.
    explicit WidePositions(std::optional<Eigen::Vector3d> forced = std::nullopt)
        : origin_(forced) {}
    /// Sets chunk.positions (float, relative to the origin) and chunk.origin from `wide` (3
    /// doubles per point, released after). Empty `wide`: the positions are already floats
    /// of coordinates below kLargeCoordinate (XYZ before its first large one). `first`: the
    /// file index of the chunk's first point, for errors in `file`. Returns false when the
    /// read must start over with origin() (see above).
    bool apply(PointCloud& chunk, std::vector<double>& wide, std::size_t first,
               const std::string& file);
    /// The origin decided so far (zero when none is).
    Eigen::Vector3d origin() const { return origin_.value_or(Eigen::Vector3d::Zero()); }
    /// The origin, if decided (or forced): what a restart for another reason must keep.
    const std::optional<Eigen::Vector3d>& decided() const { return origin_; }
    /// After the last chunk: refuses the first coordinate beyond float range from the
    /// origin (deferred to here, after every row is parsed, as a whole read refuses it);
    /// notes the origin and the values rounded.
    void finish(std::vector<std::string>& notes) const;

  private:
    std::optional<Eigen::Vector3d> origin_;       // decided (or forced)
    std::optional<Eigen::Vector3d> firstFinite_;  // the first finite point, rounded down
    std::size_t handedOut_ = 0;  // points already given out with the provisional zero origin
    std::size_t rounded_ = 0;
    bool large_ = false;  // a coordinate from kLargeCoordinate on was seen
    // The first coordinate beyond float range from the origin, refused in finish().
    std::optional<std::pair<ErrorLocation, std::string>> deferred_;
};

/// The point rows of a PCD, PLY or BDE body, ASCII lines or binary records, decoded into
/// PointCloud chunks: the readers' one row loop, whole (a single chunk) or streamed.
/// Values rounded or beyond float range are counted over every row read.
class ColumnRows {
  public:
    /// ASCII rows from `text`, which stands at the first row.
    ColumnRows(std::vector<Column> columns, AsciiRows rows, const TextScanner& text);
    /// `count` binary records of `recordSize` bytes at `data` (the file holds them: checked
    /// by the caller); `where` is the header line declaring them.
    ColumnRows(std::vector<Column> columns, std::size_t count, const ErrorLocation& where,
               const unsigned char* data, std::size_t recordSize, bool bigEndian);

    /// Replaces `chunk`'s arrays with the next at most `most` rows (every column bound, so a
    /// chunk of no rows still has the fields), `wide` with their double coordinates
    /// (empty unless a coordinate column is double) and `colourValues` with their colour
    /// values (empty unless a channel is wider than 8 bits). Returns the rows decoded.
    std::size_t next(PointCloud& chunk, std::size_t most, std::vector<double>& wide,
                     std::vector<std::uint32_t>& colourValues);
    /// channelBits of the columns.
    std::array<int, 3> channelBits() const { return detail::channelBits(columns_); }
    std::size_t done() const { return done_; }
    std::size_t count() const { return count_; }
    /// Bytes of the body consumed, from the position the rows began at.
    std::size_t consumed() const;
    /// Reports the bytes (ASCII) or rows (binary) consumed to `meter` (not owned).
    void reportTo(ProgressMeter* meter);
    /// After the last rows: refuses (InputError) a column with values beyond float range,
    /// and notes the columns whose values were rounded to float, over every row read.
    void finish(std::vector<std::string>& notes) const;
    /// The text after the rows read (ASCII), for readers that go on past them.
    const TextScanner& text() const { return text_; }

  private:
    std::vector<Column> columns_;
    std::size_t count_ = 0, done_ = 0;
    // ASCII
    bool ascii_ = false;
    AsciiRows rows_;
    TextScanner text_{std::string_view(), ""};
    std::size_t textStart_ = 0;
    // binary
    ErrorLocation where_;
    const unsigned char* data_ = nullptr;
    std::size_t recordSize_ = 0;
    bool bigEndian_ = false;
    std::string file_;  // for errors
    ProgressMeter* meter_ = nullptr;
    std::vector<std::size_t> rounded_, overflowed_;  // per column, over the chunks
};

/// The next chunk of `rows` (ColumnRows::next) with its double coordinates made float
/// positions by `positions` and its wide colour channels made bytes by `colours`, for the
/// PCD and PLY chunk readers. Throws StreamRestart (with `decisions`, the origin found and
/// the colours' depth) when the read must start over.
bool nextColumnChunk(ColumnRows& rows, WidePositions& positions, ColourDepth& colours,
                     const StreamDecisions& decisions, const std::string& file, PointCloud& chunk,
                     std::size_t most);

/// How a finite double that float cannot hold is refused.
inline constexpr const char* kBeyondFloat = "beyond float range (magnitude up to 3.4e38)";

/// Decodes point i from a binary row (little endian unless bigEndian). A negative colour
/// or object index is an InputError naming point `first + i + 1` of `file`.
void decodeBinaryRow(const unsigned char* row, const std::vector<Binding>& bindings, std::size_t i,
                     bool bigEndian, const std::string& file, std::size_t first);

/// A column of an output file, and how to fetch its value for point i.
struct OutputColumn {
    std::string name;
    ScalarType type;
    enum class Source : std::uint8_t { Float, Byte, PackedRgb, UInt, Position, Double } source;
    const float* floats = nullptr;
    const std::uint8_t* bytes = nullptr;
    const std::uint32_t* uints = nullptr;
    std::size_t stride = 1;
    int axis = 0;  ///< Source::Position: origin + position, written as double
    double origin = 0;
    const double* doubles = nullptr;  ///< Source::Double (a double extra field)
};

/// Naming conventions of the output formats.
enum class Naming { Pcd, Ply, Bde };
/// The columns that represent every attribute of `cloud` (PCD: normal_x.., packed float
/// rgb; PLY and BDE: nx.., uchar red green blue). An extra field whose name the reader of
/// that format would take for an attribute (a float "rgb" in PCD, "red" or "object" in
/// BDE) is written as "<name>_value", with a note in `notes`, so that what BDE writes it
/// reads back with the same meaning.
/// With `absolute`, a cloud with an origin writes x y z as double absolute coordinates;
/// without (BDE, which stores the origin itself), as the float positions.
std::vector<OutputColumn> outputColumns(const PointCloud& cloud, Naming naming,
                                        std::vector<std::string>& notes, bool absolute = true);

/// The largest object index a PCD or PLY file of `points` points may hold: their objects
/// are made from the index alone (named by number), so it is bounded by the input's
/// size, and by 65535 for clouds smaller than that.
inline std::size_t maxObjectIndex(std::size_t points) {
    return std::max<std::size_t>(65535, points > 0 ? points - 1 : 0);
}

/// Refuses (UsageError, naming the format) to write an object index that the format's
/// reader would refuse: more objects than maxObjectIndex allows (write BDE instead).
void checkObjectIndexWritable(const PointCloud& cloud, const char* format);

/// Appends a float as the shortest text that reads back to the same bits ("nan" for NaN).
void appendFloatText(std::string& out, float value);
/// Appends a double as the shortest text that reads back to the same bits ("nan" for NaN).
void appendDoubleText(std::string& out, double value);
/// Appends point i's value of column c as shortest round-trip text.
void appendAsciiValue(std::string& out, const OutputColumn& c, std::size_t i);
/// Appends point i's value of column c in its binary type (little endian).
void appendBinaryValue(std::string& out, const OutputColumn& c, std::size_t i);
/// Appends the rows of points 0..n-1: binary (little endian) or ASCII lines of values
/// separated by spaces; one sink.rowDone() per row.
void appendRows(const std::vector<OutputColumn>& columns, std::size_t n, bool binary,
                ByteSink& sink);
/// Appends every point of `chunk` as appendRows does, in the columns outputColumns gives
/// (its notes were given with the header): the rows of the PCD and PLY row writers.
void appendPointRows(const PointCloud& chunk, Naming naming, bool binary, ByteSink& sink);

}  // namespace bde::io::detail

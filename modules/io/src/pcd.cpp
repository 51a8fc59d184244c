// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// PCD, PCL's point cloud format (header v.5 and 0.7; data ascii, binary and
// binary_compressed). PCL's io does the binary work: pcl::PCDReader::readBodyBinary
// (including the LZF decompression and field de-interleaving of binary_compressed) and
// pcl::PCDWriter's header generation and compressed writer. The header and ASCII rows
// are parsed here: PCL's ASCII reader turns a bad token into 0 via atof, and its
// readHeader allocates whatever POINTS claims before checking the file size.
#include <limits>
#include <sstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

namespace {

struct PcdField {
    std::string name;
    std::size_t size = 4;
    char type = 'F';
    std::size_t count = 1;
};

std::uint8_t pclDatatype(ScalarType t) {
    switch (t) {
        case ScalarType::Int8:
            return pcl::PCLPointField::INT8;
        case ScalarType::UInt8:
            return pcl::PCLPointField::UINT8;
        case ScalarType::Int16:
            return pcl::PCLPointField::INT16;
        case ScalarType::UInt16:
            return pcl::PCLPointField::UINT16;
        case ScalarType::Int32:
            return pcl::PCLPointField::INT32;
        case ScalarType::UInt32:
            return pcl::PCLPointField::UINT32;
        case ScalarType::Float32:
            return pcl::PCLPointField::FLOAT32;
        case ScalarType::Float64:
            return pcl::PCLPointField::FLOAT64;
    }
    return pcl::PCLPointField::FLOAT32;
}

bool scalarTypeOf(char type, std::size_t size, ScalarType& out) {
    switch (type) {
        case 'F':
            if (size == 4)
                out = ScalarType::Float32;
            else if (size == 8)
                out = ScalarType::Float64;
            else
                return false;
            return true;
        case 'I':
        case 'U': {
            const bool u = type == 'U';
            if (size == 1)
                out = u ? ScalarType::UInt8 : ScalarType::Int8;
            else if (size == 2)
                out = u ? ScalarType::UInt16 : ScalarType::Int16;
            else if (size == 4)
                out = u ? ScalarType::UInt32 : ScalarType::Int32;
            else
                return false;
            return true;
        }
        default:
            return false;
    }
}

// PCL prints its own errors to stderr; ours carry more context, so silence PCL's.
void quietPcl() {
    static const bool done = [] {
        pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
        return true;
    }();
    (void)done;
}

// What the header says.
struct PcdHeader {
    std::vector<PcdField> fields;
    std::uint64_t width = 0, height = 1, points = 0;
    bool sawSize = false, sawType = false, sawWidth = false, sawPoints = false;
    long pointsLine = 0;
    long countLine = -1;  // where COUNT was, for errors found once the header is whole
    Viewpoint viewpoint;
    std::string data;  // ascii, binary or binary_compressed
};

// The header, one method per keyword (as PDAL's PlyReader reads PLY's), up to DATA.
class PcdHeaderReader {
  public:
    explicit PcdHeaderReader(TextScanner& text) : text_(text) {}

    PcdHeader read() {
        while (h_.data.empty()) {
            text_.skipEmptyAndCommentLines();
            if (text_.atEnd()) text_.fail("header", "expected a DATA line, found end of file");
            key_ = std::string(text_.token());
            keyword();
        }
        checkComplete();
        return std::move(h_);
    }

  private:
    void keyword() {
        if (key_ == "VERSION") {
            text_.restOfLine();
            return;  // the rest of the line is the version, whatever it says
        }
        if (key_ == "FIELDS" || key_ == "COLUMNS")
            fieldNames();
        else if (key_ == "SIZE")
            sizes();
        else if (key_ == "TYPE")
            types();
        else if (key_ == "COUNT")
            counts();
        else if (key_ == "WIDTH")
            h_.width = text_.number<std::uint32_t>("WIDTH", "a width"), h_.sawWidth = true;
        else if (key_ == "HEIGHT")
            h_.height = text_.number<std::uint32_t>("HEIGHT", "a height");
        else if (key_ == "VIEWPOINT")
            viewpoint();
        else if (key_ == "POINTS")
            points();
        else if (key_ == "DATA")
            dataKind();
        else
            text_.fail(key_,
                       "unknown PCD header keyword, expected VERSION, FIELDS, SIZE, TYPE, "
                       "COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA");
        text_.expectLineEnd(key_);
    }

    // The rest of the line's tokens (at least one, at most kMaxColumns).
    std::vector<std::string> values(const std::string& what) {
        std::vector<std::string> v;
        while (!text_.atLineEnd()) {
            if (v.size() == kMaxColumns)
                text_.fail(key_, "more than " + std::to_string(kMaxColumns) +
                                     " values; BDE reads at most " + std::to_string(kMaxColumns) +
                                     " fields");
            v.emplace_back(text_.token());
        }
        if (v.empty()) text_.fail(key_, "expected " + what);
        return v;
    }
    // One value per field named by FIELDS.
    std::vector<std::string> perField(const std::string& what) {
        std::vector<std::string> v = values(what);
        if (h_.fields.empty()) text_.fail(key_, "expected FIELDS before " + key_);
        if (v.size() != h_.fields.size())
            text_.fail(key_, "expected " + std::to_string(h_.fields.size()) +
                                 " values (one per field), found " + std::to_string(v.size()));
        return v;
    }
    void fieldNames() {
        for (auto& f : values("field names")) h_.fields.push_back({f, 4, 'F', 1});
    }
    void sizes() {
        const auto v = perField("field sizes");
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (v[k] != "1" && v[k] != "2" && v[k] != "4" && v[k] != "8")
                text_.fail("SIZE", "expected 1, 2, 4 or 8 bytes for field '" + h_.fields[k].name +
                                       "', found '" + v[k] + "'");
            h_.fields[k].size = std::stoul(v[k]);
        }
        h_.sawSize = true;
    }
    void types() {
        const auto v = perField("field types");
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (v[k] != "F" && v[k] != "I" && v[k] != "U")
                text_.fail("TYPE", "expected F, I or U for field '" + h_.fields[k].name +
                                       "', found '" + v[k] + "'");
            h_.fields[k].type = v[k][0];
        }
        h_.sawType = true;
    }
    void counts() {
        h_.countLine = text_.line();
        const auto v = perField("field counts");
        for (std::size_t k = 0; k < v.size(); ++k) {
            std::size_t c = 0;
            TextScanner number(v[k], text_.file(), text_.line());
            if (!number.tryNumber(c) || c == 0 || c > kMaxColumns)
                text_.fail("COUNT", "expected a count in [1, " + std::to_string(kMaxColumns) +
                                        "] for field '" + h_.fields[k].name + "', found '" + v[k] +
                                        "'");
            h_.fields[k].count = c;
        }
    }
    void viewpoint() {
        float v[7];
        for (float& x : v) x = text_.number<float>("VIEWPOINT");
        h_.viewpoint.position = {v[0], v[1], v[2]};
        h_.viewpoint.orientation = Eigen::Quaternionf(v[3], v[4], v[5], v[6]);
    }
    void points() {
        h_.points = text_.number<std::uint64_t>("POINTS", "a point count");
        h_.sawPoints = true;
        h_.pointsLine = text_.line();
    }
    void dataKind() {
        h_.data = std::string(text_.token());
        if (h_.data != "ascii" && h_.data != "binary" && h_.data != "binary_compressed")
            text_.fail("DATA",
                       "expected ascii, binary or binary_compressed, found '" + h_.data + "'");
    }
    void checkComplete() {
        if (h_.fields.empty()) text_.fail("header", "expected a FIELDS line");
        if (!h_.sawSize || !h_.sawType) text_.fail("header", "expected SIZE and TYPE lines");
        if (!h_.sawWidth) text_.fail("header", "expected a WIDTH line");
        if (h_.height == 0) h_.height = 1;
        if (!h_.sawPoints) h_.points = h_.width * h_.height;
        if (h_.points != h_.width * h_.height)
            throw InputError(
                ErrorLocation{text_.file(), h_.pointsLine, -1, "POINTS"},
                "POINTS " + std::to_string(h_.points) +
                    " differs from WIDTH x HEIGHT = " + std::to_string(h_.width * h_.height));
    }

    TextScanner& text_;
    PcdHeader h_;
    std::string key_;  // the keyword of the line being read
};

// One column per scalar, at its byte offset in a binary row (pointStep: the row's size);
// a field with COUNT > 1 becomes name_0, name_1, ...
std::vector<Column> columnsOf(const PcdHeader& h, TextScanner& text, std::size_t& pointStep) {
    std::vector<Column> columns;
    pointStep = 0;
    for (const auto& f : h.fields) {
        ScalarType t;
        if (!scalarTypeOf(f.type, f.size, t))
            text.fail("TYPE", "unsupported type " + std::string(1, f.type) + " of size " +
                                  std::to_string(f.size) + " for field '" + f.name + "'");
        if (columns.size() + f.count > kMaxColumns)
            throw InputError(ErrorLocation{text.file(), h.countLine, -1, "COUNT"},
                             "the fields hold more than " + std::to_string(kMaxColumns) +
                                 " values per point; BDE reads at most " +
                                 std::to_string(kMaxColumns));
        for (std::size_t k = 0; k < f.count; ++k) {
            // PCL's padding field "_" stays "_" (skipped) whatever its COUNT.
            columns.push_back(
                {f.count == 1 || f.name == "_" ? f.name : f.name + "_" + std::to_string(k), t,
                 pointStep});
            pointStep += f.size;
        }
    }
    return columns;
}

// Refuses binary sizes the file cannot back before PCL copies or decompresses anything
// (readBodyBinary trusts the header).
void checkBinarySizes(std::string_view bytes, std::size_t dataIdx, std::size_t n,
                      std::size_t pointStep, bool compressed, const std::string& name,
                      const ErrorLocation& headerAt) {
    const std::size_t available = bytes.size() - dataIdx;
    if (pointStep == 0 || n > std::numeric_limits<std::uint32_t>::max() / pointStep)
        throw InputError(headerAt, "POINTS x point size exceeds the 4 GiB PCD limit");
    const std::size_t dataSize = n * pointStep;
    if (!compressed && dataSize > available)
        throw InputError(headerAt, "declares " + std::to_string(n) + " points of " +
                                       std::to_string(pointStep) + " bytes (" +
                                       std::to_string(dataSize) + " bytes), the file holds " +
                                       std::to_string(available) + " (truncated?)");
    if (!compressed || n == 0) return;
    const ErrorLocation sizesAt{name, -1, long(dataIdx), "binary_compressed"};
    if (available < 8)
        throw InputError(sizesAt, "expected the 8-byte compressed and uncompressed sizes");
    std::uint32_t compressedSize, uncompressedSize;
    std::memcpy(&compressedSize, bytes.data() + dataIdx, 4);
    std::memcpy(&uncompressedSize, bytes.data() + dataIdx + 4, 4);
    if (compressedSize > available - 8)
        throw InputError(sizesAt, "compressed size " + std::to_string(compressedSize) +
                                      " exceeds the " + std::to_string(available - 8) +
                                      " bytes left in the file (truncated?)");
    if (uncompressedSize != dataSize)
        throw InputError(ErrorLocation{name, -1, long(dataIdx + 4), "binary_compressed"},
                         "uncompressed size " + std::to_string(uncompressedSize) +
                             " differs from POINTS x point size = " + std::to_string(dataSize));
    // LZF expands at most about 88x (a 3-byte back reference copies 264 bytes).
    if (dataSize / 90 > compressedSize + 64)
        throw InputError(headerAt,
                         "declares " + std::to_string(dataSize) + " bytes of points, more than " +
                             std::to_string(compressedSize) + " compressed bytes can hold");
}

// The binary body de-interleaved into rows of pointStep bytes by PCL's reader (which also
// undoes binary_compressed's LZF and field-major layout).
std::vector<std::uint8_t> decodeBinaryBody(std::string_view bytes, std::size_t dataIdx,
                                           const PcdHeader& h, std::size_t pointStep,
                                           const std::string& name) {
    pcl::PCLPointCloud2 blob;
    blob.width = static_cast<std::uint32_t>(h.width);
    blob.height = static_cast<std::uint32_t>(h.height);
    blob.point_step = static_cast<std::uint32_t>(pointStep);
    blob.row_step = blob.point_step * blob.width;
    std::size_t offset = 0;
    for (const auto& f : h.fields) {
        pcl::PCLPointField pf;
        pf.name = f.name;
        pf.offset = static_cast<std::uint32_t>(offset);
        ScalarType t = ScalarType::Float32;
        scalarTypeOf(f.type, f.size, t);  // checked when the columns were made
        pf.datatype = pclDatatype(t);
        pf.count = static_cast<std::uint32_t>(f.count);
        offset += f.size * f.count;
        blob.fields.push_back(pf);
    }
    blob.data.resize(std::size_t(h.points) * pointStep);
    if (h.points == 0) return std::move(blob.data);
    pcl::PCDReader reader;
    const int rc =
        reader.readBodyBinary(reinterpret_cast<const unsigned char*>(bytes.data()), blob, 7,
                              h.data == "binary_compressed", static_cast<unsigned>(dataIdx));
    if (rc < 0)
        throw InputError(ErrorLocation{name, -1, long(dataIdx), h.data},
                         "PCL could not decode the " + h.data + " data (corrupt LZF stream?)");
    return std::move(blob.data);
}

// The points of a PCD body: ASCII rows, or binary rows in the file (binary) or in the
// buffer PCL decoded (binary_compressed).
class PcdChunks final : public PointChunks {
  public:
    PcdChunks(const PcdHeader& h, std::vector<Column> columns, std::size_t pointStep,
              const TextScanner& text, std::string_view bytes, const ErrorLocation& headerAt,
              const StreamDecisions& decisions, const Progress& progress)
        : name_(text.file()),
          viewpoint_(h.viewpoint),
          decisions_(decisions),
          positions_(decisions.origin),
          colours_(decisions.wideColour, "red green blue"),
          body_(text.offset()),
          meter_(progress, h.data == "ascii" ? bytes.size() : std::size_t(h.points)),
          rows_(makeRows(h, std::move(columns), pointStep, text, bytes, headerAt)) {
        declared = static_cast<std::size_t>(h.points);
        width = static_cast<std::uint32_t>(h.width);
        height = static_cast<std::uint32_t>(h.height);
        rows_.reportTo(&meter_);
    }

    bool next(PointCloud& chunk, std::size_t most) override {
        const bool more =
            nextColumnChunk(rows_, positions_, colours_, decisions_, name_, chunk, most);
        chunk.viewpoint = viewpoint_;
        return more;
    }
    void finish(ReadReport& report) override {
        meter_.finish();
        rows_.finish(report.notes);
        positions_.finish(report.notes);
        colours_.addNotes(report.notes);
    }
    std::size_t consumed() const override {
        return decoded_.empty() ? body_ + rows_.consumed() : 0;
    }

  private:
    ColumnRows makeRows(const PcdHeader& h, std::vector<Column> columns, std::size_t pointStep,
                        const TextScanner& text, std::string_view bytes,
                        const ErrorLocation& headerAt) {
        const std::size_t n = static_cast<std::size_t>(h.points);
        if (h.data == "ascii")
            return ColumnRows(std::move(columns), {n, headerAt, headerAt, "point", "points", true},
                              text);
        const bool compressed = h.data == "binary_compressed";
        checkBinarySizes(bytes, body_, n, pointStep, compressed, name_, headerAt);
        const auto* rows = reinterpret_cast<const unsigned char*>(bytes.data()) + body_;
        if (compressed) {
            decoded_ = decodeBinaryBody(bytes, body_, h, pointStep, name_);
            rows = decoded_.data();
        }
        return ColumnRows(std::move(columns), n, headerAt, rows, pointStep, false);
    }

    std::string name_;
    Viewpoint viewpoint_;
    StreamDecisions decisions_;
    WidePositions positions_;
    ColourDepth colours_;
    std::size_t body_;                   // where the body starts in the file
    std::vector<std::uint8_t> decoded_;  // binary_compressed: the rows PCL decoded
    ProgressMeter meter_;                // over the bytes of text, or the rows of a binary body
    ColumnRows rows_;
};

}  // namespace

std::unique_ptr<PointChunks> pcdChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress) {
    quietPcl();
    TextScanner text(bytes, name);
    const PcdHeader h = PcdHeaderReader(text).read();
    std::size_t pointStep = 0;
    std::vector<Column> columns = columnsOf(h, text, pointStep);
    for (const auto& f : h.fields)
        if (f.name == "rgba") report.notes.push_back("the alpha of field 'rgba' is not kept");
    const ErrorLocation headerAt{name, h.pointsLine > 0 ? h.pointsLine : -1, -1, "POINTS"};
    report.encoding = h.data;
    return std::make_unique<PcdChunks>(h, std::move(columns), pointStep, text, bytes, headerAt,
                                       decisions, progress);
}

PointCloud readPcd(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    return readAllChunks(*pcdChunks(bytes, name, report, {}, progress), report);
}

namespace {

// Refuses (UsageError) a cloud whose PCD the reader would refuse: more points than WIDTH
// (32-bit) holds, or a binary body of 4 GiB or more (PCL's 32-bit offsets).
void checkPcdWritable(const CloudSummary& s, std::size_t pointStep, bool binary) {
    constexpr std::size_t kMax32 = std::numeric_limits<std::uint32_t>::max();
    if (s.height <= 1 && s.points > kMax32)
        throw UsageError(std::to_string(s.points) + " points: a PCD holds at most " +
                         std::to_string(kMax32) + " (its WIDTH is 32-bit); write PLY or BDE");
    if (binary && pointStep > 0 && s.points > kMax32 / pointStep)
        throw UsageError(std::to_string(s.points) + " points of " + std::to_string(pointStep) +
                         " bytes: a binary PCD body is under 4 GiB; write ascii PCD, PLY or BDE");
}

// PCL's description of the rows: one field per column, interleaved, `s`'s layout.
pcl::PCLPointCloud2 pcdBlob(const std::vector<OutputColumn>& columns, const CloudSummary& s,
                            bool binary) {
    pcl::PCLPointCloud2 blob;
    std::size_t pointStep = 0;
    for (const auto& c : columns) {
        pcl::PCLPointField pf;
        pf.name = c.name;
        pf.offset = static_cast<std::uint32_t>(pointStep);
        pf.datatype = pclDatatype(c.type);
        pf.count = 1;
        blob.fields.push_back(pf);
        pointStep += scalarSize(c.type);
    }
    checkPcdWritable(s, pointStep, binary);
    const bool organized = s.height > 1;
    blob.width = organized ? s.width : static_cast<std::uint32_t>(s.points);
    blob.height = organized ? s.height : 1;
    blob.point_step = static_cast<std::uint32_t>(pointStep);
    blob.row_step = blob.point_step * blob.width;
    blob.is_dense = s.dense;
    return blob;
}

// The columns of a PCD file and the notes on what PCD cannot hold.
std::vector<OutputColumn> pcdColumns(const PointCloud& cloud, std::vector<std::string>& notes) {
    if (!cloud.objects.empty())
        notes.push_back(
            "PCD has no objects; their names, transforms and materials are not "
            "written (use BDE for those)");
    checkObjectIndexWritable(cloud, "PCD");
    return outputColumns(cloud, Naming::Pcd, notes);
}

// ascii and binary PCD: PCL's header, then the rows as they come.
class PcdRowWriter final : public RowWriter {
  public:
    explicit PcdRowWriter(bool binary) : binary_(binary) {}

    std::string header(const PointCloud& prototype, const CloudSummary& summary,
                       std::vector<std::string>& notes) override {
        quietPcl();
        const pcl::PCLPointCloud2 blob = pcdBlob(pcdColumns(prototype, notes), summary, binary_);
        const Eigen::Vector4f origin(prototype.viewpoint.position.x(),
                                     prototype.viewpoint.position.y(),
                                     prototype.viewpoint.position.z(), 0.0f);
        const Eigen::Quaternionf& orientation = prototype.viewpoint.orientation;
        pcl::PCDWriter writer;
        // PCL's header generators stop before the DATA line; its writers add it.
        return binary_ ? writer.generateHeaderBinary(blob, origin, orientation) + "DATA binary\n"
                       : writer.generateHeaderASCII(blob, origin, orientation) + "DATA ascii\n";
    }

    void rows(const PointCloud& chunk, ByteSink& sink) override {
        appendPointRows(chunk, Naming::Pcd, binary_, sink);
    }

  private:
    bool binary_;
};

}  // namespace

std::unique_ptr<RowWriter> pcdRowWriter(bool binary) {
    return std::make_unique<PcdRowWriter>(binary);
}

void writePcd(const PointCloud& cloud, Encoding encoding, ByteSink& sink,
              std::vector<std::string>& notes) {
    if (encoding != Encoding::BinaryCompressed) {
        PcdRowWriter writer(encoding == Encoding::Binary);
        writeAllRows(writer, cloud, sink, notes);
        return;
    }
    // binary_compressed: PCL compresses the whole interleaved blob at once.
    quietPcl();
    const std::vector<OutputColumn> columns = pcdColumns(cloud, notes);
    pcl::PCLPointCloud2 blob = pcdBlob(columns, CloudSummary::of(cloud), true);
    std::string rows;
    rows.reserve(cloud.size() * blob.point_step);
    for (std::size_t i = 0; i < cloud.size(); ++i)
        for (const auto& c : columns) appendBinaryValue(rows, c, i);
    blob.data.assign(rows.begin(), rows.end());
    const Eigen::Vector4f origin(cloud.viewpoint.position.x(), cloud.viewpoint.position.y(),
                                 cloud.viewpoint.position.z(), 0.0f);
    std::ostringstream os;
    if (pcl::PCDWriter().writeBinaryCompressed(os, blob, origin, cloud.viewpoint.orientation) != 0)
        throw InternalError("PCL failed to write binary_compressed PCD data");
    sink.buffer += os.str();
    sink.rowDone();
}

}  // namespace bde::io::detail

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// PLY (Turk's polygon file format): ascii, binary_little_endian and binary_big_endian.
// The vertex element becomes the cloud; every other element (faces, a scanner's
// range_grid) is skipped with a note. Parsed here rather than with pcl::PLYReader so
// that a bad token is an error with its line (not a silent 0), a header's counts are
// checked against the file size before any allocation, and ASCII parses at from_chars
// speed; tests/io cross-check the result against PCL's reader.
#include <algorithm>
#include <cstring>

#include "bde/version.h"

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

namespace {

struct Property {
    std::string name;
    ScalarType type = ScalarType::Float32;
    bool isList = false;
    ScalarType countType = ScalarType::UInt8;  // list length type
};

struct Element {
    std::string name;
    std::size_t count = 0;
    long line = 0;  // header line, for messages
    std::vector<Property> properties;
};

bool parseScalarType(std::string_view s, ScalarType& t) {
    static const struct {
        const char* a;
        const char* b;
        ScalarType type;
    } kTypes[] = {
        {"char", "int8", ScalarType::Int8},        {"uchar", "uint8", ScalarType::UInt8},
        {"short", "int16", ScalarType::Int16},     {"ushort", "uint16", ScalarType::UInt16},
        {"int", "int32", ScalarType::Int32},       {"uint", "uint32", ScalarType::UInt32},
        {"float", "float32", ScalarType::Float32}, {"double", "float64", ScalarType::Float64}};
    for (const auto& k : kTypes)
        if (s == k.a || s == k.b) {
            t = k.type;
            return true;
        }
    return false;
}

std::uint64_t loadCount(const unsigned char* p, ScalarType type, bool bigEndian) {
    unsigned char b[8] = {};
    std::size_t n = scalarSize(type);
    std::memcpy(b, p, n);
    if (bigEndian) std::reverse(b, b + n);
    switch (type) {
        case ScalarType::Int8:
            return std::uint64_t(std::max<std::int8_t>(0, std::int8_t(b[0])));
        case ScalarType::Int16: {
            std::int16_t v;
            std::memcpy(&v, b, 2);
            return v < 0 ? 0 : std::uint64_t(v);
        }
        case ScalarType::Int32: {
            std::int32_t v;
            std::memcpy(&v, b, 4);
            return v < 0 ? 0 : std::uint64_t(v);
        }
        case ScalarType::UInt8:
            return b[0];
        case ScalarType::UInt16: {
            std::uint16_t v;
            std::memcpy(&v, b, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, b, 4);
            return v;
        }
    }
}

// Skips one element's records in a binary body starting at `pos`; returns the new position.
std::size_t skipBinaryElement(std::string_view body, std::size_t pos, const Element& e,
                              bool bigEndian, const std::string& name, std::size_t bodyStart) {
    bool fixed = true;
    std::size_t recordSize = 0;
    for (const auto& p : e.properties) {
        fixed = fixed && !p.isList;
        recordSize += scalarSize(p.type);
    }
    auto truncated = [&](std::size_t at) {
        throw InputError(ErrorLocation{name, -1, long(bodyStart + at), "element " + e.name},
                         "file ends inside element '" + e.name + "' (expected " +
                             std::to_string(e.count) + " records)");
    };
    if (fixed) {
        if (recordSize != 0 && e.count > (body.size() - pos) / recordSize) truncated(body.size());
        return pos + e.count * recordSize;
    }
    for (std::size_t r = 0; r < e.count; ++r)
        for (const auto& p : e.properties) {
            if (!p.isList) {
                pos += scalarSize(p.type);
                continue;
            }
            std::size_t cs = scalarSize(p.countType);
            if (pos + cs > body.size()) truncated(pos);
            std::uint64_t items = loadCount(
                reinterpret_cast<const unsigned char*>(body.data()) + pos, p.countType, bigEndian);
            pos += cs;
            if (items > (body.size() - pos) / scalarSize(p.type)) truncated(pos);
            pos += items * scalarSize(p.type);
        }
    if (pos > body.size()) truncated(body.size());
    return pos;
}

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::Ascii;
    std::vector<Element> elements;
    std::size_t bodyStart = 0;  // byte offset of the body
    long bodyLine = 0;          // its first line, for ASCII errors
};

// The header, one method per keyword (as PDAL's PlyReader), up to end_header.
class PlyHeaderReader {
  public:
    explicit PlyHeaderReader(TextScanner& text) : text_(text) {}

    PlyHeader read() {
        if (text_.token() != "ply")
            text_.fail("", "expected the PLY magic 'ply' on the first line");
        text_.expectLineEnd("magic");
        for (;;) {
            if (text_.atEnd()) text_.fail("header", "expected 'end_header', found end of file");
            const std::string key(text_.token());
            if (key == "end_header") {
                text_.expectLineEnd("end_header");  // the body starts after its newline
                break;
            }
            if (key == "comment" || key == "obj_info" || key.empty())
                text_.restOfLine();
            else if (key == "format")
                format();
            else if (key == "element")
                element();
            else if (key == "property")
                property();
            else
                text_.fail("header", "unknown header keyword '" + key + "'");
        }
        if (!sawFormat_) text_.fail("header", "expected a 'format' line");
        h_.bodyStart = text_.offset();
        h_.bodyLine = text_.line();
        return std::move(h_);
    }

  private:
    void format() {
        const std::string f(text_.token());
        if (f == "ascii")
            h_.encoding = PlyEncoding::Ascii;
        else if (f == "binary_little_endian")
            h_.encoding = PlyEncoding::LittleEndian;
        else if (f == "binary_big_endian")
            h_.encoding = PlyEncoding::BigEndian;
        else
            text_.fail("format",
                       "unknown format '" + f +
                           "', expected ascii, binary_little_endian or binary_big_endian");
        const std::string v(text_.token());
        if (v != "1.0") text_.fail("format", "unsupported PLY version '" + v + "', expected 1.0");
        text_.expectLineEnd("format");
        sawFormat_ = true;
    }
    void element() {
        Element e;
        e.name = std::string(text_.token());
        if (e.name.empty()) text_.fail("element", "expected an element name");
        e.count = text_.number<std::size_t>("element " + e.name, "an element count");
        e.line = text_.line();
        text_.expectLineEnd("element " + e.name);
        h_.elements.push_back(std::move(e));
    }
    void property() {
        if (h_.elements.empty()) text_.fail("property", "property before any element");
        Element& e = h_.elements.back();
        if (e.properties.size() == kMaxColumns)
            text_.fail("property", "more than " + std::to_string(kMaxColumns) +
                                       " properties in element '" + e.name +
                                       "'; BDE reads at most " + std::to_string(kMaxColumns));
        Property p;
        std::string t(text_.token());
        if (t == "list") {
            p.isList = true;
            const std::string ct(text_.token());
            if (!parseScalarType(ct, p.countType) || !isInteger(p.countType))
                text_.fail("property", "expected an integer list count type, found '" + ct + "'");
            t = std::string(text_.token());
        }
        if (!parseScalarType(t, p.type))
            text_.fail("property", "unknown property type '" + t + "'");
        p.name = std::string(text_.token());
        if (p.name.empty()) text_.fail("property", "expected a property name");
        text_.expectLineEnd("property " + p.name);
        e.properties.push_back(std::move(p));
    }

    TextScanner& text_;
    PlyHeader h_;
    bool sawFormat_ = false;
};

// The first element named "vertex" (without list properties); the others are noted as
// skipped.
const Element& vertexElement(const PlyHeader& h, const std::string& name, ReadReport& report) {
    const Element* vertex = nullptr;
    for (const auto& e : h.elements) {
        if (e.name == "vertex" && !vertex) {
            vertex = &e;
            for (const auto& p : e.properties)
                if (p.isList)
                    throw InputError(ErrorLocation{name, e.line, -1, "property " + p.name},
                                     "list properties in the vertex element are not supported");
        } else {
            report.notes.push_back("skipped PLY element '" + e.name + "' (" +
                                   std::to_string(e.count) + " entries)");
        }
    }
    if (!vertex) throw InputError(ErrorLocation{name, -1, -1, "header"}, "no 'vertex' element");
    return *vertex;
}

// The vertex rows of a PLY body. ASCII: the elements before the vertex element take one
// line per record. Binary: they are skipped record by record (their lists make their size
// known only then), and the vertex records are checked against the bytes left.
ColumnRows vertexRows(std::string_view body, const PlyHeader& h, const Element& vertex,
                      std::vector<Column> columns, std::size_t recordSize, const std::string& name,
                      std::size_t& rowsStart) {
    const ErrorLocation headerAt{name, vertex.line, -1, "element vertex"};
    if (h.encoding == PlyEncoding::Ascii) {
        TextScanner rows(body, name, h.bodyLine);
        for (const auto& e : h.elements) {
            if (&e == &vertex) break;
            for (std::size_t r = 0; r < e.count; ++r) {
                if (rows.atEnd())
                    rows.fail("element " + e.name, "file ends inside element '" + e.name + "'");
                rows.nextLine();
            }
        }
        rowsStart = rows.offset();
        return ColumnRows(std::move(columns),
                          {vertex.count, headerAt, headerAt, "vertex", "vertices", false}, rows);
    }
    const bool bigEndian = h.encoding == PlyEncoding::BigEndian;
    std::size_t pos = 0;
    for (const auto& e : h.elements) {
        if (&e == &vertex) break;
        pos = skipBinaryElement(body, pos, e, bigEndian, name, h.bodyStart);
    }
    const std::size_t n = vertex.count, room = recordSize ? (body.size() - pos) / recordSize : 0;
    if (n > room)
        throw InputError(headerAt, "declares " + std::to_string(n) + " vertices of " +
                                       std::to_string(recordSize) + " bytes, the file holds " +
                                       std::to_string(room) + " (truncated?)");
    rowsStart = pos;
    return ColumnRows(std::move(columns), n, headerAt,
                      reinterpret_cast<const unsigned char*>(body.data()) + pos, recordSize,
                      bigEndian);
}

class PlyChunks final : public PointChunks {
  public:
    PlyChunks(std::string_view body, const PlyHeader& h, const Element& vertex,
              std::vector<Column> columns, std::size_t recordSize, const std::string& name,
              const StreamDecisions& decisions, const Progress& progress)
        : name_(name),
          decisions_(decisions),
          positions_(decisions.origin),
          colours_(decisions.wideColour, "red green blue"),
          bodyStart_(h.bodyStart),
          meter_(progress, h.encoding == PlyEncoding::Ascii ? body.size() : vertex.count),
          rows_(vertexRows(body, h, vertex, std::move(columns), recordSize, name, rowsStart_)) {
        declared = vertex.count;
        width = static_cast<std::uint32_t>(vertex.count);
        rows_.reportTo(&meter_);
    }

    bool next(PointCloud& chunk, std::size_t most) override {
        return nextColumnChunk(rows_, positions_, colours_, decisions_, name_, chunk, most);
    }
    void finish(ReadReport& report) override {
        meter_.finish();
        rows_.finish(report.notes);
        positions_.finish(report.notes);
        colours_.addNotes(report.notes);
    }
    std::size_t consumed() const override { return bodyStart_ + rowsStart_ + rows_.consumed(); }

  private:
    std::string name_;
    StreamDecisions decisions_;
    WidePositions positions_;
    ColourDepth colours_;
    std::size_t bodyStart_, rowsStart_ = 0;
    ProgressMeter meter_;  // over the bytes of text, or the vertex records
    ColumnRows rows_;
};

}  // namespace

std::unique_ptr<PointChunks> plyChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress) {
    TextScanner text(bytes, name);
    const PlyHeader h = PlyHeaderReader(text).read();
    const Element& vertex = vertexElement(h, name, report);
    std::vector<Column> columns;
    std::size_t recordSize = 0;
    for (const auto& p : vertex.properties) {
        columns.push_back({p.name, p.type, recordSize});
        recordSize += scalarSize(p.type);
    }
    report.encoding = h.encoding == PlyEncoding::Ascii       ? "ascii"
                      : h.encoding == PlyEncoding::BigEndian ? "binary_big_endian"
                                                             : "binary_little_endian";
    return std::make_unique<PlyChunks>(bytes.substr(h.bodyStart), h, vertex, std::move(columns),
                                       recordSize, name, decisions, progress);
}

PointCloud readPly(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    return readAllChunks(*plyChunks(bytes, name, report, {}, progress), report);
}

namespace {

// PLY's header (one vertex element, a property per column), then the rows as they come.
class PlyRowWriter final : public RowWriter {
  public:
    explicit PlyRowWriter(bool binary) : binary_(binary) {}

    std::string header(const PointCloud& prototype, const CloudSummary& summary,
                       std::vector<std::string>& notes) override {
        if (!prototype.viewpoint.isDefault()) notes.push_back("PLY has no viewpoint; not written");
        if (!prototype.objects.empty())
            notes.push_back(
                "PLY has no objects; their names, transforms and materials are not "
                "written (use BDE for those)");
        if (summary.height > 1)
            notes.push_back("PLY output is unorganized (width x height not written)");
        checkObjectIndexWritable(prototype, "PLY");
        std::string out = "ply\nformat ";
        out += binary_ ? "binary_little_endian" : "ascii";
        out += " 1.0\ncomment written by BDE " BDE_VERSION_STRING "\nelement vertex ";
        out += std::to_string(summary.points) + '\n';
        for (const auto& c : outputColumns(prototype, Naming::Ply, notes)) {
            const char* type = c.type == ScalarType::UInt8     ? "uchar"
                               : c.type == ScalarType::UInt32  ? "uint"
                               : c.type == ScalarType::Float64 ? "double"
                                                               : "float";
            out += std::string("property ") + type + ' ' + c.name + '\n';
        }
        return out + "end_header\n";
    }

    void rows(const PointCloud& chunk, ByteSink& sink) override {
        appendPointRows(chunk, Naming::Ply, binary_, sink);
    }

  private:
    bool binary_;
};

}  // namespace

std::unique_ptr<RowWriter> plyRowWriter(bool binary) {
    return std::make_unique<PlyRowWriter>(binary);
}

void writePly(const PointCloud& cloud, bool binary, ByteSink& sink,
              std::vector<std::string>& notes) {
    PlyRowWriter writer(binary);
    writeAllRows(writer, cloud, sink, notes);
}

}  // namespace bde::io::detail

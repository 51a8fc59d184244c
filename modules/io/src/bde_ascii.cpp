// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// BDE ASCII clouds, versions 1 (the thesis's layout) and 2 (keyword-tagged, several
// objects). The grammar of both is specified in docs/formats.md.
#include <algorithm>
#include <charconv>
#include <cmath>

#include "bde/version.h"

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

namespace {

Eigen::Vector3f readTriple(TextScanner& text, const std::string& field) {
    Eigen::Vector3f v;
    for (int k = 0; k < 3; ++k) v[k] = text.finiteNumber<float>(field);
    return v;
}

// ---- version 1 -------------------------------------------------------------------------

// The object's lines before the count: six triples (translation, rotation, scale,
// ambient, diffuse, specular), then "phong emission".
CloudObject readVersion1Object(TextScanner& text) {
    CloudObject object;
    object.name = "object";
    struct Line {
        const char* field;
        Eigen::Vector3f* value;
    } lines[] = {
        {"translation", &object.transform.translate}, {"rotation", &object.transform.rotate},
        {"scale", &object.transform.scale},           {"ambient", &object.material.ambient},
        {"diffuse", &object.material.diffuse},        {"specular", &object.material.specular}};
    for (const Line& l : lines) {
        text.skipEmptyAndCommentLines();
        *l.value = readTriple(text, l.field);
        text.expectLineEnd(l.field);
    }
    // "phong emission": the emission is one grey value (the thesis) or an RGB triple.
    text.skipEmptyAndCommentLines();
    object.material.phong = text.finiteNumber<float>("phong exponent");
    float e0 = text.finiteNumber<float>("emission");
    if (text.atLineEnd()) {
        object.material.emission.setConstant(e0);
    } else {
        object.material.emission = {e0, text.finiteNumber<float>("emission"),
                                    text.finiteNumber<float>("emission")};
    }
    text.expectLineEnd("emission");
    return object;
}

// The n surfel lines after the count (on line countLine) into `cloud`. Each is "x y z",
// "x y z rgb", "x y z nx ny nz" or "x y z nx ny nz rgb"; the first one fixes the layout.
void readVersion1Surfels(TextScanner& text, std::size_t n, long countLine, PointCloud& cloud) {
    // Never reserve more than the text can hold: a row has at least 3 values.
    const std::size_t capacity = asciiRowCapacity(n, text.remaining().size(), 3);
    int columns = 0;
    for (std::size_t i = 0; i < n; ++i) {
        text.skipEmptyAndCommentLines();
        const std::string field = "surfel " + std::to_string(i + 1);
        if (text.atEnd() || i == capacity)
            throwEndsEarly(ErrorLocation{text.file(), countLine, -1, "point count"}, n, "surfels",
                           i);
        float v[7];
        int k = 0;
        while (!text.atLineEnd()) {
            if (k == 7) text.fail(field, "expected at most 7 values (x y z nx ny nz rgb)");
            v[k] = text.number<float>(field);
            ++k;
        }
        if (columns == 0) {
            if (k != 3 && k != 4 && k != 6 && k != 7)
                text.fail(field, "expected 3, 4, 6 or 7 values (x y z [nx ny nz] [rgb]), found " +
                                     std::to_string(k));
            columns = k;
            cloud.positions.reserve(3 * capacity);
            if (k >= 6) cloud.normals.reserve(3 * capacity);
            if (k == 4 || k == 7) cloud.colors.reserve(3 * capacity);
        } else if (k != columns) {
            text.fail(field, "expected " + std::to_string(columns) +
                                 " values like the first surfel, found " + std::to_string(k));
        }
        text.nextLine();
        cloud.positions.insert(cloud.positions.end(), v, v + 3);
        if (columns >= 6) cloud.normals.insert(cloud.normals.end(), v + 3, v + 6);
        if (columns == 4 || columns == 7) {
            std::uint8_t rgb[3];
            unpackRgbFloat(v[columns - 1], rgb[0], rgb[1], rgb[2]);
            cloud.colors.insert(cloud.colors.end(), rgb, rgb + 3);
        }
    }
}

PointCloud readVersion1(TextScanner& text, ReadReport& report) {
    const CloudObject object = readVersion1Object(text);
    text.skipEmptyAndCommentLines();
    long long count = text.number<long long>("point count", "a non-negative point count");
    if (count < 0) text.fail("point count", "expected a non-negative point count");
    text.expectLineEnd("point count");
    const long countLine = text.line() - 1;

    PointCloud cloud;
    readVersion1Surfels(text, static_cast<std::size_t>(count), countLine, cloud);
    text.skipEmptyAndCommentLines();
    if (!text.atEnd())
        text.fail("", "expected end of file after " + std::to_string(count) + " surfels");
    cloud.objects.push_back(object);
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    report.encoding = "ascii v1";
    return cloud;
}

// ---- version 2 -------------------------------------------------------------------------

void readTransform(TextScanner& text, Transform& t) {
    while (!text.atLineEnd()) {
        std::string key(text.token());
        if (key == "translate")
            t.translate = readTriple(text, "transform translate");
        else if (key == "rotate")
            t.rotate = readTriple(text, "transform rotate");
        else if (key == "scale")
            t.scale = readTriple(text, "transform scale");
        else
            text.fail("transform",
                      "unknown key '" + key + "', expected translate, rotate or scale");
    }
}

void readMaterial(TextScanner& text, Material& m) {
    while (!text.atLineEnd()) {
        std::string key(text.token());
        if (key == "ambient")
            m.ambient = readTriple(text, "material ambient");
        else if (key == "diffuse")
            m.diffuse = readTriple(text, "material diffuse");
        else if (key == "specular")
            m.specular = readTriple(text, "material specular");
        else if (key == "phong")
            m.phong = text.finiteNumber<float>("material phong");
        else if (key == "emission")
            m.emission = readTriple(text, "material emission");
        else
            text.fail("material", "unknown key '" + key +
                                      "', expected ambient, diffuse, specular, phong or emission");
    }
}

// Version 2, one method per keyword; points blocks append to the cloud, each in the
// object declared last (if any).
class Version2Reader {
  public:
    explicit Version2Reader(TextScanner& text) : text_(text) {}

    PointCloud read() {
        for (;;) {
            text_.skipEmptyAndCommentLines();
            if (text_.atEnd()) break;
            const std::string key(text_.token());
            if (key == "points")
                points();
            else
                keyword(key);
        }
        return finish();
    }

    // Streamed (BdeChunks): the lines up to the next points block; its rows, with the text
    // at the first of them, or none at the end of the file. The header must be whole by the
    // first block: a line that would change what earlier blocks were handed out with, or
    // an object (its points are blocks in object order), ends the attempt for a whole read.
    std::optional<ColumnRows> nextBlock() {
        for (;;) {
            text_.skipEmptyAndCommentLines();
            if (text_.atEnd()) return std::nullopt;
            const std::string key(text_.token());
            if (key == "points") {
                sawPoints_ = true;
                return blockRows();
            }
            if (sawPoints_ || key == "object") throw StreamRestart{wholeRead()};
            keyword(key);
        }
    }
    // The header read so far: fields bound to no point, origin, grid, viewpoint.
    PointCloud header() const {
        requireFields();
        PointCloud h;
        bindColumns(columns_, 0, h, inFile(text_.file()));
        h.origin = cloud_.origin;
        h.grid = cloud_.grid;
        h.viewpoint = cloud_.viewpoint;
        return h;
    }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    // Refuses an organized line that disagrees with the points read.
    void checkOrganized(std::size_t points) const {
        if (organizedLine_ > 0 && std::size_t(width_) * height_ != points)
            throw InputError(ErrorLocation{text_.file(), organizedLine_, -1, "organized"},
                             "width x height = " + std::to_string(std::size_t(width_) * height_) +
                                 " differs from the " + std::to_string(points) + " points");
    }

  private:
    static StreamDecisions wholeRead() {
        StreamDecisions d;
        d.readWhole = true;
        return d;
    }
    // Every line but points, one method per keyword.
    void keyword(const std::string& key) {
        if (key == "fields")
            fields();
        else if (key == "viewpoint")
            viewpoint();
        else if (key == "origin")
            origin();
        else if (key == "grid")
            grid();
        else if (key == "organized")
            organized();
        else if (key == "object")
            object();
        else if (key == "transform" || key == "material")
            objectProperty(key);
        else
            text_.fail(key,
                       "unknown keyword, expected fields, viewpoint, origin, grid, "
                       "organized, object, transform, material or points");
    }
    void fields() {
        if (!columns_.empty()) text_.fail("fields", "the fields line appears twice");
        while (!text_.atLineEnd()) {
            if (columns_.size() == kMaxColumns)
                text_.fail("fields", "more than " + std::to_string(kMaxColumns) +
                                         " fields; BDE reads at most " +
                                         std::to_string(kMaxColumns));
            const std::string f(text_.token());
            if (f == "object" || f == "rgb" || f == "rgba")
                text_.fail("fields",
                           "field '" + f + "' is not allowed in version 2 (" +
                               (f == "object" ? "objects are blocks" : "colour is red green blue") +
                               ")");
            columns_.push_back(fieldColumn(f));
        }
        PointCloud probe;  // checks names now, with the line number at hand
        bindColumns(columns_, 0, probe, ErrorLocation{text_.file(), text_.line(), -1, "fields"});
        text_.nextLine();
    }
    // The column a fields entry names: red green blue are bytes, "NAME:double" a double
    // extra field, everything else float.
    Column fieldColumn(const std::string& entry) {
        const std::string_view suffix = ":double";
        if (entry.size() > suffix.size() &&
            entry.compare(entry.size() - suffix.size(), suffix.size(), suffix) == 0) {
            std::string name = entry.substr(0, entry.size() - suffix.size());
            if (namesAttribute(name))
                text_.fail("fields", "'" + entry +
                                         "': only extra fields are double (positions keep "
                                         "their precision through origin)");
            return {name, ScalarType::Float64, 0};
        }
        const bool channel = entry == "red" || entry == "green" || entry == "blue";
        return {entry, channel ? ScalarType::UInt8 : ScalarType::Float32, 0};
    }
    void viewpoint() {
        const Eigen::Vector3f p = readTriple(text_, "viewpoint");
        float q[4];
        for (float& v : q) v = text_.number<float>("viewpoint");
        cloud_.viewpoint.position = p;
        cloud_.viewpoint.orientation = Eigen::Quaternionf(q[0], q[1], q[2], q[3]);
        text_.expectLineEnd("viewpoint");
    }
    void origin() {
        for (int k = 0; k < 3; ++k) cloud_.origin[k] = text_.number<double>("origin");
        if (!cloud_.origin.allFinite()) text_.fail("origin", "expected three finite numbers");
        text_.expectLineEnd("origin");
    }
    void grid() {
        for (int k = 0; k < 3; ++k) cloud_.grid.scale[k] = text_.number<double>("grid scale");
        for (int k = 0; k < 3; ++k) cloud_.grid.offset[k] = text_.number<double>("grid offset");
        if (!cloud_.grid.scale.allFinite() || !cloud_.grid.offset.allFinite() ||
            (cloud_.grid.scale.array() == 0).any())
            text_.fail("grid", "expected three finite non-zero scales and three finite offsets");
        text_.expectLineEnd("grid");
    }
    void organized() {
        width_ = text_.number<std::uint32_t>("organized", "a width");
        height_ = text_.number<std::uint32_t>("organized", "a height");
        if (width_ == 0 || height_ == 0) text_.fail("organized", "expected width and height >= 1");
        organizedLine_ = text_.line();
        text_.expectLineEnd("organized");
    }
    void object() {
        CloudObject object;
        object.name = std::string(text_.restOfLine());  // moves to the next line
        if (object.name.empty()) text_.fail("object", "expected an object name");
        if (sawPoints_ && !inObject_)
            text_.fail("object",
                       "points before the first object; put every points block in an object, "
                       "or use none");
        cloud_.objects.push_back(object);
        inObject_ = true;
    }
    void objectProperty(const std::string& key) {
        if (!inObject_) text_.fail(key, "expected an object line before " + key);
        if (key == "transform")
            readTransform(text_, cloud_.objects.back().transform);
        else
            readMaterial(text_, cloud_.objects.back().material);
        text_.nextLine();
    }
    // The rows of the points block whose keyword was just read: its count, checked.
    ColumnRows blockRows() {
        if (columns_.empty()) text_.fail("points", "expected a fields line before points");
        const long long count = text_.number<long long>("points", "a point count");
        if (count < 0) text_.fail("points", "expected a non-negative point count");
        text_.expectLineEnd("points");
        const long countLine = text_.line() - 1;
        return ColumnRows(
            columns_,
            {static_cast<std::size_t>(count), ErrorLocation{text_.file(), countLine, -1, "points"},
             ErrorLocation{text_.file(), countLine, -1, "fields"}, "point", "points", true},
            text_);
    }
    void points() {
        ColumnRows rows = blockRows();
        const std::size_t n = rows.count();
        PointCloud part;
        std::vector<double> wide;  // stays empty: BDE's positions are float, its origin given
        std::vector<std::uint32_t> colourValues;  // stays empty: BDE's channels are bytes
        rows.next(part, n, wide, colourValues);
        text_ = rows.text();
        if (inObject_)
            cloud_.objectIndex.insert(cloud_.objectIndex.end(), n,
                                      static_cast<std::uint32_t>(cloud_.objects.size() - 1));
        if (!sawPoints_)
            adoptArrays(std::move(part));  // the first block sets the attribute arrays
        else
            appendPoints(cloud_, part);  // same fields: the one fields line
        sawPoints_ = true;
    }
    // The cloud takes `first`'s attribute arrays, keeping what the header lines set.
    void adoptArrays(PointCloud first) {
        first.objects = std::move(cloud_.objects);
        first.objectIndex = std::move(cloud_.objectIndex);
        first.viewpoint = cloud_.viewpoint;
        first.origin = cloud_.origin;
        first.grid = cloud_.grid;
        cloud_ = std::move(first);
    }
    void requireFields() const {
        if (columns_.empty())
            text_.fail("", "expected a fields line and at least one points block");
    }
    PointCloud finish() {
        requireFields();
        if (!sawPoints_) {
            PointCloud empty;
            bindColumns(columns_, 0, empty, inFile(text_.file()));
            adoptArrays(std::move(empty));
        }
        // One object: the index adds nothing (every point is in object 0).
        if (cloud_.objects.size() <= 1) cloud_.objectIndex.clear();
        cloud_.width = static_cast<std::uint32_t>(cloud_.size());
        checkOrganized(cloud_.size());
        if (organizedLine_ > 0) {
            cloud_.width = width_;
            cloud_.height = height_;
        }
        return std::move(cloud_);
    }

    TextScanner& text_;
    PointCloud cloud_;
    std::vector<Column> columns_;
    bool inObject_ = false, sawPoints_ = false;
    std::uint32_t width_ = 0, height_ = 1;
    long organizedLine_ = 0;  // > 0: an organized line was read
};

PointCloud readVersion2(TextScanner& text, ReadReport& report) {
    PointCloud cloud = Version2Reader(text).read();
    report.encoding = "ascii v2";
    return cloud;
}

// The first line: the version, 1 or 2.
long long readVersionLine(TextScanner& text) {
    text.skipEmptyAndCommentLines();
    long long version = 0;
    if (!text.tryNumber(version)) text.failExpected("version", "a BDE version number (1 or 2)");
    if (version != 1 && version != 2)
        text.fail("version",
                  "unknown BDE version " + std::to_string(version) + ", expected 1 or 2");
    text.expectLineEnd("version");
    return version;
}

// A version 2 file a points block at a time (Version2Reader::nextBlock): files without
// objects whose header lines all come before the first block, as BDE writes them.
class BdeChunks final : public PointChunks {
  public:
    BdeChunks(std::string_view bytes, const std::string& name, const Progress& progress)
        : text_(bytes, name), meter_(progress, bytes.size()), reader_(text_) {
        text_.reportTo(&meter_);
    }

    // Reads the header up to the first block; false for version 1 (read whole).
    bool open() {
        if (readVersionLine(text_) != 2) return false;
        startBlock();
        return true;
    }
    bool next(PointCloud& chunk, std::size_t most) override {
        while (rows_ && rows_->done() == rows_->count()) {
            text_ = rows_->text();
            startBlock();
        }
        if (!rows_) {
            chunk = header_;
            return false;
        }
        std::vector<double> wide;                 // stays empty: BDE's positions are float
        std::vector<std::uint32_t> colourValues;  // stays empty: BDE's channels are bytes
        rows_->next(chunk, most, wide, colourValues);
        chunk.origin = header_.origin;
        chunk.grid = header_.grid;
        chunk.viewpoint = header_.viewpoint;
        chunk.width = static_cast<std::uint32_t>(chunk.size());
        read_ += chunk.size();
        return true;
    }
    void finish(ReadReport&) override {
        meter_.finish();
        reader_.checkOrganized(read_);
    }
    std::size_t consumed() const override {
        return rows_ ? rowsStart_ + rows_->consumed() : text_.offset();
    }

  private:
    void startBlock() {
        rows_ = reader_.nextBlock();
        rowsStart_ = text_.offset();
        if (rows_) declared += rows_->count();
        header_ = reader_.header();
        width = reader_.height() > 1 ? reader_.width() : static_cast<std::uint32_t>(declared);
        height = reader_.height();
    }

    TextScanner text_;
    ProgressMeter meter_;
    Version2Reader reader_;
    std::optional<ColumnRows> rows_;  // the block being read
    std::size_t rowsStart_ = 0, read_ = 0;
    PointCloud header_;
};

}  // namespace

std::unique_ptr<PointChunks> bdeChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const Progress& progress) {
    auto chunks = std::make_unique<BdeChunks>(bytes, name, progress);
    if (!chunks->open()) return nullptr;
    report.encoding = "ascii v2";
    return chunks;
}

namespace {

void appendTriple(std::string& out, const char* key, const Eigen::Vector3f& v) {
    out += ' ';
    out += key;
    for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendFloatText(out, v[k]);
    }
}

}  // namespace

PointCloud readBde(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    TextScanner text(bytes, name);
    ProgressMeter meter(progress, bytes.size());
    text.reportTo(&meter);
    const long long version = readVersionLine(text);
    PointCloud cloud = version == 1 ? readVersion1(text, report) : readVersion2(text, report);
    meter.finish();
    return cloud;
}

namespace {

// The columns of a BDE file: every attribute but the object index (objects are blocks).
std::vector<OutputColumn> bdeColumns(const PointCloud& cloud, std::vector<std::string>& notes) {
    std::vector<OutputColumn> columns = outputColumns(cloud, Naming::Bde, notes, false);
    columns.erase(std::remove_if(columns.begin(), columns.end(),
                                 [](const OutputColumn& c) { return c.name == "object"; }),
                  columns.end());
    return columns;
}

// The lines before the first object or points block: version, fields, viewpoint, origin,
// grid and the organized layout of `s`.
std::string bdeHeader(const PointCloud& cloud, const std::vector<OutputColumn>& columns,
                      const CloudSummary& s) {
    std::string out = "2\n# BDE ASCII point cloud, version 2 (docs/formats.md); written by BDE ";
    out += BDE_VERSION_STRING;
    out += "\nfields";
    for (const auto& c : columns)
        out += ' ' + c.name + (c.source == OutputColumn::Source::Double ? ":double" : "");
    out += '\n';
    if (!cloud.viewpoint.isDefault()) {
        const auto& v = cloud.viewpoint;
        out += "viewpoint";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            appendFloatText(out, v.position[k]);
        }
        for (float q :
             {v.orientation.w(), v.orientation.x(), v.orientation.y(), v.orientation.z()}) {
            out += ' ';
            appendFloatText(out, q);
        }
        out += '\n';
    }
    if (!cloud.origin.isZero(0)) {
        out += "origin";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            appendDoubleText(out, cloud.origin[k]);
        }
        out += '\n';
    }
    if (!cloud.grid.empty()) {
        out += "grid";
        for (int k = 0; k < 6; ++k) {
            out += ' ';
            appendDoubleText(out, k < 3 ? cloud.grid.scale[k] : cloud.grid.offset[k - 3]);
        }
        out += '\n';
    }
    if (s.height > 1)
        out += "organized " + std::to_string(s.width) + ' ' + std::to_string(s.height) + '\n';
    return out;
}

// A cloud without objects: the header, then one points block.
class BdeRowWriter final : public RowWriter {
  public:
    std::string header(const PointCloud& prototype, const CloudSummary& summary,
                       std::vector<std::string>& notes) override {
        if (!prototype.objects.empty())
            throw InternalError("BDE's row writer is for clouds without objects");
        return bdeHeader(prototype, bdeColumns(prototype, notes), summary) + "points " +
               std::to_string(summary.points) + '\n';
    }
    void rows(const PointCloud& chunk, ByteSink& sink) override {
        std::vector<std::string> again;  // the header's notes, already given
        appendRows(bdeColumns(chunk, again), chunk.size(), false, sink);
    }
};

}  // namespace

std::unique_ptr<RowWriter> bdeRowWriter() { return std::make_unique<BdeRowWriter>(); }

void writeBde(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes) {
    if (cloud.objects.empty()) {
        BdeRowWriter writer;
        writeAllRows(writer, cloud, sink, notes);
        return;
    }
    std::string& out = sink.buffer;
    const std::vector<OutputColumn> columns = bdeColumns(cloud, notes);
    out += bdeHeader(cloud, columns, CloudSummary::of(cloud));
    auto writeRows = [&](std::size_t count, auto&& pointAt) {
        out += "points " + std::to_string(count) + '\n';
        for (std::size_t j = 0; j < count; ++j) {
            std::size_t i = pointAt(j);
            for (std::size_t c = 0; c < columns.size(); ++c) {
                if (c) out += ' ';
                appendAsciiValue(out, columns[c], i);
            }
            out += '\n';
            sink.rowDone();
        }
    };
    // One block per object, its points in cloud order. Without an object index every
    // point is in object 0.
    std::vector<std::vector<std::size_t>> members(cloud.objects.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
        members[cloud.hasObjectIndex() ? cloud.objectIndex[i] : 0].push_back(i);
    for (std::size_t k = 0; k < cloud.objects.size(); ++k) {
        const CloudObject& o = cloud.objects[k];
        out += "object " + (o.name.empty() ? std::string("object") : o.name) + '\n';
        if (!o.transform.isIdentity()) {
            out += "transform";
            appendTriple(out, "translate", o.transform.translate);
            appendTriple(out, "rotate", o.transform.rotate);
            appendTriple(out, "scale", o.transform.scale);
            out += '\n';
        }
        const Material& m = o.material;
        out += "material";
        appendTriple(out, "ambient", m.ambient);
        appendTriple(out, "diffuse", m.diffuse);
        appendTriple(out, "specular", m.specular);
        out += " phong ";
        appendFloatText(out, m.phong);
        appendTriple(out, "emission", m.emission);
        out += '\n';
        writeRows(members[k].size(), [&](std::size_t j) { return members[k][j]; });
    }
}

}  // namespace bde::io::detail

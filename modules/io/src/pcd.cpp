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

}  // namespace

PointCloud readPcd(std::string_view bytes, const std::string& name, ReadReport& report) {
    quietPcl();
    // ---- header
    TextScanner text(bytes, name);
    std::vector<PcdField> fields;
    bool sawSize = false, sawType = false, sawWidth = false, sawPoints = false;
    std::uint64_t width = 0, height = 1, points = 0;
    long pointsLine = 0;
    Viewpoint viewpoint;
    std::string data;
    long countLine = -1;  // where COUNT was, for errors found once the header is whole
    while (data.empty()) {
        text.skipEmptyAndCommentLines();
        if (text.atEnd()) text.fail("header", "expected a DATA line, found end of file");
        std::string key(text.token());
        auto values = [&](const std::string& what) {
            std::vector<std::string> v;
            while (!text.atLineEnd()) {
                if (v.size() == kMaxColumns)
                    text.fail(key, "more than " + std::to_string(kMaxColumns) +
                                       " values; BDE reads at most " +
                                       std::to_string(kMaxColumns) + " fields");
                v.emplace_back(text.token());
            }
            if (v.empty()) text.fail(key, "expected " + what);
            return v;
        };
        auto perField = [&](const std::string& what) {
            std::vector<std::string> v = values(what);
            if (fields.empty()) text.fail(key, "expected FIELDS before " + key);
            if (v.size() != fields.size())
                text.fail(key, "expected " + std::to_string(fields.size()) +
                                   " values (one per "
                                   "field), found " +
                                   std::to_string(v.size()));
            return v;
        };
        if (key == "VERSION") {
            text.restOfLine();
            continue;
        } else if (key == "FIELDS" || key == "COLUMNS") {
            for (auto& f : values("field names")) fields.push_back({f, 4, 'F', 1});
        } else if (key == "SIZE") {
            auto v = perField("field sizes");
            for (std::size_t k = 0; k < v.size(); ++k) {
                if (v[k] != "1" && v[k] != "2" && v[k] != "4" && v[k] != "8")
                    text.fail("SIZE", "expected 1, 2, 4 or 8 bytes for field '" + fields[k].name +
                                          "', found '" + v[k] + "'");
                fields[k].size = std::stoul(v[k]);
            }
            sawSize = true;
        } else if (key == "TYPE") {
            auto v = perField("field types");
            for (std::size_t k = 0; k < v.size(); ++k) {
                if (v[k] != "F" && v[k] != "I" && v[k] != "U")
                    text.fail("TYPE", "expected F, I or U for field '" + fields[k].name +
                                          "', found '" + v[k] + "'");
                fields[k].type = v[k][0];
            }
            sawType = true;
        } else if (key == "COUNT") {
            countLine = text.line();
            auto v = perField("field counts");
            for (std::size_t k = 0; k < v.size(); ++k) {
                std::size_t c = 0;
                TextScanner num(v[k], name, text.line());
                if (!num.tryNumber(c) || c == 0 || c > kMaxColumns)
                    text.fail("COUNT", "expected a count in [1, " + std::to_string(kMaxColumns) +
                                           "] for field '" + fields[k].name + "', found '" + v[k] +
                                           "'");
                fields[k].count = c;
            }
        } else if (key == "WIDTH") {
            width = text.number<std::uint32_t>("WIDTH", "a width");
            sawWidth = true;
            text.expectLineEnd("WIDTH");
            continue;
        } else if (key == "HEIGHT") {
            height = text.number<std::uint32_t>("HEIGHT", "a height");
            text.expectLineEnd("HEIGHT");
            continue;
        } else if (key == "VIEWPOINT") {
            float v[7];
            for (float& x : v) x = text.number<float>("VIEWPOINT");
            viewpoint.position = {v[0], v[1], v[2]};
            viewpoint.orientation = Eigen::Quaternionf(v[3], v[4], v[5], v[6]);
        } else if (key == "POINTS") {
            points = text.number<std::uint64_t>("POINTS", "a point count");
            sawPoints = true;
            pointsLine = text.line();
        } else if (key == "DATA") {
            data = std::string(text.token());
            if (data != "ascii" && data != "binary" && data != "binary_compressed")
                text.fail("DATA",
                          "expected ascii, binary or binary_compressed, found '" + data + "'");
        } else {
            text.fail(key,
                      "unknown PCD header keyword, expected VERSION, FIELDS, SIZE, TYPE, "
                      "COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA");
        }
        text.expectLineEnd(key);
    }
    if (fields.empty()) text.fail("header", "expected a FIELDS line");
    if (!sawSize || !sawType) text.fail("header", "expected SIZE and TYPE lines");
    if (!sawWidth) text.fail("header", "expected a WIDTH line");
    if (height == 0) height = 1;
    if (!sawPoints) points = width * height;
    if (points != width * height)
        throw InputError(ErrorLocation{name, pointsLine, -1, "POINTS"},
                         "POINTS " + std::to_string(points) +
                             " differs from WIDTH x HEIGHT = " + std::to_string(width * height));

    // One column per scalar; a field with COUNT > 1 becomes name_0, name_1, ...
    std::vector<Column> columns;
    std::size_t pointStep = 0;
    for (const auto& f : fields) {
        ScalarType t;
        if (!scalarTypeOf(f.type, f.size, t))
            text.fail("TYPE", "unsupported type " + std::string(1, f.type) + " of size " +
                                  std::to_string(f.size) + " for field '" + f.name + "'");
        if (columns.size() + f.count > kMaxColumns)
            throw InputError(ErrorLocation{name, countLine, -1, "COUNT"},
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
    for (const auto& f : fields)
        if (f.name == "rgba") report.notes.push_back("the alpha of field 'rgba' is not kept");
    const std::size_t n = static_cast<std::size_t>(points);
    const std::size_t dataIdx = text.offset();
    ErrorLocation headerAt{name, pointsLine > 0 ? pointsLine : -1, -1, "POINTS"};
    PointCloud cloud;
    report.encoding = data;

    if (data == "ascii") {
        // Allocate no more rows than the text can hold; a shorter file then fails with
        // the line where it ends.
        const std::size_t room = maxAsciiRows(text.remaining().size(), columns.size());
        const std::size_t capacity = std::min(n, room + 1);
        std::vector<double> wide;
        std::vector<Binding> bindings = bindColumns(columns, capacity, cloud, headerAt, &wide);
        for (std::size_t i = 0; i < n; ++i) {
            text.skipEmptyAndCommentLines();
            if (text.atEnd() || i == capacity)
                throw InputError(headerAt, "declares " + std::to_string(n) +
                                               " points, the file ends after " + std::to_string(i));
            parseAsciiRow(text, bindings, i);
            text.expectLineEnd("point " + std::to_string(i + 1));
        }
        noteRounding(bindings, report.notes);
        finishWidePositions(cloud, wide, report.notes);
    } else {
        // Check the sizes before PCL copies or decompresses anything: readBodyBinary
        // trusts the header.
        const std::size_t available = bytes.size() - dataIdx;
        const bool compressed = data == "binary_compressed";
        if (pointStep == 0 || n > std::numeric_limits<std::uint32_t>::max() / pointStep)
            throw InputError(headerAt, "POINTS x point size exceeds the 4 GiB PCD limit");
        const std::size_t dataSize = n * pointStep;
        if (!compressed && dataSize > available)
            throw InputError(headerAt, "declares " + std::to_string(n) + " points of " +
                                           std::to_string(pointStep) + " bytes (" +
                                           std::to_string(dataSize) + " bytes), the file holds " +
                                           std::to_string(available) + " (truncated?)");
        if (compressed && n > 0) {
            if (available < 8)
                throw InputError(ErrorLocation{name, -1, long(dataIdx), "binary_compressed"},
                                 "expected the 8-byte compressed and uncompressed sizes");
            std::uint32_t compressedSize, uncompressedSize;
            std::memcpy(&compressedSize, bytes.data() + dataIdx, 4);
            std::memcpy(&uncompressedSize, bytes.data() + dataIdx + 4, 4);
            if (compressedSize > available - 8)
                throw InputError(ErrorLocation{name, -1, long(dataIdx), "binary_compressed"},
                                 "compressed size " + std::to_string(compressedSize) +
                                     " exceeds the " + std::to_string(available - 8) +
                                     " bytes left in the file (truncated?)");
            if (uncompressedSize != dataSize)
                throw InputError(
                    ErrorLocation{name, -1, long(dataIdx + 4), "binary_compressed"},
                    "uncompressed size " + std::to_string(uncompressedSize) +
                        " differs from POINTS x point size = " + std::to_string(dataSize));
            // LZF expands at most about 88x (a 3-byte back reference copies 264 bytes).
            if (dataSize / 90 > compressedSize + 64)
                throw InputError(headerAt, "declares " + std::to_string(dataSize) +
                                               " bytes of points, more than " +
                                               std::to_string(compressedSize) +
                                               " compressed bytes can hold");
        }
        pcl::PCLPointCloud2 blob;
        blob.width = static_cast<std::uint32_t>(width);
        blob.height = static_cast<std::uint32_t>(height);
        blob.point_step = static_cast<std::uint32_t>(pointStep);
        blob.row_step = blob.point_step * blob.width;
        std::size_t offset = 0;
        for (const auto& f : fields) {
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
        blob.data.resize(dataSize);
        if (n > 0) {
            pcl::PCDReader reader;
            int rc = reader.readBodyBinary(reinterpret_cast<const unsigned char*>(bytes.data()),
                                           blob, 7, compressed, static_cast<unsigned>(dataIdx));
            if (rc < 0)
                throw InputError(
                    ErrorLocation{name, -1, long(dataIdx), data},
                    "PCL could not decode the " + data + " data (corrupt LZF stream?)");
        }
        std::vector<double> wide;
        std::vector<Binding> bindings = bindColumns(columns, n, cloud, headerAt, &wide);
        for (std::size_t i = 0; i < n; ++i)
            decodeBinaryRow(blob.data.data() + i * pointStep, bindings, i, false);
        noteRounding(bindings, report.notes);
        finishWidePositions(cloud, wide, report.notes);
    }
    cloud.viewpoint = viewpoint;
    cloud.width = static_cast<std::uint32_t>(width);
    cloud.height = static_cast<std::uint32_t>(height);
    return cloud;
}

void writePcd(const PointCloud& cloud, Encoding encoding, ByteSink& sink,
              std::vector<std::string>& notes) {
    quietPcl();
    if (!cloud.objects.empty())
        notes.push_back(
            "PCD has no objects; their names, transforms and materials are not "
            "written (use BDE for those)");
    std::vector<OutputColumn> columns = outputColumns(cloud, Naming::Pcd);
    // ---- the PCL blob: fields and interleaved little-endian rows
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
    const bool organized = cloud.isOrganized();
    blob.width = organized ? cloud.width : static_cast<std::uint32_t>(cloud.size());
    blob.height = organized ? cloud.height : 1;
    blob.point_step = static_cast<std::uint32_t>(pointStep);
    blob.row_step = blob.point_step * blob.width;
    blob.is_dense = countInvalid(cloud) == 0;
    const Eigen::Vector4f origin(cloud.viewpoint.position.x(), cloud.viewpoint.position.y(),
                                 cloud.viewpoint.position.z(), 0.0f);
    const Eigen::Quaternionf& orientation = cloud.viewpoint.orientation;
    pcl::PCDWriter writer;

    if (encoding == Encoding::Ascii) {
        // PCL's header generators stop before the DATA line; its writers add it.
        std::string& out = sink.buffer;
        out += writer.generateHeaderASCII(blob, origin, orientation) + "DATA ascii\n";
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            for (std::size_t c = 0; c < columns.size(); ++c) {
                if (c) out += ' ';
                appendAsciiValue(out, columns[c], i);
            }
            out += '\n';
            sink.rowDone();
        }
        return;
    }
    if (encoding == Encoding::Binary) {
        std::string& out = sink.buffer;
        out += writer.generateHeaderBinary(blob, origin, orientation) + "DATA binary\n";
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            for (const auto& c : columns) appendBinaryValue(out, c, i);
            sink.rowDone();
        }
        return;
    }
    // binary_compressed: PCL compresses the whole interleaved blob at once.
    std::string rows;
    rows.reserve(cloud.size() * pointStep);
    for (std::size_t i = 0; i < cloud.size(); ++i)
        for (const auto& c : columns) appendBinaryValue(rows, c, i);
    blob.data.assign(rows.begin(), rows.end());
    std::ostringstream os;
    if (writer.writeBinaryCompressed(os, blob, origin, orientation) != 0)
        throw InternalError("PCL failed to write binary_compressed PCD data");
    sink.buffer += os.str();
    sink.rowDone();
}

}  // namespace bde::io::detail

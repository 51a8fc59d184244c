// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Reading ASPRS LAS 1.0-1.4, point formats 0-10, uncompressed (las_layout.h). Coordinates
// (integers x scale + offset) go through the readers' one rule for double coordinates
// (WidePositions in columns.h); intensity and RGB to the cloud's attributes; every other field
// of the record, and the extra bytes the file describes, to extra fields.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>

#include "bde/core/error.h"

#include "colour_depth.h"
#include "columns.h"
#include "formats.h"
#include "las_layout.h"

namespace bde::io::detail {

namespace {

using las::Field;
using las::load;

struct LasHeader {
    int major = 1, minor = 2;
    int format = 0;
    std::size_t headerSize = 0, recordLength = 0;
    std::uint64_t pointOffset = 0, points = 0;
    std::uint32_t vlrs = 0, evlrs = 0;
    double scale[3] = {1, 1, 1}, offset[3] = {0, 0, 0};
};

[[noreturn]] void fail(const std::string& file, std::size_t at, const std::string& field,
                       const std::string& what) {
    throw InputError(ErrorLocation{file, -1, long(at), field}, what);
}

// A grid whose coordinates BDE can hold and write back: one step within float range (which
// positions relative to the origin are kept in; beyond it every point but those at the
// offset would be lost), and an offset whose double still resolves one step (else every
// coordinate rounds to it, and writing the file again turns its integers into zeros).
void checkGrid(const std::string& name, const std::string& axis, double scale, double offset) {
    namespace h = las::header;
    const int k = axis[0] - 'x';
    char text[200];
    if (!(std::abs(scale) <= std::numeric_limits<float>::max())) {
        std::snprintf(text, sizeof text,
                      "%g: one step is beyond float range (expected a magnitude up to 3.4e38)",
                      scale);
        fail(name, h::kScale + 8 * k, axis + " scale factor", text);
    }
    if (!(std::abs(offset) * 0x1p-52 < std::abs(scale))) {
        std::snprintf(text, sizeof text,
                      "%g is too large for the scale %g: a double that large cannot resolve "
                      "one step (expected |offset| below scale x 2^52)",
                      offset, scale);
        fail(name, h::kOffset + 8 * k, axis + " offset", text);
    }
}

// The public header block, checked against the file's size before anything is allocated.
LasHeader parseHeader(std::string_view bytes, const std::string& name) {
    namespace h = las::header;
    if (bytes.size() < las::kHeaderSize12)
        fail(name, bytes.size(), "header",
             "the file ends inside the LAS header (227 bytes, the file has " +
                 std::to_string(bytes.size()) + ")");
    const char* b = bytes.data();
    if (bytes.substr(0, 4) != "LASF")  // --from las on another format, say
        fail(name, 0, "signature", "expected LASF, the signature of a LAS file: this is not one");
    LasHeader hd;
    hd.major = static_cast<unsigned char>(b[h::kVersionMajor]);
    hd.minor = static_cast<unsigned char>(b[h::kVersionMinor]);
    if (hd.major != 1 || hd.minor > 4)
        fail(name, h::kVersionMajor, "version",
             "LAS version " + std::to_string(hd.major) + "." + std::to_string(hd.minor) +
                 ", expected 1.0 to 1.4");
    const unsigned formatByte = static_cast<unsigned char>(b[h::kPointFormat]);
    if (formatByte & 0xc0)  // LASzip marks its files by these bits of the format
        fail(name, h::kPointFormat, "point format",
             "a LAZ (compressed LAS) file: BDE reads uncompressed LAS; decompress it first, "
             "e.g. laszip -i in.laz -o in.las or pdal translate in.laz in.las");
    hd.format = int(formatByte);
    if (hd.format > las::kMaxPointFormat)
        fail(name, h::kPointFormat, "point format",
             "point data format " + std::to_string(hd.format) + ", expected 0 to 10");
    hd.headerSize = load<std::uint16_t>(b + h::kHeaderSize);
    const std::size_t needed = hd.minor >= 4   ? las::kHeaderSize14
                               : hd.minor == 3 ? las::kHeaderSize13
                                               : las::kHeaderSize12;
    if (hd.headerSize < needed || hd.headerSize > bytes.size())
        fail(name, h::kHeaderSize, "header size",
             std::to_string(hd.headerSize) + " bytes; LAS 1." + std::to_string(hd.minor) +
                 " needs at least " + std::to_string(needed) + " and the file has " +
                 std::to_string(bytes.size()));
    hd.pointOffset = load<std::uint32_t>(b + h::kPointOffset);
    if (hd.pointOffset < hd.headerSize || hd.pointOffset > bytes.size())
        fail(name, h::kPointOffset, "offset to point data",
             std::to_string(hd.pointOffset) + ", expected from the header's end (" +
                 std::to_string(hd.headerSize) + ") to the file's (" +
                 std::to_string(bytes.size()) + ")");
    hd.vlrs = load<std::uint32_t>(b + h::kVlrCount);
    hd.recordLength = load<std::uint16_t>(b + h::kRecordLength);
    if (hd.recordLength < las::kRecordSize[hd.format])
        fail(name, h::kRecordLength, "point record length",
             std::to_string(hd.recordLength) + " bytes; point format " + std::to_string(hd.format) +
                 " needs at least " + std::to_string(las::kRecordSize[hd.format]));
    hd.points = load<std::uint32_t>(b + h::kLegacyCount);
    if (hd.minor >= 4) {
        // LAS 1.4: the 64-bit count is the count; the legacy one is 0 or the same (and 0
        // for point formats 6-10). A writer that filled only the legacy count of a legacy
        // format is read by it.
        const std::uint64_t count = load<std::uint64_t>(b + h::kCount), legacy = hd.points;
        if (legacy != 0 && (count != 0 || las::isExtended(hd.format)) && count != legacy)
            fail(name, h::kCount, "number of point records",
                 "the 64-bit count says " + std::to_string(count) + ", the legacy count " +
                     std::to_string(legacy) + ": expected the legacy count 0 or the same");
        if (count != 0 || las::isExtended(hd.format)) hd.points = count;
        hd.evlrs = load<std::uint32_t>(b + h::kEvlrCount);
    }
    const std::uint64_t room = (bytes.size() - hd.pointOffset) / hd.recordLength;
    if (hd.points > room)
        fail(name, hd.pointOffset, "point records",
             "declares " + std::to_string(hd.points) + " points of " +
                 std::to_string(hd.recordLength) + " bytes, the file ends after " +
                 std::to_string(room));
    for (int k = 0; k < 3; ++k) {
        hd.scale[k] = load<double>(b + h::kScale + 8 * k);
        hd.offset[k] = load<double>(b + h::kOffset + 8 * k);
        const std::string axis(1, "xyz"[k]);
        if (!std::isfinite(hd.scale[k]) || hd.scale[k] == 0)
            fail(name, h::kScale + 8 * k, axis + " scale factor",
                 "expected a finite non-zero number");
        if (!std::isfinite(hd.offset[k]))
            fail(name, h::kOffset + 8 * k, axis + " offset", "expected a finite number");
        checkGrid(name, axis, hd.scale[k], hd.offset[k]);
    }
    return hd;
}

// A column of the extra bytes after a record's standard fields (LAS 1.4 table 24).
struct ExtraColumn {
    std::string name;
    int type = 0;                 // 1-10: u8 i8 u16 i16 u32 i32 u64 i64 float double
    std::size_t offset = 0;       // in the record
    double scale = 1, shift = 0;  // value = raw x scale + shift
    bool scaled = false;
};

constexpr std::size_t kExtraTypeSize[11] = {0, 1, 1, 2, 2, 4, 4, 8, 8, 4, 8};

double loadExtra(const char* p, int type) {
    switch (type) {
        case 1:
            return load<std::uint8_t>(p);
        case 2:
            return load<std::int8_t>(p);
        case 3:
            return load<std::uint16_t>(p);
        case 4:
            return load<std::int16_t>(p);
        case 5:
            return load<std::uint32_t>(p);
        case 6:
            return load<std::int32_t>(p);
        case 7:
            return double(load<std::uint64_t>(p));
        case 8:
            return double(load<std::int64_t>(p));
        case 9:
            return load<float>(p);
        default:
            return load<double>(p);
    }
}

// A descriptor's name as a field name: printable, no spaces (text headers split on them).
std::string fieldName(const char* raw, std::size_t k) {
    std::string name(raw, strnlen(raw, 32));
    for (char& c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
    return name.empty() ? "extra_" + std::to_string(k) : name;
}

// Parses an extra bytes record's descriptors into columns after the standard fields;
// undocumented bytes (type 0) are skipped, arrays (types 11-30) become name_0, name_1...
std::vector<ExtraColumn> parseExtraBytes(std::string_view record, std::size_t at,
                                         const LasHeader& hd, const std::string& name,
                                         std::vector<std::string>& notes) {
    std::vector<ExtraColumn> columns;
    std::size_t offset = las::kRecordSize[hd.format];
    std::size_t skipped = 0;
    const std::size_t descriptors = record.size() / las::kExtraBytesDescriptorSize;
    for (std::size_t d = 0; d < descriptors; ++d) {
        const char* p = record.data() + d * las::kExtraBytesDescriptorSize;
        const int type = static_cast<unsigned char>(p[2]);
        const unsigned options = static_cast<unsigned char>(p[3]);
        if (type == 0 || type > 30) {
            const std::size_t size = type == 0 ? options : 0;
            if (type > 30)
                fail(name, at + d * las::kExtraBytesDescriptorSize + 2, "extra bytes",
                     "data type " + std::to_string(type) + ", expected 0 to 30");
            skipped += size;
            offset += size;
            continue;
        }
        const int scalar = (type - 1) % 10 + 1, count = (type - 1) / 10 + 1;
        const std::string base = fieldName(p + 4, d);
        for (int k = 0; k < count; ++k) {
            ExtraColumn c;
            c.name = count == 1 ? base : base + "_" + std::to_string(k);
            c.type = scalar;
            c.offset = offset;
            c.scaled = (options & 0x18) != 0;  // bit 3: scale, bit 4: offset
            if (options & 0x08) c.scale = load<double>(p + 112 + 8 * k);
            if (options & 0x10) c.shift = load<double>(p + 136 + 8 * k);
            offset += kExtraTypeSize[scalar];
            columns.push_back(c);
        }
    }
    if (offset > hd.recordLength)
        fail(name, at, "extra bytes",
             "the descriptors describe " + std::to_string(offset) +
                 " bytes per point, the records have " + std::to_string(hd.recordLength));
    if (skipped)
        notes.push_back(std::to_string(skipped) +
                        " undocumented extra bytes per point (data type 0) not kept");
    return columns;
}

// Walks the variable length records between the header and the points: returns the
// extra bytes columns, and notes what is not kept (a coordinate system, say).
std::vector<ExtraColumn> readVlrs(std::string_view bytes, const LasHeader& hd,
                                  const std::string& name, std::vector<std::string>& notes) {
    std::vector<ExtraColumn> extra;
    std::set<std::string> dropped;
    std::size_t pos = hd.headerSize;
    for (std::uint32_t k = 0; k < hd.vlrs; ++k) {
        if (hd.pointOffset - pos < las::kVlrHeaderSize)
            fail(name, pos, "variable length record " + std::to_string(k + 1),
                 "runs into the point data (the header declares " + std::to_string(hd.vlrs) +
                     " records)");
        const char* v = bytes.data() + pos;
        const std::string user(v + 2, strnlen(v + 2, 16));
        const unsigned id = load<std::uint16_t>(v + 18);
        const std::size_t length = load<std::uint16_t>(v + 20);
        const std::size_t body = pos + las::kVlrHeaderSize;
        if (length > hd.pointOffset - body)
            fail(name, pos + 20, "variable length record " + std::to_string(k + 1),
                 "its " + std::to_string(length) + " bytes run into the point data");
        if (user == "LASF_Spec" && id == 4)
            extra = parseExtraBytes(bytes.substr(body, length), body, hd, name, notes);
        else if (user == "LASF_Projection")
            dropped.insert("the coordinate system (LASF_Projection " + std::to_string(id) + ")");
        else
            dropped.insert(user + " " + std::to_string(id));
        pos = body + length;
    }
    for (const std::string& d : dropped)
        notes.push_back("variable length record " + d +
                        " not kept (BDE clouds have no place for it)");
    if (hd.evlrs)
        notes.push_back(std::to_string(hd.evlrs) +
                        " extended variable length records not kept (BDE clouds have no place "
                        "for them)");
    if (las::hasWaveform(hd.format))
        notes.push_back("waveform packets of point format " + std::to_string(hd.format) +
                        " not kept");
    std::size_t described = las::kRecordSize[hd.format];
    for (const ExtraColumn& c : extra)
        described = std::max(described, c.offset + kExtraTypeSize[c.type]);
    if (hd.recordLength > described)
        notes.push_back(std::to_string(hd.recordLength - described) +
                        " extra bytes per point without a description not kept");
    return extra;
}

// The extra fields of a record's standard fields, in las::Field order; gps_time double.
struct StandardFields {
    std::array<ExtraField*, las::kFieldCount> field{};
};

StandardFields addStandardFields(int format, std::size_t n, PointCloud& cloud) {
    StandardFields s;
    for (std::size_t f = 0; f < las::kFieldCount; ++f) {
        if (!las::formatHas(format, Field(f))) continue;
        ExtraField& e = cloud.extras.emplace_back();
        e.name = las::info(Field(f)).name;
        if (Field(f) == Field::GpsTime) {
            e.isDouble = true;
            e.doubles.assign(n, 0.0);
        } else {
            e.values.assign(n, 0.0f);
        }
    }
    std::size_t k = 0;  // pointers once the vector stops growing
    for (std::size_t f = 0; f < las::kFieldCount; ++f)
        if (las::formatHas(format, Field(f))) s.field[f] = &cloud.extras[k++];
    return s;
}

void set(const StandardFields& s, Field f, std::size_t i, double v) {
    ExtraField* e = s.field[std::size_t(f)];
    if (e->isDouble)
        e->doubles[i] = v;
    else
        e->values[i] = static_cast<float>(v);
}

// Decodes the standard fields of record r (point i) but x y z, intensity and RGB.
void decodeFields(const char* r, int format, const StandardFields& s, std::size_t i) {
    const unsigned char returns = static_cast<unsigned char>(r[14]);
    if (las::isExtended(format)) {
        const unsigned char flags = static_cast<unsigned char>(r[15]);
        set(s, Field::ReturnNumber, i, returns & 0x0f);
        set(s, Field::NumberOfReturns, i, returns >> 4);
        set(s, Field::Synthetic, i, flags & 1);
        set(s, Field::KeyPoint, i, (flags >> 1) & 1);
        set(s, Field::Withheld, i, (flags >> 2) & 1);
        set(s, Field::Overlap, i, (flags >> 3) & 1);
        set(s, Field::ScannerChannel, i, (flags >> 4) & 3);
        set(s, Field::ScanDirectionFlag, i, (flags >> 6) & 1);
        set(s, Field::EdgeOfFlightLine, i, flags >> 7);
        set(s, Field::Classification, i, static_cast<unsigned char>(r[16]));
        set(s, Field::UserData, i, static_cast<unsigned char>(r[17]));
        set(s, Field::ScanAngle, i, load<std::int16_t>(r + 18) * las::kScanAngleUnit);
        set(s, Field::PointSourceId, i, load<std::uint16_t>(r + 20));
    } else {
        const unsigned char classByte = static_cast<unsigned char>(r[15]);
        set(s, Field::ReturnNumber, i, returns & 7);
        set(s, Field::NumberOfReturns, i, (returns >> 3) & 7);
        set(s, Field::ScanDirectionFlag, i, (returns >> 6) & 1);
        set(s, Field::EdgeOfFlightLine, i, returns >> 7);
        set(s, Field::Classification, i, classByte & 31);
        set(s, Field::Synthetic, i, (classByte >> 5) & 1);
        set(s, Field::KeyPoint, i, (classByte >> 6) & 1);
        set(s, Field::Withheld, i, classByte >> 7);
        set(s, Field::ScanAngle, i, load<std::int8_t>(r + 16));
        set(s, Field::UserData, i, static_cast<unsigned char>(r[17]));
        set(s, Field::PointSourceId, i, load<std::uint16_t>(r + 18));
    }
    if (las::hasGpsTime(format))
        set(s, Field::GpsTime, i, load<double>(r + las::gpsTimeOffset(format)));
    if (las::hasNir(format)) set(s, Field::Nir, i, load<std::uint16_t>(r + las::kNirOffset));
}

// Adds the extra bytes columns as extra fields (double when 64-bit or scaled), renaming
// one that a standard field or another column already uses.
std::vector<ExtraField*> addExtraFields(const std::vector<ExtraColumn>& columns, std::size_t n,
                                        PointCloud& cloud, std::vector<std::string>& notes) {
    std::set<std::string> taken = {"x", "y", "z", "intensity", "red", "green", "blue"};
    for (const ExtraField& e : cloud.extras) taken.insert(e.name);
    const std::size_t first = cloud.extras.size();
    for (const ExtraColumn& c : columns) {
        ExtraField& e = cloud.extras.emplace_back();
        e.name = c.name;
        while (!taken.insert(e.name).second) e.name += "_extra";
        if (e.name != c.name)
            notes.push_back("extra bytes field '" + c.name + "' read as '" + e.name +
                            "' (the name is taken)");
        e.isDouble = c.scaled || c.type == 7 || c.type == 8 || c.type == 10;
        if (e.isDouble)
            e.doubles.assign(n, 0.0);
        else
            e.values.assign(n, 0.0f);
    }
    std::vector<ExtraField*> fields;
    for (std::size_t k = first; k < cloud.extras.size(); ++k) fields.push_back(&cloud.extras[k]);
    return fields;
}

// Extra fields that BDE's LAS writer stores as extra bytes for the cloud's own attributes
// (nx ny nz, radius, curvature, object) become those attributes again; the object only
// when `objects` and its values are indices. Returns whether an object field was adopted.
bool adoptAttributes(PointCloud& cloud, bool objects) {
    auto find = [&](const char* name) {
        return std::find_if(cloud.extras.begin(), cloud.extras.end(),
                            [&](const ExtraField& e) { return e.name == name && !e.isDouble; });
    };
    auto take = [&](const char* name, std::vector<float>& into) {
        auto it = find(name);
        if (it == cloud.extras.end()) return;
        into = std::move(it->values);
        cloud.extras.erase(it);
    };
    if (find("nx") != cloud.extras.end() && find("ny") != cloud.extras.end() &&
        find("nz") != cloud.extras.end()) {
        const std::size_t n = cloud.size();
        cloud.normals.resize(3 * n);
        int k = 0;
        for (const char* axis : {"nx", "ny", "nz"}) {
            auto it = find(axis);
            for (std::size_t i = 0; i < n; ++i) cloud.normals[3 * i + k] = it->values[i];
            cloud.extras.erase(it);
            ++k;
        }
    }
    take("radius", cloud.radii);
    take("curvature", cloud.curvature);
    auto object = find("object");
    if (objects && object != cloud.extras.end() &&
        std::all_of(object->values.begin(), object->values.end(),
                    [](float v) { return v >= 0 && v == std::floor(v) && v < 4294967296.0f; })) {
        cloud.objectIndex.assign(object->values.begin(), object->values.end());
        cloud.extras.erase(object);
        return true;
    }
    return false;
}

// The point records, a chunk at a time.
class LasChunks final : public PointChunks {
  public:
    LasChunks(std::string_view bytes, const LasHeader& hd, std::vector<ExtraColumn> columns,
              const std::string& name, const StreamDecisions& decisions, const Progress& progress)
        : bytes_(bytes),
          hd_(hd),
          columns_(std::move(columns)),
          name_(name),
          decisions_(decisions),
          positions_(decisions.origin),
          colours_(decisions.wideColour, "RGB", "LAS asks for 16-bit"),
          objectsOk_(!decisions.lasObjectAsExtra),
          rounded_(columns_.size(), 0),
          meter_(progress, hd.points) {
        declared = hd.points;
        width = static_cast<std::uint32_t>(hd.points);
    }

    bool next(PointCloud& chunk, std::size_t most) override {
        const std::size_t first = done_, n = std::min<std::size_t>(most, hd_.points - done_);
        std::vector<double> wide;
        std::vector<std::uint32_t> rgb;
        decode(chunk, n, wide, rgb);
        done_ += n;
        if (!rgb.empty()) chunk.colors.resize(rgb.size());
        const bool coloured = colours_.take(rgb, {16, 16, 16}, chunk.colors.data());
        if (!positions_.apply(chunk, wide, first, name_) || !coloured) restart();
        for (int k = 0; k < 3; ++k) {
            chunk.grid.scale[k] = hd_.scale[k];
            chunk.grid.offset[k] = hd_.offset[k];
        }
        // An object field is adopted in every chunk or in none: as soon as one chunk's
        // values are not indices, the whole read's would not be either.
        const bool adopted = adoptAttributes(chunk, objectsOk_);
        if (!adopted && hasObjectColumn() && objectsOk_) {
            objectsOk_ = false;
            if (first > 0) restart();
        }
        chunk.width = static_cast<std::uint32_t>(chunk.size());
        return n > 0;
    }
    void finish(ReadReport& report) override {
        meter_.finish();
        report.notes.insert(report.notes.end(), fieldNotes_.begin(), fieldNotes_.end());
        for (std::size_t c = 0; c < columns_.size(); ++c)
            if (rounded_[c])
                report.notes.push_back("field '" + extraNames_[c] +
                                       "': " + std::to_string(rounded_[c]) +
                                       " values rounded to float (BDE stores attributes as float)");
        colours_.addNotes(report.notes);
        positions_.finish(report.notes);
    }
    std::size_t consumed() const override { return hd_.pointOffset + done_ * hd_.recordLength; }

  private:
    // Records done_ .. done_ + n into `chunk` (coordinates to `wide`, colours to `rgb`).
    void decode(PointCloud& chunk, std::size_t n, std::vector<double>& wide,
                std::vector<std::uint32_t>& rgb) {
        chunk = PointCloud{};
        wide.assign(3 * n, 0.0);
        chunk.positions.assign(3 * n, 0.0f);
        chunk.intensity.assign(n, 0.0f);
        rgb.assign(las::hasRgb(hd_.format) ? 3 * n : 0, 0);
        chunk.extras.reserve(las::kFieldCount + columns_.size());  // the pointers stay valid
        const StandardFields standard = addStandardFields(hd_.format, n, chunk);
        std::vector<std::string> notes;
        const std::vector<ExtraField*> extra = addExtraFields(columns_, n, chunk, notes);
        if (extraNames_.empty() && !columns_.empty()) {  // the first chunk: its notes and names
            fieldNotes_ = notes;
            for (const ExtraField* e : extra) extraNames_.push_back(e->name);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const char* r = bytes_.data() + hd_.pointOffset + (done_ + i) * hd_.recordLength;
            for (int k = 0; k < 3; ++k)
                wide[3 * i + k] = load<std::int32_t>(r + 4 * k) * hd_.scale[k] + hd_.offset[k];
            chunk.intensity[i] = load<std::uint16_t>(r + 12);
            decodeFields(r, hd_.format, standard, i);
            if (!rgb.empty())
                for (int k = 0; k < 3; ++k)
                    rgb[3 * i + k] = load<std::uint16_t>(r + las::rgbOffset(hd_.format) + 2 * k);
            for (std::size_t c = 0; c < columns_.size(); ++c) {
                const double raw = loadExtra(r + columns_[c].offset, columns_[c].type);
                if (extra[c]->isDouble) {
                    extra[c]->doubles[i] = raw * columns_[c].scale + columns_[c].shift;
                } else {
                    extra[c]->values[i] = static_cast<float>(raw);
                    rounded_[c] += double(extra[c]->values[i]) != raw && !std::isnan(raw);
                }
            }
            meter_.reached(done_ + i + 1);
        }
    }
    bool hasObjectColumn() const {
        return std::any_of(extraNames_.begin(), extraNames_.end(),
                           [](const std::string& e) { return e == "object"; });
    }
    [[noreturn]] void restart() const {
        StreamDecisions d = decisions_;
        d.origin = positions_.decided();
        d.wideColour = colours_.wide();
        d.lasObjectAsExtra = !objectsOk_;
        throw StreamRestart{d};
    }

    std::string_view bytes_;
    LasHeader hd_;
    std::vector<ExtraColumn> columns_;
    std::string name_;
    StreamDecisions decisions_;
    WidePositions positions_;
    ColourDepth colours_;
    bool objectsOk_;  // no chunk so far had object values that are not indices
    std::vector<std::size_t> rounded_;
    std::vector<std::string> fieldNotes_, extraNames_;
    std::size_t done_ = 0;
    ProgressMeter meter_;
};

}  // namespace

std::unique_ptr<PointChunks> lasChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress) {
    const LasHeader hd = parseHeader(bytes, name);
    std::vector<ExtraColumn> columns = readVlrs(bytes, hd, name, report.notes);
    report.encoding = std::to_string(hd.major) + "." + std::to_string(hd.minor) + " point format " +
                      std::to_string(hd.format);
    return std::make_unique<LasChunks>(bytes, hd, std::move(columns), name, decisions, progress);
}

PointCloud readLas(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    return readAllChunks(*lasChunks(bytes, name, report, {}, progress), report);
}

}  // namespace bde::io::detail

// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Writing ASPRS LAS: version 1.2 with point format 0-3, or 1.4 with 6-8 when the cloud
// has fields only those hold (las_layout.h). Extra fields named as LAS's own fields fill
// them; every other attribute (normals, radii, curvature, object index, other extra
// fields) is written as described extra bytes, so that BDE reads back what it wrote.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <set>

#include "bde/core/error.h"
#include "bde/version.h"

#include "columns.h"
#include "formats.h"
#include "las_layout.h"

namespace bde::io::detail {

namespace {

using las::Field;

// The fields of the cloud that fill LAS's record fields (null: absent, written as 0).
struct Sources {
    std::array<const ExtraField*, las::kFieldCount> field{};
    const ExtraField* operator[](Field f) const { return field[std::size_t(f)]; }
};

Sources findSources(const PointCloud& cloud) {
    Sources s;
    for (const ExtraField& e : cloud.extras)
        for (std::size_t f = 0; f < las::kFieldCount; ++f)
            if (e.name == las::info(Field(f)).name) s.field[f] = &e;
    return s;
}

// What the point format, the scales and the header need from every point: gathered from
// a whole cloud, or from a stream's chunks in a first pass. Positions and values are
// monotone in what they become on LAS's grid, so extremes stand for every point.
struct Statistics {
    std::size_t points = 0, invalid = 0;
    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // finite positions, per axis
    double mostReturn = 0, mostReturns = 0, mostClass = 0, latestGps = 0;
    // Return numbers rounded, by value: [0] below 0, [1 + r] r = 0..15, [17] above 15.
    std::array<std::uint64_t, 18> returns{};

    void add(const PointCloud& cloud) {
        const Sources s = findSources(cloud);
        auto most = [](const ExtraField* e, double& m) {
            for (std::size_t i = 0; e && i < e->size(); ++i) m = std::max(m, e->value(i));
        };
        most(s[Field::ReturnNumber], mostReturn);
        most(s[Field::NumberOfReturns], mostReturns);
        most(s[Field::Classification], mostClass);
        most(s[Field::GpsTime], latestGps);
        invalid += countInvalid(cloud);
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                const float p = cloud.positions[3 * i + k];
                lo[k] = points + i == 0 ? p : std::min(lo[k], p);
                hi[k] = points + i == 0 ? p : std::max(hi[k], p);
            }
            const ExtraField* r = s[Field::ReturnNumber];
            const double v = r ? r->value(i) : 0;
            const double raw = std::isnan(v) ? 0 : std::nearbyint(v);
            ++returns[raw < 0 ? 0 : raw > 15 ? 17 : std::size_t(raw) + 1];
        }
        points += cloud.size();
    }
};

// Formats 6-8 when a field or value needs them (overlap, scanner channel, NIR, returns
// above 7, classes above 31, 2^32 points or more), else 0-3; GPS time and RGB as present.
int chooseFormat(const PointCloud& prototype, const Statistics& stats) {
    const Sources s = findSources(prototype);
    const bool extended = s[Field::Overlap] || s[Field::ScannerChannel] || s[Field::Nir] ||
                          stats.mostReturn > 7 || stats.mostReturns > 7 || stats.mostClass > 31 ||
                          stats.points > std::numeric_limits<std::uint32_t>::max();
    if (extended) return s[Field::Nir] ? 8 : prototype.hasColors() ? 7 : 6;
    const bool gps = s[Field::GpsTime] != nullptr, rgb = prototype.hasColors();
    return gps && rgb ? 3 : rgb ? 2 : gps ? 1 : 0;
}

// Converts values to the integers of a LAS field: rounded, clamped to [lo, hi] (NaN is 0),
// with `unit` the value of one step; counts the values that do not read back the same.
struct IntegerField {
    const ExtraField* source = nullptr;
    const std::vector<float>* floats = nullptr;  // the cloud's intensity
    double unit = 1, lo = 0, hi = 0;
    mutable std::size_t changed = 0;

    long long at(std::size_t i, bool count) const {
        if (!source && !floats) return 0;
        const double v = floats ? (*floats)[i] : source->value(i);
        double raw = std::isnan(v) ? 0 : std::nearbyint(v / unit);
        raw = std::min(hi, std::max(lo, raw));
        const bool exact =
            source && source->isDouble ? raw * unit == v : float(raw * unit) == float(v);
        if (count && !exact) ++changed;
        return static_cast<long long>(raw);
    }
};

struct Layout {
    int format = 0;
    bool extended = false;
    std::array<IntegerField, las::kFieldCount> fields;
    IntegerField intensity;
    const ExtraField* gpsTime = nullptr;
    double scale[3] = {1, 1, 1}, offset[3] = {0, 0, 0};
};

// The fields of `cloud` (a chunk of it) in point format `format`.
Layout makeLayout(const PointCloud& cloud, int format) {
    Layout l;
    const Sources s = findSources(cloud);
    l.format = format;
    l.extended = las::isExtended(l.format);
    for (std::size_t f = 0; f < las::kFieldCount; ++f) {
        const las::FieldInfo& info = las::info(Field(f));
        IntegerField& i = l.fields[f];
        i.source = las::formatHas(l.format, Field(f)) ? s.field[f] : nullptr;
        i.unit = Field(f) == Field::ScanAngle && l.extended ? las::kScanAngleUnit : 1;
        i.lo = std::round(info.min(l.format) / i.unit);
        i.hi = std::round(info.max(l.format) / i.unit);
    }
    l.intensity.floats = cloud.hasIntensity() ? &cloud.intensity : nullptr;
    l.intensity.hi = 65535;
    l.gpsTime = s[Field::GpsTime];
    return l;
}

// Whether every coordinate of axis k, on a grid of `scale` from `offset`, is a 32-bit
// integer: the extremes are (the grid is monotone).
bool fitsIntegers(const Statistics& st, const Eigen::Vector3d& origin, int k, double scale,
                  double offset) {
    for (const float p : {st.lo[k], st.hi[k]}) {
        const double raw = std::nearbyint((origin[k] + p - offset) / scale);
        if (st.points > 0 && !(raw >= std::numeric_limits<std::int32_t>::min() &&
                               raw <= std::numeric_limits<std::int32_t>::max()))
            return false;
    }
    return true;
}

// The grid of the file the cloud came from (LAS: its own integers come back) when every
// point still fits it; otherwise, per axis, offset = the cloud's origin and scale = the
// finest power of ten (down to 1e-9) at which every position fits 32-bit integers.
void chooseScales(const PointCloud& prototype, const Statistics& st, Layout& l,
                  std::vector<std::string>& notes) {
    const CoordinateGrid& grid = prototype.grid;
    if (!grid.empty()) {
        bool fits = true;
        for (int k = 0; k < 3; ++k)
            fits = fits && fitsIntegers(st, prototype.origin, k, grid.scale[k], grid.offset[k]);
        if (fits) {
            for (int k = 0; k < 3; ++k) {
                l.scale[k] = grid.scale[k];
                l.offset[k] = grid.offset[k];
            }
            return;
        }
        notes.push_back(
            "the coordinates no longer fit their file's grid (scale and offset); "
            "a finer one is used");
    }
    static const double kPowers[] = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1,
                                     1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10,
                                     1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
                                     1e21, 1e22, 1e23, 1e24, 1e25, 1e26, 1e27, 1e28, 1e29, 1e30};
    for (int k = 0; k < 3; ++k) {
        const double most =
            st.points ? std::max(std::abs(double(st.lo[k])), std::abs(double(st.hi[k]))) : 0;
        l.offset[k] = prototype.origin[k];
        for (double p : kPowers) {
            l.scale[k] = p;
            if (most / p < 2147483000.0) break;
        }
    }
}

// The extra bytes columns: the cloud's attributes LAS has no field for.
struct ExtraColumn {
    std::string name;
    int type;  // 5: u32, 9: float, 10: double
    const float* floats = nullptr;
    const double* doubles = nullptr;
    const std::uint32_t* uints = nullptr;
    std::size_t stride = 1;
};

std::vector<ExtraColumn> extraColumns(const PointCloud& cloud, std::vector<std::string>& notes) {
    std::vector<ExtraColumn> out;
    if (cloud.hasNormals())
        for (int k = 0; k < 3; ++k)
            out.push_back(
                {std::string("n") + "xyz"[k], 9, cloud.normals.data() + k, nullptr, nullptr, 3});
    if (cloud.hasRadii()) out.push_back({"radius", 9, cloud.radii.data()});
    if (cloud.hasCurvature()) out.push_back({"curvature", 9, cloud.curvature.data()});
    if (cloud.hasObjectIndex())
        out.push_back({"object", 5, nullptr, nullptr, cloud.objectIndex.data()});
    const Sources standard = findSources(cloud);
    for (const ExtraField& e : cloud.extras) {
        if (std::find(standard.field.begin(), standard.field.end(), &e) != standard.field.end())
            continue;
        out.push_back({e.name, e.isDouble ? 10 : 9, e.isDouble ? nullptr : e.values.data(),
                       e.isDouble ? e.doubles.data() : nullptr});
    }
    std::set<std::string> names;
    for (ExtraColumn& c : out) {
        if (c.name.size() > 32) {
            notes.push_back("field '" + c.name + "' written as '" + c.name.substr(0, 32) +
                            "' (LAS names extra bytes with at most 32 characters)");
            c.name.resize(32);
        }
        if (!names.insert(c.name).second)
            throw UsageError("LAS: two fields are named '" + c.name +
                             "' once cut to 32 characters; rename one, or write PLY or PCD");
    }
    const std::size_t most = 65535 / las::kExtraBytesDescriptorSize;
    if (out.size() > most)
        throw UsageError("LAS holds at most " + std::to_string(most) +
                         " extra fields (extra bytes descriptors); this cloud has " +
                         std::to_string(out.size()) + ": write PLY or PCD");
    return out;
}

std::size_t extraSize(const ExtraColumn& c) { return c.type == 10 ? 8 : 4; }

template <typename T>
void put(std::string& out, std::size_t at, T value) {
    std::memcpy(out.data() + at, &value, sizeof(T));
}
void putText(std::string& out, std::size_t at, const std::string& text, std::size_t size) {
    std::memcpy(out.data() + at, text.data(), std::min(text.size(), size));
}

// One record of point i: the standard fields of l.format, then the extra bytes; counts the
// values that change on the way (noteChanges).
void encodeRecord(const PointCloud& cloud, const Layout& l, const std::vector<ExtraColumn>& extra,
                  const std::int32_t* xyz, std::size_t i, std::string& r) {
    auto field = [&](Field f) { return l.fields[std::size_t(f)].at(i, true); };
    for (int k = 0; k < 3; ++k) put(r, 4 * k, xyz[k]);
    put(r, 12, static_cast<std::uint16_t>(l.intensity.at(i, true)));
    const long long rn = field(Field::ReturnNumber), nr = field(Field::NumberOfReturns);
    const long long sdf = field(Field::ScanDirectionFlag), edge = field(Field::EdgeOfFlightLine);
    const long long synthetic = field(Field::Synthetic), key = field(Field::KeyPoint);
    const long long withheld = field(Field::Withheld);
    if (l.extended) {
        r[14] = static_cast<char>(rn | nr << 4);
        r[15] =
            static_cast<char>(synthetic | key << 1 | withheld << 2 | field(Field::Overlap) << 3 |
                              field(Field::ScannerChannel) << 4 | sdf << 6 | edge << 7);
        r[16] = static_cast<char>(field(Field::Classification));
        r[17] = static_cast<char>(field(Field::UserData));
        put(r, 18, static_cast<std::int16_t>(field(Field::ScanAngle)));
        put(r, 20, static_cast<std::uint16_t>(field(Field::PointSourceId)));
    } else {
        r[14] = static_cast<char>(rn | nr << 3 | sdf << 6 | edge << 7);
        r[15] = static_cast<char>(field(Field::Classification) | synthetic << 5 | key << 6 |
                                  withheld << 7);
        r[16] = static_cast<char>(field(Field::ScanAngle));
        r[17] = static_cast<char>(field(Field::UserData));
        put(r, 18, static_cast<std::uint16_t>(field(Field::PointSourceId)));
    }
    if (las::hasGpsTime(l.format))
        put(r, las::gpsTimeOffset(l.format), l.gpsTime ? l.gpsTime->value(i) : 0.0);
    if (las::hasRgb(l.format) && cloud.hasColors())
        for (int k = 0; k < 3; ++k)  // 8 bits to 16 as LAS asks: 255 becomes 65535
            put(r, las::rgbOffset(l.format) + 2 * k,
                static_cast<std::uint16_t>(cloud.colors[3 * i + k] * 257));
    if (las::hasNir(l.format))
        put(r, las::kNirOffset, static_cast<std::uint16_t>(field(Field::Nir)));
    std::size_t at = las::kRecordSize[l.format];
    for (const ExtraColumn& c : extra) {
        if (c.type == 10)
            put(r, at, c.doubles[i]);
        else if (c.type == 5)
            put(r, at, c.uints[i]);
        else
            put(r, at, c.floats[c.stride * i]);
        at += extraSize(c);
    }
}

// What the header sums up: bounds, points per return; and the coordinates moved onto the
// grid, counted as the records are written.
struct Summary {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    std::array<std::uint64_t, 15> byReturn{};
    std::size_t moved = 0;
};

// A position of axis k on the layout's grid, as a coordinate.
double onGrid(const Layout& l, const Eigen::Vector3d& origin, int k, float p) {
    // Exact in double: the origin and the offset are whole or on the grid, p a float.
    return std::nearbyint((origin[k] + p - l.offset[k]) / l.scale[k]) * l.scale[k] + l.offset[k];
}

// The header's bounds and points per return, from the statistics.
Summary summarize(const Statistics& st, const Eigen::Vector3d& origin, const Layout& l) {
    Summary s;
    for (int k = 0; k < 3 && st.points > 0; ++k) {
        s.lo[k] = onGrid(l, origin, k, st.lo[k]);
        s.hi[k] = onGrid(l, origin, k, st.hi[k]);
    }
    const IntegerField& r = l.fields[std::size_t(Field::ReturnNumber)];
    for (std::size_t b = 0; r.source && b < st.returns.size(); ++b) {
        const double value = b == 0 ? -1.0 : double(b) - 1;  // 17: above 15
        const double stored = std::min(r.hi, std::max(r.lo, value));
        if (stored >= 1 && stored <= 15) s.byReturn[std::size_t(stored) - 1] += st.returns[b];
    }
    return s;
}

// Point i's integer coordinates; counts into `moved` the positions that would read back
// differently.
void coordinates(const PointCloud& cloud, const Layout& l, std::size_t i, std::int32_t* xyz,
                 std::size_t& moved) {
    for (int k = 0; k < 3; ++k) {
        const float p = cloud.positions[3 * i + k];
        const double raw = std::nearbyint((cloud.origin[k] + p - l.offset[k]) / l.scale[k]);
        xyz[k] = static_cast<std::int32_t>(raw);
        moved += float(raw * l.scale[k] + l.offset[k] - cloud.origin[k]) != p;
    }
}

std::string lasHeader(const Statistics& st, const Layout& l, const Summary& s,
                      std::size_t recordLength, std::size_t extraColumns) {
    namespace h = las::header;
    const std::size_t size = l.extended ? las::kHeaderSize14 : las::kHeaderSize12;
    const std::size_t vlr =
        extraColumns ? las::kVlrHeaderSize + extraColumns * las::kExtraBytesDescriptorSize : 0;
    std::string out(size, '\0');
    putText(out, h::kSignature, "LASF", 4);
    std::uint16_t encoding = l.extended ? las::kWktCrs : 0;
    if (l.gpsTime && st.latestGps > las::kGpsWeekSeconds) encoding |= las::kAdjustedGpsTime;
    put(out, h::kGlobalEncoding, encoding);
    out[h::kVersionMajor] = 1;
    out[h::kVersionMinor] = l.extended ? 4 : 2;
    putText(out, h::kSystemId, "OTHER", 32);
    putText(out, h::kSoftware, "BDE " BDE_VERSION_STRING, 32);
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    put(out, h::kCreationDay, static_cast<std::uint16_t>(utc.tm_yday + 1));
    put(out, h::kCreationYear, static_cast<std::uint16_t>(utc.tm_year + 1900));
    put(out, h::kHeaderSize, static_cast<std::uint16_t>(size));
    put(out, h::kPointOffset, static_cast<std::uint32_t>(size + vlr));
    put(out, h::kVlrCount, static_cast<std::uint32_t>(extraColumns ? 1 : 0));
    out[h::kPointFormat] = static_cast<char>(l.format);
    put(out, h::kRecordLength, static_cast<std::uint16_t>(recordLength));
    // Formats 6-10 leave the legacy counts 0 (LAS 1.4, section 2.4).
    if (!l.extended) {
        put(out, h::kLegacyCount, static_cast<std::uint32_t>(st.points));
        for (int r = 0; r < 5; ++r)
            put(out, h::kLegacyByReturn + 4 * r, static_cast<std::uint32_t>(s.byReturn[r]));
    }
    for (int k = 0; k < 3; ++k) {
        put(out, h::kScale + 8 * k, l.scale[k]);
        put(out, h::kOffset + 8 * k, l.offset[k]);
        put(out, h::kMaxX + 16 * k, s.hi[k]);
        put(out, h::kMaxX + 16 * k + 8, s.lo[k]);
    }
    if (l.extended) {
        put(out, h::kCount, static_cast<std::uint64_t>(st.points));
        for (int r = 0; r < 15; ++r) put(out, h::kByReturn + 8 * r, s.byReturn[r]);
    }
    return out;
}

// The LASF_Spec record 4 that describes the extra bytes (LAS 1.4 table 24).
std::string extraBytesRecord(const std::vector<ExtraColumn>& extra) {
    std::string out(las::kVlrHeaderSize + extra.size() * las::kExtraBytesDescriptorSize, '\0');
    putText(out, 2, "LASF_Spec", 16);
    put(out, 18, std::uint16_t{4});
    put(out, 20, static_cast<std::uint16_t>(extra.size() * las::kExtraBytesDescriptorSize));
    putText(out, 22, "Extra Bytes", 32);
    for (std::size_t k = 0; k < extra.size(); ++k) {
        const std::size_t d = las::kVlrHeaderSize + k * las::kExtraBytesDescriptorSize;
        out[d + 2] = static_cast<char>(extra[k].type);
        putText(out, d + 4, extra[k].name, 32);
        putText(out, d + 160, "written by BDE", 32);
    }
    return out;
}

void noteChanges(const Layout& l, const Summary& s, std::vector<std::string>& notes) {
    if (s.moved) {
        char scales[80];
        std::snprintf(scales, sizeof scales, "%g %g %g", l.scale[0], l.scale[1], l.scale[2]);
        notes.push_back("coordinates: " + std::to_string(s.moved) +
                        " values moved onto LAS's grid (integers x scale " + scales + ")");
    }
    auto note = [&](const IntegerField& f, const std::string& name) {
        if (f.changed)
            notes.push_back("field '" + name + "': " + std::to_string(f.changed) +
                            " values rounded or clamped to LAS's integers (" +
                            std::to_string(long(f.lo)) + " to " + std::to_string(long(f.hi)) + ")");
    };
    note(l.intensity, "intensity");
    for (std::size_t f = 0; f < las::kFieldCount; ++f) note(l.fields[f], las::info(Field(f)).name);
}

// LAS's header, then its records. The header needs every point (Statistics): a stream
// gives them in a first pass.
class LasRowWriter final : public RowWriter {
  public:
    bool needsStatistics() const override { return true; }
    void observe(const PointCloud& chunk) override { stats_.add(chunk); }

    std::string header(const PointCloud& prototype, const CloudSummary& summary,
                       std::vector<std::string>& notes) override {
        if (stats_.invalid)
            throw UsageError("LAS has no NaN or Inf coordinates; " +
                             std::to_string(stats_.invalid) +
                             " points have one (read without --keep-invalid to drop them)");
        if (!prototype.viewpoint.isDefault()) notes.push_back("LAS has no viewpoint; not written");
        if (!prototype.objects.empty())
            notes.push_back("LAS keeps objects as the 'object' extra bytes index only");
        if (summary.height > 1)
            notes.push_back("LAS output is unorganized (width x height not written)");
        checkObjectIndexWritable(prototype, "LAS");
        layout_ = makeLayout(prototype, chooseFormat(prototype, stats_));
        chooseScales(prototype, stats_, layout_, notes);
        const std::vector<ExtraColumn> extra = extraColumns(prototype, notes);
        recordLength_ = las::kRecordSize[layout_.format];
        for (const ExtraColumn& c : extra) recordLength_ += extraSize(c);
        if (recordLength_ > 65535)
            throw UsageError("LAS records hold at most 65535 bytes; this cloud needs " +
                             std::to_string(recordLength_) + ": write PLY or PCD");
        summary_ = summarize(stats_, prototype.origin, layout_);
        std::string out = lasHeader(stats_, layout_, summary_, recordLength_, extra.size());
        return extra.empty() ? out : out + extraBytesRecord(extra);
    }

    void rows(const PointCloud& chunk, ByteSink& sink) override {
        Layout l = makeLayout(chunk, layout_.format);  // the chunk's fields
        std::copy(layout_.scale, layout_.scale + 3, l.scale);
        std::copy(layout_.offset, layout_.offset + 3, l.offset);
        std::vector<std::string> again;  // the header's notes, already given
        const std::vector<ExtraColumn> extra = extraColumns(chunk, again);
        std::string record(recordLength_, '\0');
        std::int32_t xyz[3];
        for (std::size_t i = 0; i < chunk.size(); ++i) {
            coordinates(chunk, l, i, xyz, summary_.moved);
            std::fill(record.begin(), record.end(), '\0');
            encodeRecord(chunk, l, extra, xyz, i, record);
            sink.buffer += record;
            sink.rowDone();
        }
        layout_.intensity.changed += l.intensity.changed;
        for (std::size_t f = 0; f < las::kFieldCount; ++f)
            layout_.fields[f].changed += l.fields[f].changed;
    }

    void finish(std::vector<std::string>& notes) override {
        noteChanges(layout_, summary_, notes);
        if (!layout_.gpsTime && layout_.extended)
            notes.push_back("gps_time written as 0 (the cloud has none)");
    }

  private:
    Statistics stats_;
    Layout layout_;
    Summary summary_;
    std::size_t recordLength_ = 0;
};

}  // namespace

std::unique_ptr<RowWriter> lasRowWriter() { return std::make_unique<LasRowWriter>(); }

void writeLas(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes) {
    LasRowWriter writer;
    writeAllRows(writer, cloud, sink, notes);
}

}  // namespace bde::io::detail

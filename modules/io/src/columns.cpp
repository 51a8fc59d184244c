// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "columns.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_set>

namespace bde::io::detail {

std::size_t scalarSize(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
        case ScalarType::UInt8:
            return 1;
        case ScalarType::Int16:
        case ScalarType::UInt16:
            return 2;
        case ScalarType::Int32:
        case ScalarType::UInt32:
        case ScalarType::Float32:
            return 4;
        case ScalarType::Float64:
            return 8;
    }
    return 0;
}

bool isInteger(ScalarType type) {
    return type != ScalarType::Float32 && type != ScalarType::Float64;
}

namespace {

// The attribute a column name stands for, and which component of it.
struct Role {
    enum class What { Position, Normal, Channel, Packed, Radius, Curvature, Intensity, Object };
    static constexpr std::size_t kWhats = std::size_t(What::Object) + 1;
    What what;
    int component;
};

const std::map<std::string, Role, std::less<>>& roles() {
    using W = Role::What;
    static const std::map<std::string, Role, std::less<>> table = {
        {"x", {W::Position, 0}},
        {"y", {W::Position, 1}},
        {"z", {W::Position, 2}},
        {"normal_x", {W::Normal, 0}},
        {"normal_y", {W::Normal, 1}},
        {"normal_z", {W::Normal, 2}},
        {"nx", {W::Normal, 0}},
        {"ny", {W::Normal, 1}},
        {"nz", {W::Normal, 2}},
        {"red", {W::Channel, 0}},
        {"green", {W::Channel, 1}},
        {"blue", {W::Channel, 2}},
        {"r", {W::Channel, 0}},
        {"g", {W::Channel, 1}},
        {"b", {W::Channel, 2}},
        {"diffuse_red", {W::Channel, 0}},
        {"diffuse_green", {W::Channel, 1}},
        {"diffuse_blue", {W::Channel, 2}},
        {"rgb", {W::Packed, 0}},
        {"rgba", {W::Packed, 0}},
        {"radius", {W::Radius, 0}},
        {"curvature", {W::Curvature, 0}},
        {"intensity", {W::Intensity, 0}},
        {"object", {W::Object, 0}},
    };
    return table;
}

// The role a column plays; none (an extra field) for a colour channel or object index of a
// non-integer type (PLY "red" as float, say) and a packed colour of another width.
const Role* roleOf(const Column& c) {
    using W = Role::What;
    auto it = roles().find(c.name);
    if (it == roles().end()) return nullptr;
    const Role& r = it->second;
    if ((r.what == W::Channel || r.what == W::Object) && !isInteger(c.type)) return nullptr;
    if (r.what == W::Packed && c.type != ScalarType::Float32 && c.type != ScalarType::UInt32 &&
        c.type != ScalarType::Int32)
        return nullptr;
    return &r;
}

// How many columns name each component of each attribute.
class RoleCounts {
  public:
    using W = Role::What;
    int count(W what, int component) const { return seen_[std::size_t(what)][component]; }
    int components(W what) const { return count(what, 0) + count(what, 1) + count(what, 2); }
    bool has(W what) const { return components(what) > 0; }
    void add(const Role& r) { ++seen_[std::size_t(r.what)][r.component]; }

  private:
    std::array<std::array<int, 3>, Role::kWhats> seen_{};
};

// Counts the roles the columns name; refuses a repeated one (a packed colour and colour
// channels repeat each other) and incomplete positions, normals or channels.
RoleCounts countRoles(const std::vector<Column>& columns, const ErrorLocation& where) {
    using W = Role::What;
    RoleCounts counts;
    for (const Column& c : columns) {
        const Role* r = roleOf(c);
        if (!r) continue;
        if (counts.count(r->what, r->component) > 0 ||
            (r->what == W::Packed && counts.has(W::Channel)) ||
            (r->what == W::Channel && counts.has(W::Packed)))
            throw InputError(where, "field '" + c.name + "' repeats an attribute given before");
        counts.add(*r);
    }
    if (counts.components(W::Position) != 3) throw InputError(where, "expected fields x, y and z");
    if (counts.has(W::Normal) && counts.components(W::Normal) != 3)
        throw InputError(where, "expected all three normal components");
    if (counts.has(W::Channel) && counts.components(W::Channel) != 3)
        throw InputError(where, "expected all three colour channels red, green, blue");
    return counts;
}

// The bits of a colour channel of `type`: its non-negative range.
int bitsOf(ScalarType type) {
    switch (type) {
        case ScalarType::UInt16:
            return 16;
        case ScalarType::Int16:
            return 15;
        case ScalarType::UInt32:
            return 32;
        case ScalarType::Int32:
            return 31;
        default:
            return 8;
    }
}

// Sizes the cloud's arrays for n points of the attributes present (positions always);
// double coordinates (any x, y or z column of type double) go to `wide`. Returns whether
// they do.
bool allocateArrays(const std::vector<Column>& columns, const RoleCounts& counts, std::size_t n,
                    PointCloud& cloud, std::vector<double>* wide) {
    using W = Role::What;
    cloud.positions.assign(3 * n, 0.0f);
    bool widePositions = false;
    if (wide) {
        for (const Column& c : columns) {
            const Role* r = roleOf(c);
            widePositions |= r && r->what == W::Position && c.type == ScalarType::Float64;
        }
        if (widePositions) wide->assign(3 * n, 0.0);
    }
    if (counts.has(W::Normal)) cloud.normals.assign(3 * n, 0.0f);
    if (counts.has(W::Channel) || counts.has(W::Packed)) cloud.colors.assign(3 * n, 0);
    if (counts.has(W::Radius)) cloud.radii.assign(n, 0.0f);
    if (counts.has(W::Curvature)) cloud.curvature.assign(n, 0.0f);
    if (counts.has(W::Intensity)) cloud.intensity.assign(n, 0.0f);
    if (counts.has(W::Object)) cloud.objectIndex.assign(n, 0);
    std::size_t extraCount = 0;
    for (const Column& c : columns) extraCount += roleOf(c) == nullptr && c.name != "_";
    cloud.extras.reserve(extraCount);  // pointers into extras stay valid while binding
    return widePositions;
}

// Where the values of a column with role r go: colour channels to `colourValues` when it
// is not null (some channel is wider than a byte), else to the cloud's bytes.
void bindRole(const Role& r, PointCloud& cloud, double* wide, std::uint32_t* colourValues,
              Binding& b) {
    using W = Role::What;
    using K = Binding::Kind;
    // Component k of an interleaved array; an empty array's data() may be null, and null
    // plus an offset is undefined even when nothing is ever read through it.
    auto component = [&r](auto* base) { return base ? base + r.component : base; };
    const bool perComponent = r.what == W::Position || r.what == W::Normal || r.what == W::Channel;
    b.stride = perComponent || r.what == W::Packed ? 3 : 1;
    switch (r.what) {
        case W::Position:
            if (wide) {
                b.kind = K::Double;
                b.doubles = component(wide);
            } else {
                b.kind = K::Float;
                b.floats = component(cloud.positions.data());
            }
            break;
        case W::Normal:
            b.kind = K::Float;
            b.floats = component(cloud.normals.data());
            break;
        case W::Channel:
            if (colourValues) {
                b.kind = K::WideChannel;
                b.uints = component(colourValues);
            } else {
                b.kind = K::Byte;
                b.bytes = component(cloud.colors.data());
            }
            break;
        case W::Packed:
            b.kind = K::PackedRgb;
            b.bytes = cloud.colors.data();
            break;
        case W::Radius:
            b.kind = K::Float;
            b.floats = cloud.radii.data();
            break;
        case W::Curvature:
            b.kind = K::Float;
            b.floats = cloud.curvature.data();
            break;
        case W::Intensity:
            b.kind = K::Float;
            b.floats = cloud.intensity.data();
            break;
        case W::Object:
            b.kind = K::UInt;
            b.uints = cloud.objectIndex.data();
            break;
    }
}

}  // namespace

bool namesAttribute(const std::string& name) { return roles().count(name) > 0; }

std::array<int, 3> channelBits(const std::vector<Column>& columns) {
    std::array<int, 3> bits = {8, 8, 8};
    for (const Column& c : columns)
        if (const Role* r = roleOf(c); r && r->what == Role::What::Channel)
            bits[std::size_t(r->component)] = bitsOf(c.type);
    return bits;
}

std::vector<Binding> bindColumns(const std::vector<Column>& columns, std::size_t n,
                                 PointCloud& cloud, const ErrorLocation& where,
                                 std::vector<double>* wide,
                                 std::vector<std::uint32_t>* colourValues) {
    if (columns.size() > kMaxColumns)
        throw InputError(where, std::to_string(columns.size()) + " fields; BDE reads at most " +
                                    std::to_string(kMaxColumns));
    const RoleCounts counts = countRoles(columns, where);
    const bool widePositions = allocateArrays(columns, counts, n, cloud, wide);
    const std::array<int, 3> bits = channelBits(columns);
    const bool wideColours = colourValues && counts.has(Role::What::Channel) &&
                             std::max({bits[0], bits[1], bits[2]}) > 8;
    if (wideColours) colourValues->assign(3 * n, 0);
    std::vector<Binding> bindings;
    bindings.reserve(columns.size());
    std::unordered_set<std::string> extraNames;  // a linear check: headers may be huge
    for (const Column& c : columns) {
        Binding b;
        b.type = c.type;
        b.offset = c.offset;
        b.name = &c.name;
        if (c.name == "_") {  // PCL's alignment padding: no data
            b.kind = Binding::Kind::Skip;
        } else if (const Role* r = roleOf(c)) {
            bindRole(*r, cloud, widePositions ? wide->data() : nullptr,
                     wideColours ? colourValues->data() : nullptr, b);
        } else {
            if (!extraNames.insert(c.name).second)
                throw InputError(where, "field '" + c.name + "' appears twice");
            ExtraField& e = cloud.extras.emplace_back();
            e.name = c.name;
            if (c.type == ScalarType::Float64) {  // kept double (time stamps need it)
                e.isDouble = true;
                e.doubles.assign(n, 0.0);
                b.kind = Binding::Kind::Double;
                b.doubles = e.doubles.data();
            } else {
                e.values.assign(n, 0.0f);
                b.kind = Binding::Kind::Float;
                b.floats = e.values.data();
            }
        }
        bindings.push_back(b);
    }
    return bindings;
}

namespace {

// The range of an integer column type (as long long).
long long integerMin(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return std::numeric_limits<std::int8_t>::min();
        case ScalarType::Int16:
            return std::numeric_limits<std::int16_t>::min();
        case ScalarType::Int32:
            return std::numeric_limits<std::int32_t>::min();
        default:
            return 0;
    }
}
long long integerMax(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return std::numeric_limits<std::int8_t>::max();
        case ScalarType::UInt8:
            return std::numeric_limits<std::uint8_t>::max();
        case ScalarType::Int16:
            return std::numeric_limits<std::int16_t>::max();
        case ScalarType::UInt16:
            return std::numeric_limits<std::uint16_t>::max();
        case ScalarType::Int32:
            return std::numeric_limits<std::int32_t>::max();
        default:
            return std::numeric_limits<std::uint32_t>::max();
    }
}

const char* integerTypeName(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return "an integer in [-128, 127]";
        case ScalarType::UInt8:
            return "an integer in [0, 255]";
        case ScalarType::Int16:
            return "an integer in [-32768, 32767]";
        case ScalarType::UInt16:
            return "an integer in [0, 65535]";
        case ScalarType::Int32:
            return "a 32-bit signed integer";
        default:
            return "a 32-bit unsigned integer";
    }
}

void storePacked(std::uint8_t* rgb, std::uint32_t bits) {
    rgb[0] = (bits >> 16) & 0xff;
    rgb[1] = (bits >> 8) & 0xff;
    rgb[2] = bits & 0xff;
}

std::string pointFieldName(std::size_t i, const Binding& b) {
    return "point " + std::to_string(i + 1) + ": " + *b.name;
}

// What a negative value of a colour channel or an object index is told.
std::string negativeValue(const Binding& b, long long v) {
    const char* what = b.kind == Binding::Kind::UInt ? "a non-negative object index"
                                                     : "a colour value of 0 or more";
    return std::string("expected ") + what + ", found " + std::to_string(v);
}

}  // namespace

void parseAsciiRow(TextScanner& text, const std::vector<Binding>& bindings, std::size_t i,
                   std::size_t first) {
    const auto pointField = [i, first](const Binding& b) { return pointFieldName(first + i, b); };
    for (const Binding& b : bindings) {
        if (b.kind == Binding::Kind::Skip) {
            double ignored;
            if (!text.tryNumber(ignored)) text.failExpected(pointField(b), "a number");
            continue;
        }
        if (b.kind == Binding::Kind::Double) {
            double d;
            if (!text.tryNumber(d)) text.failExpected(pointField(b), "a number");
            b.doubles[b.stride * i] = d;
            continue;
        }
        if (b.kind == Binding::Kind::PackedRgb) {
            // PCL writes a float "rgb" in ASCII as the integer of its bits (1.x) or as the
            // float itself (old files): accept both.
            long long bits;
            if (text.tryNumberIn(bits, 0LL, 0xffffffffLL)) {
                storePacked(b.bytes + 3 * i, static_cast<std::uint32_t>(bits));
            } else {
                float f;
                if (b.type != ScalarType::Float32 || !text.tryNumber(f))
                    text.failExpected(pointField(b), "a packed colour");
                std::uint32_t u;
                std::memcpy(&u, &f, 4);
                storePacked(b.bytes + 3 * i, u);
            }
            continue;
        }
        if (b.type == ScalarType::Float32 || b.type == ScalarType::Float64) {
            float v;
            if (b.type == ScalarType::Float32) {
                if (!text.tryNumber(v)) text.failExpected(pointField(b), "a number");
            } else {
                double d;
                if (!text.tryNumber(d)) text.failExpected(pointField(b), "a number");
                v = static_cast<float>(d);
                if (std::isfinite(d) && !std::isfinite(v)) text.fail(pointField(b), kBeyondFloat);
                b.rounded += static_cast<double>(v) != d && !std::isnan(d);
            }
            b.floats[b.stride * i] = v;
            continue;
        }
        long long v;
        if (!text.tryNumberIn(v, integerMin(b.type), integerMax(b.type)))
            text.failExpected(pointField(b), integerTypeName(b.type));
        // The value is read: a negative one is named, not the token after it.
        if (v < 0 && b.kind != Binding::Kind::Float) text.fail(pointField(b), negativeValue(b, v));
        switch (b.kind) {
            case Binding::Kind::Byte:
                b.bytes[b.stride * i] = static_cast<std::uint8_t>(v);
                break;
            case Binding::Kind::WideChannel:
                b.uints[b.stride * i] = static_cast<std::uint32_t>(v);
                break;
            case Binding::Kind::UInt:
                b.uints[i] = static_cast<std::uint32_t>(v);
                break;
            case Binding::Kind::Float:
                b.floats[b.stride * i] = static_cast<float>(v);
                b.rounded += static_cast<long long>(b.floats[b.stride * i]) != v;
                break;
            default:
                break;
        }
    }
}

namespace {

template <typename T>
T load(const unsigned char* p, bool bigEndian) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, p, sizeof(T));
    if (bigEndian) std::reverse(bytes, bytes + sizeof(T));
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return v;
}

// Reads an integer column's value exactly (no conversion through a float type).
long long loadInteger(const unsigned char* p, ScalarType type, bool be) {
    switch (type) {
        case ScalarType::Int8:
            return load<std::int8_t>(p, be);
        case ScalarType::UInt8:
            return load<std::uint8_t>(p, be);
        case ScalarType::Int16:
            return load<std::int16_t>(p, be);
        case ScalarType::UInt16:
            return load<std::uint16_t>(p, be);
        case ScalarType::Int32:
            return load<std::int32_t>(p, be);
        default:
            return load<std::uint32_t>(p, be);
    }
}

// Reads a scalar as double (exact for every type: no column is a 64-bit integer) or, for
// Float32, exactly as float.
double loadAsDouble(const unsigned char* p, ScalarType type, bool be) {
    if (type == ScalarType::Float32) return load<float>(p, be);
    if (type == ScalarType::Float64) return load<double>(p, be);
    return static_cast<double>(loadInteger(p, type, be));
}

// The value of a colour channel or object index at p, refused when negative.
std::uint32_t loadIndexOrChannel(const unsigned char* p, const Binding& b, bool be,
                                 const std::string& file, std::size_t point) {
    const long long v = loadInteger(p, b.type, be);
    if (v < 0)
        throw InputError(ErrorLocation{file, -1, -1, pointFieldName(point, b)},
                         negativeValue(b, v));
    return static_cast<std::uint32_t>(v);
}

}  // namespace

void decodeBinaryRow(const unsigned char* row, const std::vector<Binding>& bindings, std::size_t i,
                     bool bigEndian, const std::string& file, std::size_t first) {
    for (const Binding& b : bindings) {
        const unsigned char* p = row + b.offset;
        switch (b.kind) {
            case Binding::Kind::Float:
                if (b.type == ScalarType::Float32) {
                    b.floats[b.stride * i] = load<float>(p, bigEndian);
                } else {
                    const double d = loadAsDouble(p, b.type, bigEndian);
                    b.floats[b.stride * i] = static_cast<float>(d);
                    b.rounded += static_cast<double>(b.floats[b.stride * i]) != d && !std::isnan(d);
                    b.overflowed += std::isfinite(d) && !std::isfinite(b.floats[b.stride * i]);
                }
                break;
            case Binding::Kind::Byte:  // uchar, or char of 0 to 127
                b.bytes[b.stride * i] =
                    static_cast<std::uint8_t>(loadIndexOrChannel(p, b, bigEndian, file, first + i));
                break;
            case Binding::Kind::WideChannel:
                b.uints[b.stride * i] = loadIndexOrChannel(p, b, bigEndian, file, first + i);
                break;
            case Binding::Kind::PackedRgb:
                storePacked(b.bytes + 3 * i, load<std::uint32_t>(p, bigEndian));
                break;
            case Binding::Kind::UInt:
                b.uints[i] = loadIndexOrChannel(p, b, bigEndian, file, first + i);
                break;
            case Binding::Kind::Double:
                b.doubles[b.stride * i] = loadAsDouble(p, b.type, bigEndian);
                break;
            case Binding::Kind::Skip:
                break;
        }
    }
}

bool WidePositions::apply(PointCloud& chunk, std::vector<double>& wide, std::size_t first,
                          const std::string& file) {
    const std::size_t n = chunk.size();
    if (!firstFinite_) {
        for (std::size_t i = 0; i < n; ++i) {
            const double p[3] = {wide.empty() ? chunk.positions[3 * i] : wide[3 * i],
                                 wide.empty() ? chunk.positions[3 * i + 1] : wide[3 * i + 1],
                                 wide.empty() ? chunk.positions[3 * i + 2] : wide[3 * i + 2]};
            if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
                firstFinite_ =
                    Eigen::Vector3d(std::floor(p[0]), std::floor(p[1]), std::floor(p[2]));
                break;
            }
        }
    }
    // An origin only where float would lose precision (kLargeCoordinate), at the first
    // finite point (a large value may come with an infinite one beside it).
    for (double v : wide) large_ = large_ || (std::isfinite(v) && std::abs(v) >= kLargeCoordinate);
    if (!origin_ && large_ && firstFinite_) {
        origin_ = *firstFinite_;
        if (handedOut_ > 0 && !origin_->isZero(0)) return false;
    }
    if (!origin_) handedOut_ += n;
    const Eigen::Vector3d origin = this->origin();
    chunk.origin = origin;
    if (wide.empty()) return true;
    for (std::size_t k = 0; k < wide.size(); ++k) {
        const double relative = wide[k] - origin[k % 3];
        chunk.positions[k] = static_cast<float>(relative);
        rounded_ += double(chunk.positions[k]) != relative && !std::isnan(relative);
        if (std::isfinite(relative) && !std::isfinite(chunk.positions[k])) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "point %zu: %.17g is %.3g from the origin (%.17g), beyond float range "
                          "(magnitude up to 3.4e38)",
                          first + k / 3 + 1, wide[k], relative, origin[k % 3]);
            // Refused in finish(), after the rows: a whole read parses every row first, so
            // a bad row later in the file is the error it reports. Before a finite point
            // the origin is provisional: the error stands if it stays zero (else a restart).
            const ErrorLocation at{file, -1, -1, "xyz"[k % 3] + std::string()};
            if (!deferred_) deferred_.emplace(at, text);
        }
    }
    std::vector<double>().swap(wide);
    return true;
}

void WidePositions::finish(std::vector<std::string>& notes) const {
    if (deferred_) throw InputError(deferred_->first, deferred_->second);
    const Eigen::Vector3d o = origin();
    if (!o.isZero(0)) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "double coordinates kept relative to the origin (%.17g %.17g %.17g)", o.x(),
                      o.y(), o.z());
        notes.push_back(text);
    }
    if (rounded_)
        notes.push_back(
            "coordinates: " + std::to_string(rounded_) +
            " values rounded to float relative to the origin (BDE stores positions as float)");
}

void throwEndsEarly(const ErrorLocation& declaredAt, std::size_t declared, const std::string& rows,
                    std::size_t read) {
    throw InputError(declaredAt, "declares " + std::to_string(declared) + " " + rows +
                                     ", the file ends after " + std::to_string(read));
}

ColumnRows::ColumnRows(std::vector<Column> columns, AsciiRows rows, const TextScanner& text)
    : columns_(std::move(columns)),
      count_(rows.count),
      ascii_(true),
      rows_(std::move(rows)),
      text_(text),
      textStart_(text.offset()),
      file_(text.file()),
      rounded_(columns_.size(), 0),
      overflowed_(columns_.size(), 0) {}

ColumnRows::ColumnRows(std::vector<Column> columns, std::size_t count, const ErrorLocation& where,
                       const unsigned char* data, std::size_t recordSize, bool bigEndian)
    : columns_(std::move(columns)),
      count_(count),
      where_(where),
      data_(data),
      recordSize_(recordSize),
      bigEndian_(bigEndian),
      file_(where.file),
      rounded_(columns_.size(), 0),
      overflowed_(columns_.size(), 0) {}

std::size_t ColumnRows::consumed() const {
    return ascii_ ? text_.offset() - textStart_ : done_ * recordSize_;
}

void ColumnRows::reportTo(ProgressMeter* meter) {
    meter_ = meter;
    if (ascii_) text_.reportTo(meter);
}

std::size_t ColumnRows::next(PointCloud& chunk, std::size_t most, std::vector<double>& wide,
                             std::vector<std::uint32_t>& colourValues) {
    chunk = PointCloud{};
    const std::size_t wanted = std::min(most, count_ - done_);
    // ASCII: allocate no more rows than the text left can hold (asciiRowCapacity), so that a
    // count that lies costs nothing.
    const std::size_t capacity =
        ascii_ ? asciiRowCapacity(wanted, text_.remaining().size(), columns_.size()) : wanted;
    const std::vector<Binding> bindings = bindColumns(
        columns_, capacity, chunk, ascii_ ? rows_.fieldsAt : where_, &wide, &colourValues);
    for (std::size_t i = 0; i < wanted; ++i) {
        if (ascii_) {
            if (rows_.skipComments) text_.skipEmptyAndCommentLines();
            if (text_.atEnd() || i == capacity)
                throwEndsEarly(rows_.declaredAt, count_, rows_.rows, done_ + i);
            parseAsciiRow(text_, bindings, i, done_);
            text_.expectLineEnd(rows_.row + " " + std::to_string(done_ + i + 1));
        } else {
            decodeBinaryRow(data_ + (done_ + i) * recordSize_, bindings, i, bigEndian_, file_,
                            done_);
            if (meter_) meter_->reached(done_ + i);
        }
    }
    done_ += wanted;
    for (std::size_t c = 0; c < bindings.size(); ++c) {
        overflowed_[c] += bindings[c].overflowed;
        rounded_[c] += bindings[c].rounded;
    }
    return wanted;
}

void ColumnRows::finish(std::vector<std::string>& notes) const {
    // After every row, as a whole read refuses them: a bad row anywhere comes first.
    for (std::size_t c = 0; c < columns_.size(); ++c)
        if (overflowed_[c])
            throw InputError(ErrorLocation{file_, -1, -1, columns_[c].name},
                             std::to_string(overflowed_[c]) + " values " + kBeyondFloat);
    for (std::size_t c = 0; c < columns_.size(); ++c)
        if (rounded_[c])
            notes.push_back("field '" + columns_[c].name + "': " + std::to_string(rounded_[c]) +
                            " values rounded to float (BDE stores attributes as float)");
}

namespace {

// Whether the reader of `naming`'s format would bind an extra field called `name` (written
// as float) to an attribute: BDE v2 fixes each attribute name's type (red, green, blue are
// bytes; object and rgb are refused), PCD and PLY go by the column's type.
bool readBackAsAttribute(const std::string& name, Naming naming) {
    if (naming == Naming::Bde) return namesAttribute(name);
    return roleOf(Column{name, ScalarType::Float32, 0}) != nullptr;
}

// The name an extra field is written under: its own, or "<name>_value" (then
// "<name>_value_value", ...) when that would read back as an attribute or is taken.
std::string extraName(const ExtraField& e, const PointCloud& cloud, Naming naming,
                      std::vector<std::string>& notes) {
    if (!readBackAsAttribute(e.name, naming)) return e.name;
    auto taken = [&](const std::string& n) {
        return std::any_of(cloud.extras.begin(), cloud.extras.end(),
                           [&](const ExtraField& x) { return x.name == n; });
    };
    std::string name = e.name + "_value";
    while (taken(name)) name += "_value";
    notes.push_back("extra field '" + e.name + "' written as '" + name + "' ('" + e.name +
                    "' would read back as an attribute, not as this field's values)");
    return name;
}

}  // namespace

void checkObjectIndexWritable(const PointCloud& cloud, const char* format) {
    if (!cloud.hasObjectIndex()) return;
    const std::uint32_t most =
        *std::max_element(cloud.objectIndex.begin(), cloud.objectIndex.end());
    if (most > maxObjectIndex(cloud.size()))
        throw UsageError(std::string(format) + " keeps objects as an index only, read back up to " +
                         std::to_string(maxObjectIndex(cloud.size())) + " for " +
                         std::to_string(cloud.size()) + " points; this cloud uses index " +
                         std::to_string(most) + ": write BDE, which keeps every object");
}

std::vector<OutputColumn> outputColumns(const PointCloud& cloud, Naming naming,
                                        std::vector<std::string>& notes, bool absolute) {
    using S = OutputColumn::Source;
    const bool pcd = naming == Naming::Pcd;
    std::vector<OutputColumn> out;
    auto add = [&](std::string name, ScalarType type, S source, const float* f,
                   const std::uint8_t* b, const std::uint32_t* u, std::size_t stride) {
        out.push_back(OutputColumn{std::move(name), type, source, f, b, u, stride});
    };
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        if (cloud.origin.isZero(0) || !absolute) {
            add(axes[k], ScalarType::Float32, S::Float, cloud.positions.data() + k, nullptr,
                nullptr, 3);
        } else {  // a georeferenced cloud: absolute coordinates, in double
            add(axes[k], ScalarType::Float64, S::Position, cloud.positions.data() + k, nullptr,
                nullptr, 3);
            out.back().axis = k;
            out.back().origin = cloud.origin[k];
        }
    }
    if (cloud.hasNormals())
        for (int k = 0; k < 3; ++k)
            add(std::string(pcd ? "normal_" : "n") + axes[k], ScalarType::Float32, S::Float,
                cloud.normals.data() + k, nullptr, nullptr, 3);
    if (cloud.hasColors()) {
        if (pcd) {
            add("rgb", ScalarType::Float32, S::PackedRgb, nullptr, cloud.colors.data(), nullptr, 3);
        } else {
            const char* channels[3] = {"red", "green", "blue"};
            for (int k = 0; k < 3; ++k)
                add(channels[k], ScalarType::UInt8, S::Byte, nullptr, cloud.colors.data() + k,
                    nullptr, 3);
        }
    }
    if (cloud.hasRadii())
        add("radius", ScalarType::Float32, S::Float, cloud.radii.data(), nullptr, nullptr, 1);
    if (cloud.hasCurvature())
        add("curvature", ScalarType::Float32, S::Float, cloud.curvature.data(), nullptr, nullptr,
            1);
    if (cloud.hasIntensity())
        add("intensity", ScalarType::Float32, S::Float, cloud.intensity.data(), nullptr, nullptr,
            1);
    if (cloud.hasObjectIndex())
        add("object", ScalarType::UInt32, S::UInt, nullptr, nullptr, cloud.objectIndex.data(), 1);
    for (const auto& e : cloud.extras) {
        if (e.isDouble) {
            add(extraName(e, cloud, naming, notes), ScalarType::Float64, S::Double, nullptr,
                nullptr, nullptr, 1);
            out.back().doubles = e.doubles.data();
        } else {
            add(extraName(e, cloud, naming, notes), ScalarType::Float32, S::Float, e.values.data(),
                nullptr, nullptr, 1);
        }
    }
    return out;
}

namespace {
std::uint32_t packedBits(const OutputColumn& c, std::size_t i) {
    const std::uint8_t* rgb = c.bytes + 3 * i;
    return (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
}

template <typename T>
void appendText(std::string& out, T value) {
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
    (void)ec;  // 64 characters hold any float or integer
    out.append(buf, ptr);
}
}  // namespace

void appendFloatText(std::string& out, float value) {
    // std::to_chars writes the shortest text that reads back to the same float; NaN and
    // infinities come out as "nan", "inf" and "-inf", which the readers accept.
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    appendText(out, value);
}

void appendDoubleText(std::string& out, double value) {
    if (std::isnan(value)) {  // "nan" whatever its sign bit, as appendFloatText
        out += "nan";
        return;
    }
    // Whole numbers as integers (an offset of 500000, not 5e+05), -0 keeping its sign.
    if (value == std::trunc(value) && std::abs(value) < 1e15 &&
        !(value == 0 && std::signbit(value))) {
        appendText(out, static_cast<long long>(value));
        return;
    }
    appendText(out, value);
}

void appendAsciiValue(std::string& out, const OutputColumn& c, std::size_t i) {
    using S = OutputColumn::Source;
    switch (c.source) {
        case S::Float:
            appendFloatText(out, c.floats[c.stride * i]);
            break;
        case S::Byte:
            appendText(out, unsigned(c.bytes[c.stride * i]));
            break;
        case S::PackedRgb:
            appendText(out, packedBits(c, i));
            break;
        case S::UInt:
            appendText(out, c.uints[i]);
            break;
        case S::Position:
            appendText(out, c.origin + double(c.floats[c.stride * i]));
            break;
        case S::Double:
            appendDoubleText(out, c.doubles[c.stride * i]);
            break;
    }
}

void appendBinaryValue(std::string& out, const OutputColumn& c, std::size_t i) {
    using S = OutputColumn::Source;
    char bytes[4];
    switch (c.source) {
        case S::Float:
            std::memcpy(bytes, &c.floats[c.stride * i], 4);
            break;
        case S::Byte:
            out.push_back(static_cast<char>(c.bytes[c.stride * i]));
            return;
        case S::PackedRgb: {
            std::uint32_t bits = packedBits(c, i);
            std::memcpy(bytes, &bits, 4);
            break;
        }
        case S::UInt:
            std::memcpy(bytes, &c.uints[i], 4);
            break;
        case S::Position:
        case S::Double: {
            const double v = c.source == S::Double ? c.doubles[c.stride * i]
                                                   : c.origin + double(c.floats[c.stride * i]);
            char wide[8];
            std::memcpy(wide, &v, 8);
            out.append(wide, 8);
            return;
        }
    }
    out.append(bytes, 4);  // the host is little endian (checked in cloud_io.cpp)
}

void appendRows(const std::vector<OutputColumn>& columns, std::size_t n, bool binary,
                ByteSink& sink) {
    std::string& out = sink.buffer;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (binary) {
                appendBinaryValue(out, columns[c], i);
            } else {
                if (c) out += ' ';
                appendAsciiValue(out, columns[c], i);
            }
        }
        if (!binary) out += '\n';
        sink.rowDone();
    }
}

void appendPointRows(const PointCloud& chunk, Naming naming, bool binary, ByteSink& sink) {
    std::vector<std::string> again;  // the header's notes, already given
    appendRows(outputColumns(chunk, naming, again), chunk.size(), binary, sink);
}

bool nextColumnChunk(ColumnRows& rows, WidePositions& positions, ColourDepth& colours,
                     const StreamDecisions& decisions, const std::string& file, PointCloud& chunk,
                     std::size_t most) {
    std::vector<double> wide;
    std::vector<std::uint32_t> colourValues;
    const std::size_t first = rows.done();
    const std::size_t got = rows.next(chunk, most, wide, colourValues);
    const bool coloured = colours.take(colourValues, rows.channelBits(), chunk.colors.data());
    if (!positions.apply(chunk, wide, first, file) || !coloured) {
        StreamDecisions again = decisions;
        again.origin = positions.decided();
        again.wideColour = colours.wide();
        throw StreamRestart{again};
    }
    chunk.width = static_cast<std::uint32_t>(chunk.size());
    return got > 0;
}

}  // namespace bde::io::detail
